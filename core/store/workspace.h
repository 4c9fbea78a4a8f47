#pragma once
// The workspace database: <project dir>/workspace/aerotri.db (SQLite, WAL mode).
//
// It holds every stage's bulky intermediate results so that stages are incremental and the GUI
// can show them: images, SIFT keypoints + descriptors (with the hash of the extraction settings
// that produced them), matches per image pair (with a verified flag and the fundamental matrix),
// tracks and a log of runs.
//
// Storage layout (one row per image or pair; per-keypoint rows would make reading 85,000
// features per image 50x slower):
//   images(id, name UNIQUE, width, height)
//   keypoints(image_id, settings_hash, count, data)   data: count x {x, y, scale, orientation}
//                                                     as float32, host byte order (little endian
//                                                     on every platform Aerotri targets)
//   descriptors(image_id, count, dim, data)           data: count x dim uint8, row major
//   matches(image_id1, image_id2, method, count, data, verified, fundamental)
//                                                     data: count x {index1, index2} uint32;
//                                                     fundamental: 9 float64 row major (x2^T F x1
//                                                     = 0, pixels) or NULL
//   tracks(track_id, image_id, keypoint_index)        written by core/sfm
//   runs(id, stage, created, json)                    one row per finished stage
//   pipeline_runs(id, created, label, settings, report, info)
//                                                     one row per finished pipeline run
//                                                     (core/pipeline/run_store.h); settings,
//                                                     report, info: JSON text
//   pipeline_run_data(run_id, name, data)             the run's bulky results as named blobs
//                                                     (cameras, points, residuals, ...; layout
//                                                     documented in core/pipeline/run_store.cc)
//   view_selections(scene, created, json)             the latest view selection per scene
//                                                     ("plane" | "dem"), JSON text
// Keypoint conventions: pixel (0,0) is the centre of the top-left pixel (DESIGN.md §3); scale is
// OpenCV's KeyPoint::size (diameter of the meaningful neighbourhood, pixels); orientation in
// degrees, [0, 360), OpenCV's convention (counter-clockwise in a y-down image).
// Descriptors: 128 uint8 per keypoint, the unit-normalised descriptor scaled by
// kDescriptorScale (512) and rounded/saturated (see core/features/sift.h).
//
// Transactions: a stage opens a Workspace::Transaction and commits it when done. If the stage
// throws (Cancelled or an error), the Transaction's destructor rolls back, so a cancelled stage
// leaves the workspace exactly as it was (DESIGN.md §2). Transactions nest (SQLite savepoints).
//
// Thread safety: one Workspace object may be used from several threads; every call is
// serialised on its single connection by an internal mutex. While a Transaction is open, writes
// from ANY thread through this object belong to it (so worker threads of a stage write into the
// stage's transaction). Only one long-lived (stage) Transaction may be open per Workspace at a
// time; the short transactions inside single calls are atomic under the mutex. Other processes or
// other Workspace objects on the same file may read concurrently (WAL); a second writer waits up to
// busy_timeout (10 s) and then fails. Errors: an unreadable/corrupt database throws InputError
// naming the file; SQL failures on an open database throw InternalError with SQLite's message.
//
// Read-only mode (Workspace::Mode::kReadOnly, for commands that only read: runs, export, the
// GUI's views): SQLITE_OPEN_READONLY, no schema creation, no journal_mode pragma, so the
// database file is never written and a workspace in a read-only folder (or on read-only media)
// still opens. SQLite needs the -shm file of a WAL database; when the folder is not writable and
// no -wal holds uncheckpointed content (no writer is active), the file is opened as immutable
// (URI parameter immutable=1) instead. A missing file is an InputError. Writes throw
// InternalError ("attempt to write a readonly database").
//
// Writers (run, demo, the GUI's Run) hold a WorkspaceLock (workspace_lock.h) for the whole run.

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aerotri {

inline constexpr int kDescriptorDim = 128;
// uint8 value = saturate(round(kDescriptorScale * unit_component)).
inline constexpr float kDescriptorScale = 512.0f;

struct Keypoint {
  float x = 0, y = 0;     // pixels, (0,0) = centre of the top-left pixel
  float scale = 0;        // OpenCV KeyPoint::size, pixels
  float orientation = 0;  // degrees [0, 360)
};

// Keypoints plus their descriptors, index-aligned.
struct FeatureSet {
  std::vector<Keypoint> keypoints;
  std::vector<uint8_t> descriptors;  // keypoints.size() * kDescriptorDim, row major

  size_t size() const { return keypoints.size(); }
  const uint8_t* Descriptor(size_t i) const { return descriptors.data() + i * kDescriptorDim; }
  uint8_t* Descriptor(size_t i) { return descriptors.data() + i * kDescriptorDim; }
  // Appends one keypoint with its descriptor (kDescriptorDim bytes).
  void Add(const Keypoint& kp, const uint8_t* descriptor);
};

struct FeatureMatch {
  uint32_t index1 = 0;  // keypoint index in image1
  uint32_t index2 = 0;  // keypoint index in image2
};

struct PairMatches {
  std::string image1, image2;  // image names
  std::string method;          // matcher name ("flann-kdtree", "homography", "dem", ...)
  std::vector<FeatureMatch> matches;
  bool verified = false;  // true: all matches passed the fundamental-matrix check
  std::optional<std::array<double, 9>> fundamental;  // row major, x2^T F x1 = 0 (pixels)
};

// One finished pipeline run as the database holds it. The typed view (poses, points,
// residuals, ...) is core/pipeline/run_store.h; the store only keeps the text and the blobs.
struct PipelineRunRecord {
  int64_t id = 0;             // assigned by AddPipelineRun
  std::string created;        // UTC, ISO 8601; assigned by AddPipelineRun
  std::string label;          // operator's name for the run (may be empty)
  std::string settings_json;  // the run options
  std::string report_json;    // report.json of the run
  std::string info_json;      // a short summary for run lists
  // Named blobs (bytes in std::string). Empty in PipelineRuns(), filled by ReadPipelineRun().
  std::vector<std::pair<std::string, std::string>> data;
};

struct ViewSelectionRecord {
  std::string scene;    // "plane" | "dem"
  std::string created;  // UTC, ISO 8601
  std::string json;     // core/pipeline/run_store.h: SelectionToStoredJson
};

struct RunRecord {
  int64_t id = 0;
  std::string stage;    // "features", "matching", ...
  std::string created;  // UTC, ISO 8601
  std::string json;     // the stage's statistics
};

class Workspace {
 public:
  // <dir of project file>/workspace/aerotri.db for a project file; <dir>/workspace/aerotri.db
  // when given a directory.
  static std::filesystem::path PathForProject(const std::filesystem::path& project);

  enum class Mode { kReadWrite, kReadOnly };

  // kReadWrite opens (creating the file, its directory and the schema if needed) the database;
  // kReadOnly opens an existing one without writing anything (see above).
  explicit Workspace(const std::filesystem::path& db_file, Mode mode = Mode::kReadWrite);
  ~Workspace();
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  const std::filesystem::path& path() const;
  bool read_only() const;

  // Images. EnsureImage inserts or updates the size and returns the id.
  int64_t EnsureImage(const std::string& name, int width, int height);
  std::optional<int64_t> FindImage(const std::string& name) const;
  std::vector<std::string> ImageNames() const;

  // Features. WriteFeatures replaces any earlier features of the image (and the matches and
  // tracks that referred to their indices).
  bool HasFeatures(const std::string& image, const std::string& settings_hash) const;
  std::optional<std::string> FeatureSettingsHash(const std::string& image) const;
  void WriteFeatures(const std::string& image, int width, int height,
                     const std::string& settings_hash, const FeatureSet& features);
  // Throws InputError naming the image if it has no stored features.
  FeatureSet ReadFeatures(const std::string& image) const;
  size_t FeatureCount(const std::string& image) const;  // 0 when none

  // Matches per (image1, image2, method); WriteMatches replaces an existing entry. Both images
  // must have been stored (EnsureImage/WriteFeatures), else InputError.
  void WriteMatches(const PairMatches& matches);
  std::optional<PairMatches> ReadMatches(const std::string& image1, const std::string& image2,
                                         const std::string& method) const;
  std::vector<PairMatches> ReadAllMatches(const std::string& method) const;
  void DeleteMatches(const std::string& method);

  // Tracks: each track lists (image name, keypoint index) observations. Replaces all tracks.
  using Track = std::vector<std::pair<std::string, uint32_t>>;
  void WriteTracks(const std::vector<Track>& tracks);
  std::vector<Track> ReadTracks() const;

  // Run log.
  int64_t AddRun(const std::string& stage, const std::string& json);
  std::vector<RunRecord> Runs() const;

  // Pipeline runs. AddPipelineRun stores the record and its blobs atomically (own savepoint)
  // and returns the new id (ids grow; never reused while the file lives: AUTOINCREMENT).
  int64_t AddPipelineRun(const PipelineRunRecord& run);
  std::vector<PipelineRunRecord> PipelineRuns() const;  // ascending id, without blobs
  std::optional<PipelineRunRecord> ReadPipelineRun(int64_t id) const;  // with blobs
  void DeletePipelineRun(int64_t id);                                  // no-op when absent

  // View selections: WriteViewSelection replaces the entry of the scene.
  void WriteViewSelection(const std::string& scene, const std::string& json);
  std::optional<ViewSelectionRecord> ReadViewSelection(const std::string& scene) const;

  // RAII transaction (savepoint). Without Commit() the destructor rolls back.
  class Transaction {
   public:
    explicit Transaction(Workspace& ws);
    ~Transaction();
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    void Commit();

   private:
    Workspace& ws_;
    std::string name_;
    bool done_ = false;
  };

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aerotri
