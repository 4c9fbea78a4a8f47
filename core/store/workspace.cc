#include "core/store/workspace.h"

#include <sqlite3.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>

#include "core/util/error.h"

namespace aerotri {
namespace {

constexpr int kSchemaVersion = 1;

const char* kSchema = R"SQL(
CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS images(
  id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, width INTEGER NOT NULL, height INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS keypoints(
  image_id INTEGER PRIMARY KEY REFERENCES images(id) ON DELETE CASCADE,
  settings_hash TEXT NOT NULL, count INTEGER NOT NULL, data BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS descriptors(
  image_id INTEGER PRIMARY KEY REFERENCES images(id) ON DELETE CASCADE,
  count INTEGER NOT NULL, dim INTEGER NOT NULL, data BLOB NOT NULL);
CREATE TABLE IF NOT EXISTS matches(
  image_id1 INTEGER NOT NULL REFERENCES images(id) ON DELETE CASCADE,
  image_id2 INTEGER NOT NULL REFERENCES images(id) ON DELETE CASCADE,
  method TEXT NOT NULL, count INTEGER NOT NULL, data BLOB NOT NULL,
  verified INTEGER NOT NULL, fundamental BLOB,
  PRIMARY KEY(image_id1, image_id2, method));
CREATE TABLE IF NOT EXISTS tracks(
  track_id INTEGER NOT NULL, image_id INTEGER NOT NULL REFERENCES images(id) ON DELETE CASCADE,
  keypoint_index INTEGER NOT NULL);
CREATE INDEX IF NOT EXISTS tracks_by_id ON tracks(track_id);
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY, stage TEXT NOT NULL, created TEXT NOT NULL, json TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS pipeline_runs(
  id INTEGER PRIMARY KEY AUTOINCREMENT, created TEXT NOT NULL, label TEXT NOT NULL,
  settings TEXT NOT NULL, report TEXT NOT NULL, info TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS pipeline_run_data(
  run_id INTEGER NOT NULL REFERENCES pipeline_runs(id) ON DELETE CASCADE,
  name TEXT NOT NULL, data BLOB NOT NULL, PRIMARY KEY(run_id, name));
CREATE TABLE IF NOT EXISTS view_selections(
  scene TEXT PRIMARY KEY, created TEXT NOT NULL, json TEXT NOT NULL);
)SQL";

// A prepared statement with typed binds; finalised on destruction.
class Stmt {
 public:
  Stmt(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw InternalError(std::string("workspace: cannot prepare '") + sql +
                          "': " + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(stmt_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& Bind(int i, int64_t v) {
    Check(sqlite3_bind_int64(stmt_, i, v));
    return *this;
  }
  Stmt& Bind(int i, const std::string& v) {
    Check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
    return *this;
  }
  Stmt& BindBlob(int i, const void* data, size_t bytes) {
    // A zero-length blob must not be bound as NULL (NOT NULL columns).
    static const char kEmpty = 0;
    Check(sqlite3_bind_blob64(stmt_, i, bytes ? data : &kEmpty, bytes, SQLITE_STATIC));
    return *this;
  }
  Stmt& BindNull(int i) {
    Check(sqlite3_bind_null(stmt_, i));
    return *this;
  }
  // true while rows come; false when done.
  bool Step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw InternalError(std::string("workspace: ") + sqlite3_errmsg(db_));
  }
  void Run() {
    while (Step()) {
    }
  }
  void Reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  int64_t Int(int col) const { return sqlite3_column_int64(stmt_, col); }
  std::string Text(int col) const {
    const auto* p = sqlite3_column_text(stmt_, col);
    return p ? std::string(reinterpret_cast<const char*>(p)) : std::string();
  }
  bool IsNull(int col) const { return sqlite3_column_type(stmt_, col) == SQLITE_NULL; }
  template <typename T>
  std::vector<T> Blob(int col) const {
    const void* p = sqlite3_column_blob(stmt_, col);
    const size_t bytes = static_cast<size_t>(sqlite3_column_bytes(stmt_, col));
    std::vector<T> out(bytes / sizeof(T));
    if (p && !out.empty()) std::memcpy(out.data(), p, out.size() * sizeof(T));
    return out;
  }

 private:
  void Check(int rc) {
    if (rc != SQLITE_OK) throw InternalError(std::string("workspace: ") + sqlite3_errmsg(db_));
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::string UtcNow() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

void FeatureSet::Add(const Keypoint& kp, const uint8_t* descriptor) {
  keypoints.push_back(kp);
  descriptors.insert(descriptors.end(), descriptor, descriptor + kDescriptorDim);
}

struct Workspace::Impl {
  std::filesystem::path path;
  sqlite3* db = nullptr;
  bool read_only = false;
  mutable std::recursive_mutex mutex;
  int savepoint_counter = 0;

  void Exec(const std::string& sql) const {
    char* err = nullptr;
    if (sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
      std::string msg = err ? err : "unknown error";
      sqlite3_free(err);
      throw InternalError("workspace " + path.string() + ": " + msg + " (in '" + sql + "')");
    }
  }
  int64_t RequireImage(const std::string& name) const {
    Stmt s(db, "SELECT id FROM images WHERE name = ?");
    s.Bind(1, name);
    if (!s.Step())
      throw InputError(Location{path.string(), 0, "image '" + name + "'"},
                       "image is not in the workspace");
    return s.Int(0);
  }
  std::string ImageName(int64_t id) const {
    Stmt s(db, "SELECT name FROM images WHERE id = ?");
    s.Bind(1, id);
    if (!s.Step()) throw InternalError("workspace: dangling image id " + std::to_string(id));
    return s.Text(0);
  }
};

std::filesystem::path Workspace::PathForProject(const std::filesystem::path& project) {
  std::error_code ec;
  const std::filesystem::path dir =
      std::filesystem::is_directory(project, ec) ? project : project.parent_path();
  return (dir.empty() ? std::filesystem::path(".") : dir) / "workspace" / "aerotri.db";
}

namespace {

// "file:" URI of a path (SQLite URI rules: '%', '?' and '#' percent-encoded).
std::string FileUri(const std::filesystem::path& p) {
  std::string out = "file:";
  for (const char c : std::filesystem::absolute(p).string()) {
    if (c == '%' || c == '?' || c == '#') {
      char b[4];
      std::snprintf(b, sizeof b, "%%%02X", static_cast<unsigned char>(c));
      out += b;
    } else {
      out += c;
    }
  }
  return out;
}

// Opens a read-only connection and reads the schema version (the first read maps the WAL
// index). Returns the SQLite result code; on success *db is open and *version holds the value
// (empty when the meta row is missing).
int OpenReadOnlyProbe(const std::string& uri, sqlite3** db, std::string* version,
                      std::string* message) {
  const int flags = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI | SQLITE_OPEN_FULLMUTEX;
  int rc = sqlite3_open_v2(uri.c_str(), db, flags, nullptr);
  if (rc == SQLITE_OK) {
    sqlite3_busy_timeout(*db, 10000);
    sqlite3_stmt* stmt = nullptr;
    rc = sqlite3_prepare_v2(*db, "SELECT value FROM meta WHERE key = 'schema_version'", -1, &stmt,
                            nullptr);
    if (rc == SQLITE_OK) {
      rc = sqlite3_step(stmt);
      if (rc == SQLITE_ROW) {
        const auto* t = sqlite3_column_text(stmt, 0);
        *version = t ? reinterpret_cast<const char*>(t) : "";
        rc = SQLITE_OK;
      } else if (rc == SQLITE_DONE) {
        version->clear();
        rc = SQLITE_OK;
      }
    }
    if (rc != SQLITE_OK) rc = sqlite3_extended_errcode(*db);
    sqlite3_finalize(stmt);
  }
  if (rc != SQLITE_OK) {
    *message = *db ? sqlite3_errmsg(*db) : "out of memory";
    sqlite3_close(*db);
    *db = nullptr;
  }
  return rc;
}

}  // namespace

Workspace::Workspace(const std::filesystem::path& db_file, Mode mode)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = db_file;
  impl_->read_only = mode == Mode::kReadOnly;
  if (impl_->read_only) {
    const Location where{db_file.string(), 0, "workspace database"};
    std::error_code ec;
    if (!std::filesystem::is_regular_file(db_file, ec))
      throw InputError(where, "does not exist (no stage has written to this workspace yet)");
    std::string version, message;
    int rc = OpenReadOnlyProbe(FileUri(db_file) + "?mode=ro", &impl_->db, &version, &message);
    const int primary = rc & 0xff;
    if (primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN) {
      // A WAL database in a folder we cannot write: SQLite cannot create the -shm file. Without
      // uncheckpointed content in a -wal file (no writer active) the database file alone is the
      // whole state: read it as immutable.
      std::filesystem::path wal = db_file;
      wal += "-wal";
      const bool wal_exists = std::filesystem::exists(wal, ec);
      const auto wal_size = wal_exists ? std::filesystem::file_size(wal, ec) : 0;
      if (wal_exists && (ec || wal_size > 0))
        throw InputError(where, "cannot read: " + message + "; the folder is not writable and " +
                                    wal.string() +
                                    " holds changes not yet merged into the database (open the "
                                    "workspace once with write access)");
      rc = OpenReadOnlyProbe(FileUri(db_file) + "?mode=ro&immutable=1", &impl_->db, &version,
                             &message);
    }
    if (rc != SQLITE_OK) throw InputError(where, "cannot read: " + message);
    if (version != std::to_string(kSchemaVersion)) {
      sqlite3_close(impl_->db);
      impl_->db = nullptr;
      throw InputError(Location{db_file.string(), 0, "schema_version"},
                       version.empty() ? std::string("not a workspace database (no schema version)")
                                       : "workspace schema version " + version +
                                             " is not supported (expected " +
                                             std::to_string(kSchemaVersion) + ")");
    }
    return;
  }
  std::error_code ec;
  if (db_file.has_parent_path()) std::filesystem::create_directories(db_file.parent_path(), ec);
  const int flags = SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX;
  if (sqlite3_open_v2(db_file.c_str(), &impl_->db, flags, nullptr) != SQLITE_OK) {
    const std::string msg = impl_->db ? sqlite3_errmsg(impl_->db) : "out of memory";
    sqlite3_close(impl_->db);
    impl_->db = nullptr;
    throw InputError(Location{db_file.string(), 0, "workspace database"}, "cannot open: " + msg);
  }
  sqlite3_busy_timeout(impl_->db, 10000);
  try {
    impl_->Exec("PRAGMA journal_mode=WAL");
    impl_->Exec("PRAGMA synchronous=NORMAL");
    impl_->Exec("PRAGMA foreign_keys=ON");
    impl_->Exec(kSchema);
    Stmt get(impl_->db, "SELECT value FROM meta WHERE key = 'schema_version'");
    if (get.Step()) {
      if (get.Text(0) != std::to_string(kSchemaVersion))
        throw InputError(Location{db_file.string(), 0, "schema_version"},
                         "workspace schema version " + get.Text(0) +
                             " is not supported (expected " + std::to_string(kSchemaVersion) +
                             "); delete the workspace folder");
    } else {
      Stmt put(impl_->db, "INSERT INTO meta(key, value) VALUES('schema_version', ?)");
      put.Bind(1, std::to_string(kSchemaVersion)).Run();
    }
  } catch (const InternalError& e) {
    sqlite3_close(impl_->db);
    impl_->db = nullptr;
    throw InputError(Location{db_file.string(), 0, "workspace database"},
                     std::string("not a usable workspace: ") + e.what());
  } catch (...) {
    sqlite3_close(impl_->db);
    impl_->db = nullptr;
    throw;
  }
}

Workspace::~Workspace() {
  if (impl_ && impl_->db) sqlite3_close(impl_->db);
}

const std::filesystem::path& Workspace::path() const {
  return impl_->path;
}

bool Workspace::read_only() const {
  return impl_->read_only;
}

int64_t Workspace::EnsureImage(const std::string& name, int width, int height) {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "INSERT INTO images(name, width, height) VALUES(?, ?, ?) "
         "ON CONFLICT(name) DO UPDATE SET width = excluded.width, height = excluded.height");
  s.Bind(1, name).Bind(2, width).Bind(3, height).Run();
  return impl_->RequireImage(name);
}

std::optional<int64_t> Workspace::FindImage(const std::string& name) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db, "SELECT id FROM images WHERE name = ?");
  s.Bind(1, name);
  if (!s.Step()) return std::nullopt;
  return s.Int(0);
}

std::vector<std::string> Workspace::ImageNames() const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db, "SELECT name FROM images ORDER BY id");
  std::vector<std::string> out;
  while (s.Step()) out.push_back(s.Text(0));
  return out;
}

bool Workspace::HasFeatures(const std::string& image, const std::string& settings_hash) const {
  const auto h = FeatureSettingsHash(image);
  return h && *h == settings_hash;
}

std::optional<std::string> Workspace::FeatureSettingsHash(const std::string& image) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT k.settings_hash FROM keypoints k JOIN images i ON i.id = k.image_id "
         "WHERE i.name = ?");
  s.Bind(1, image);
  if (!s.Step()) return std::nullopt;
  return s.Text(0);
}

void Workspace::WriteFeatures(const std::string& image, int width, int height,
                              const std::string& settings_hash, const FeatureSet& features) {
  if (features.descriptors.size() != features.keypoints.size() * kDescriptorDim)
    throw InternalError("workspace: descriptor count does not match keypoints for image '" + image +
                        "'");
  std::lock_guard lock(impl_->mutex);
  Transaction tx(*this);
  const int64_t id = EnsureImage(image, width, height);
  // New keypoint indices invalidate matches and tracks that used the old ones.
  Stmt(impl_->db, "DELETE FROM matches WHERE image_id1 = ?1 OR image_id2 = ?1").Bind(1, id).Run();
  Stmt(impl_->db, "DELETE FROM tracks WHERE image_id = ?").Bind(1, id).Run();
  const auto n = static_cast<int64_t>(features.size());
  Stmt(impl_->db,
       "INSERT OR REPLACE INTO keypoints(image_id, settings_hash, count, data) VALUES(?,?,?,?)")
      .Bind(1, id)
      .Bind(2, settings_hash)
      .Bind(3, n)
      .BindBlob(4, features.keypoints.data(), features.keypoints.size() * sizeof(Keypoint))
      .Run();
  Stmt(impl_->db, "INSERT OR REPLACE INTO descriptors(image_id, count, dim, data) VALUES(?,?,?,?)")
      .Bind(1, id)
      .Bind(2, n)
      .Bind(3, kDescriptorDim)
      .BindBlob(4, features.descriptors.data(), features.descriptors.size())
      .Run();
  tx.Commit();
}

FeatureSet Workspace::ReadFeatures(const std::string& image) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT k.count, k.data, d.dim, d.data FROM images i JOIN keypoints k ON k.image_id = "
         "i.id JOIN descriptors d ON d.image_id = i.id WHERE i.name = ?");
  s.Bind(1, image);
  const Location where{impl_->path.string(), 0, "image '" + image + "'"};
  if (!s.Step()) throw InputError(where, "no features stored; run feature extraction first");
  FeatureSet f;
  const auto n = static_cast<size_t>(s.Int(0));
  f.keypoints = s.Blob<Keypoint>(1);
  f.descriptors = s.Blob<uint8_t>(3);
  if (s.Int(2) != kDescriptorDim || f.keypoints.size() != n ||
      f.descriptors.size() != n * kDescriptorDim)
    throw InputError(where, "stored features are corrupt; delete the workspace folder");
  return f;
}

size_t Workspace::FeatureCount(const std::string& image) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT k.count FROM keypoints k JOIN images i ON i.id = k.image_id WHERE i.name = ?");
  s.Bind(1, image);
  return s.Step() ? static_cast<size_t>(s.Int(0)) : 0;
}

void Workspace::WriteMatches(const PairMatches& m) {
  std::lock_guard lock(impl_->mutex);
  const int64_t id1 = impl_->RequireImage(m.image1), id2 = impl_->RequireImage(m.image2);
  Stmt s(impl_->db,
         "INSERT OR REPLACE INTO matches(image_id1, image_id2, method, count, data, verified, "
         "fundamental) VALUES(?,?,?,?,?,?,?)");
  s.Bind(1, id1).Bind(2, id2).Bind(3, m.method).Bind(4, static_cast<int64_t>(m.matches.size()));
  s.BindBlob(5, m.matches.data(), m.matches.size() * sizeof(FeatureMatch));
  s.Bind(6, m.verified ? 1 : 0);
  if (m.fundamental)
    s.BindBlob(7, m.fundamental->data(), sizeof(double) * 9);
  else
    s.BindNull(7);
  s.Run();
}

namespace {
PairMatches RowToMatches(const Stmt& s) {
  PairMatches m;
  m.method = s.Text(2);
  m.matches = s.Blob<FeatureMatch>(4);
  m.verified = s.Int(5) != 0;
  if (!s.IsNull(6)) {
    const auto f = s.Blob<double>(6);
    if (f.size() == 9) {
      std::array<double, 9> a{};
      std::copy(f.begin(), f.end(), a.begin());
      m.fundamental = a;
    }
  }
  return m;
}
}  // namespace

std::optional<PairMatches> Workspace::ReadMatches(const std::string& image1,
                                                  const std::string& image2,
                                                  const std::string& method) const {
  std::lock_guard lock(impl_->mutex);
  const auto id1 = FindImage(image1), id2 = FindImage(image2);
  if (!id1 || !id2) return std::nullopt;
  Stmt s(impl_->db,
         "SELECT image_id1, image_id2, method, count, data, verified, fundamental FROM matches "
         "WHERE image_id1 = ? AND image_id2 = ? AND method = ?");
  s.Bind(1, *id1).Bind(2, *id2).Bind(3, method);
  if (!s.Step()) return std::nullopt;
  PairMatches m = RowToMatches(s);
  m.image1 = image1;
  m.image2 = image2;
  return m;
}

std::vector<PairMatches> Workspace::ReadAllMatches(const std::string& method) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT m.image_id1, m.image_id2, m.method, m.count, m.data, m.verified, m.fundamental, "
         "a.name, b.name FROM matches m JOIN images a ON a.id = m.image_id1 JOIN images b ON "
         "b.id = m.image_id2 WHERE m.method = ? ORDER BY m.image_id1, m.image_id2");
  s.Bind(1, method);
  std::vector<PairMatches> out;
  while (s.Step()) {
    PairMatches m = RowToMatches(s);
    m.image1 = s.Text(7);
    m.image2 = s.Text(8);
    out.push_back(std::move(m));
  }
  return out;
}

void Workspace::DeleteMatches(const std::string& method) {
  std::lock_guard lock(impl_->mutex);
  Stmt(impl_->db, "DELETE FROM matches WHERE method = ?").Bind(1, method).Run();
}

void Workspace::WriteTracks(const std::vector<Track>& tracks) {
  std::lock_guard lock(impl_->mutex);
  Transaction tx(*this);
  impl_->Exec("DELETE FROM tracks");
  std::map<std::string, int64_t> ids;
  Stmt s(impl_->db, "INSERT INTO tracks(track_id, image_id, keypoint_index) VALUES(?,?,?)");
  for (size_t t = 0; t < tracks.size(); ++t) {
    for (const auto& [image, index] : tracks[t]) {
      auto it = ids.find(image);
      if (it == ids.end()) it = ids.emplace(image, impl_->RequireImage(image)).first;
      s.Bind(1, static_cast<int64_t>(t)).Bind(2, it->second).Bind(3, index).Run();
      s.Reset();
    }
  }
  tx.Commit();
}

std::vector<Workspace::Track> Workspace::ReadTracks() const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT t.track_id, i.name, t.keypoint_index FROM tracks t JOIN images i ON i.id = "
         "t.image_id ORDER BY t.track_id, t.rowid");
  std::vector<Track> out;
  int64_t current = -1;
  while (s.Step()) {
    if (s.Int(0) != current) {
      current = s.Int(0);
      out.emplace_back();
    }
    out.back().emplace_back(s.Text(1), static_cast<uint32_t>(s.Int(2)));
  }
  return out;
}

int64_t Workspace::AddRun(const std::string& stage, const std::string& json) {
  std::lock_guard lock(impl_->mutex);
  Stmt(impl_->db, "INSERT INTO runs(stage, created, json) VALUES(?,?,?)")
      .Bind(1, stage)
      .Bind(2, UtcNow())
      .Bind(3, json)
      .Run();
  return sqlite3_last_insert_rowid(impl_->db);
}

std::vector<RunRecord> Workspace::Runs() const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db, "SELECT id, stage, created, json FROM runs ORDER BY id");
  std::vector<RunRecord> out;
  while (s.Step()) out.push_back({s.Int(0), s.Text(1), s.Text(2), s.Text(3)});
  return out;
}

int64_t Workspace::AddPipelineRun(const PipelineRunRecord& run) {
  std::lock_guard lock(impl_->mutex);
  Transaction tx(*this);
  Stmt(impl_->db,
       "INSERT INTO pipeline_runs(created, label, settings, report, info) VALUES(?,?,?,?,?)")
      .Bind(1, UtcNow())
      .Bind(2, run.label)
      .Bind(3, run.settings_json)
      .Bind(4, run.report_json)
      .Bind(5, run.info_json)
      .Run();
  const int64_t id = sqlite3_last_insert_rowid(impl_->db);
  Stmt s(impl_->db, "INSERT INTO pipeline_run_data(run_id, name, data) VALUES(?,?,?)");
  for (const auto& [name, bytes] : run.data) {
    s.Bind(1, id).Bind(2, name).BindBlob(3, bytes.data(), bytes.size()).Run();
    s.Reset();
  }
  tx.Commit();
  return id;
}

std::vector<PipelineRunRecord> Workspace::PipelineRuns() const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT id, created, label, settings, report, info FROM pipeline_runs ORDER BY id");
  std::vector<PipelineRunRecord> out;
  while (s.Step())
    out.push_back({s.Int(0), s.Text(1), s.Text(2), s.Text(3), s.Text(4), s.Text(5), {}});
  return out;
}

std::optional<PipelineRunRecord> Workspace::ReadPipelineRun(int64_t id) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db,
         "SELECT id, created, label, settings, report, info FROM pipeline_runs WHERE id = ?");
  s.Bind(1, id);
  if (!s.Step()) return std::nullopt;
  PipelineRunRecord r{s.Int(0), s.Text(1), s.Text(2), s.Text(3), s.Text(4), s.Text(5), {}};
  Stmt d(impl_->db, "SELECT name, data FROM pipeline_run_data WHERE run_id = ? ORDER BY name");
  d.Bind(1, id);
  while (d.Step()) {
    const auto bytes = d.Blob<char>(1);
    r.data.emplace_back(d.Text(0), std::string(bytes.begin(), bytes.end()));
  }
  return r;
}

void Workspace::DeletePipelineRun(int64_t id) {
  std::lock_guard lock(impl_->mutex);
  Stmt(impl_->db, "DELETE FROM pipeline_runs WHERE id = ?").Bind(1, id).Run();
}

void Workspace::WriteViewSelection(const std::string& scene, const std::string& json) {
  std::lock_guard lock(impl_->mutex);
  Stmt(impl_->db, "INSERT OR REPLACE INTO view_selections(scene, created, json) VALUES(?,?,?)")
      .Bind(1, scene)
      .Bind(2, UtcNow())
      .Bind(3, json)
      .Run();
}

std::optional<ViewSelectionRecord> Workspace::ReadViewSelection(const std::string& scene) const {
  std::lock_guard lock(impl_->mutex);
  Stmt s(impl_->db, "SELECT scene, created, json FROM view_selections WHERE scene = ?");
  s.Bind(1, scene);
  if (!s.Step()) return std::nullopt;
  return ViewSelectionRecord{s.Text(0), s.Text(1), s.Text(2)};
}

// The mutex is held only while the savepoint statements run, not for the transaction's life:
// worker threads of the stage write into it meanwhile (each write call is atomic under the
// mutex, including its own nested savepoint).
Workspace::Transaction::Transaction(Workspace& ws) : ws_(ws) {
  std::lock_guard lock(ws_.impl_->mutex);
  name_ = "sp" + std::to_string(++ws_.impl_->savepoint_counter);
  ws_.impl_->Exec("SAVEPOINT " + name_);
}

void Workspace::Transaction::Commit() {
  if (done_) return;
  std::lock_guard lock(ws_.impl_->mutex);
  ws_.impl_->Exec("RELEASE " + name_);
  done_ = true;
}

Workspace::Transaction::~Transaction() {
  if (done_) return;
  std::lock_guard lock(ws_.impl_->mutex);
  try {
    ws_.impl_->Exec("ROLLBACK TO " + name_);
    ws_.impl_->Exec("RELEASE " + name_);
  } catch (...) {
    // Nothing sensible to do in a destructor; the connection reports the next error.
  }
}

}  // namespace aerotri
