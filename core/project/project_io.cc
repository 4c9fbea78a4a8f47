// The project JSON file (DESIGN.md §4): strict syntax and types, lenient meaning, atomic saves.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/LU>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/project/json_codec.h"
#include "core/project/json_text.h"
#include "core/project/project.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Reading context: the file for messages. JSON paths are built as "images[3].gps.x".
struct Ctx {
  std::string file;
};

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string At(const std::string& path, size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

[[noreturn]] void Fail(const Ctx& ctx, const std::string& path, const std::string& message) {
  throw InputError(Location{ctx.file, 0, path}, message);
}

const char* TypeName(const json& j) {
  return j.type_name();
}

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Unknown keys are warnings, never errors (STYLE B.10): an older Aerotri must open a file a
// newer one wrote with extra keys. The closest known key is suggested for typos.
void WarnUnknownKeys(const Ctx& ctx, const json& obj, const std::string& path,
                     std::initializer_list<const char*> known) {
  for (const auto& [key, value] : obj.items()) {
    bool found = false;
    std::string best;
    size_t best_d = 3;  // suggest only close matches
    for (const char* k : known) {
      if (key == k) found = true;
      const size_t d = EditDistance(key, k);
      if (d < best_d) best_d = d, best = k;
    }
    if (found) continue;
    std::string message = Location{ctx.file, 0, Join(path, key)}.ToString() + ": unknown key";
    if (!best.empty()) message += " (did you mean '" + best + "'?)";
    LogWarning(message + "; ignored");
  }
}

const json& RequireObject(const Ctx& ctx, const json& j, const std::string& path) {
  if (!j.is_object()) Fail(ctx, path, std::string("expected an object, got ") + TypeName(j));
  return j;
}

const json* Member(const json& obj, const char* key) {
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

// A number; null becomes NaN when `nullable` (validation names it later).
double ToNumber(const Ctx& ctx, const json& j, const std::string& path, bool nullable) {
  if (j.is_number()) return j.get<double>();
  if (j.is_null() && nullable) return kNaN;
  Fail(ctx, path, std::string("expected a number, got ") + TypeName(j));
}

double RequireNumber(const Ctx& ctx, const json& obj, const char* key, const std::string& path,
                     bool nullable = false) {
  const json* v = Member(obj, key);
  if (!v) Fail(ctx, Join(path, key), "missing (required number)");
  return ToNumber(ctx, *v, Join(path, key), nullable);
}

double NumberOr(const Ctx& ctx, const json& obj, const char* key, const std::string& path,
                double fallback) {
  const json* v = Member(obj, key);
  if (!v || v->is_null()) return fallback;
  return ToNumber(ctx, *v, Join(path, key), false);
}

std::optional<double> OptionalNumber(const Ctx& ctx, const json& obj, const char* key,
                                     const std::string& path) {
  const json* v = Member(obj, key);
  if (!v || v->is_null()) return std::nullopt;
  return ToNumber(ctx, *v, Join(path, key), false);
}

int RequireInt(const Ctx& ctx, const json& obj, const char* key, const std::string& path) {
  const double v = RequireNumber(ctx, obj, key, path);
  if (v != std::floor(v) || std::abs(v) > 1e9)
    Fail(ctx, Join(path, key), "expected an integer, got " + std::to_string(v));
  return static_cast<int>(v);
}

std::string RequireString(const Ctx& ctx, const json& obj, const char* key,
                          const std::string& path) {
  const json* v = Member(obj, key);
  if (!v) Fail(ctx, Join(path, key), "missing (required string)");
  if (!v->is_string())
    Fail(ctx, Join(path, key), std::string("expected a string, got ") + TypeName(*v));
  return v->get<std::string>();
}

std::string StringOr(const Ctx& ctx, const json& obj, const char* key, const std::string& path,
                     const std::string& fallback) {
  const json* v = Member(obj, key);
  if (!v || v->is_null()) return fallback;
  if (!v->is_string())
    Fail(ctx, Join(path, key), std::string("expected a string, got ") + TypeName(*v));
  return v->get<std::string>();
}

// [a, b, c]; a single number means the same value three times (convenient for sigmas).
Eigen::Vector3d Vector3Or(const Ctx& ctx, const json& obj, const char* key, const std::string& path,
                          const Eigen::Vector3d& fallback, bool allow_scalar = false) {
  const json* v = Member(obj, key);
  const std::string p = Join(path, key);
  if (!v || v->is_null()) return fallback;
  if (allow_scalar && v->is_number()) return Eigen::Vector3d::Constant(v->get<double>());
  if (!v->is_array() || v->size() != 3)
    Fail(ctx, p,
         std::string("expected an array of 3 numbers, got ") + TypeName(*v) +
             (v->is_array() ? " of size " + std::to_string(v->size()) : ""));
  Eigen::Vector3d out;
  for (size_t i = 0; i < 3; ++i) out[i] = ToNumber(ctx, (*v)[i], At(p, i), true);
  return out;
}

Sensor ReadSensor(const Ctx& ctx, const json& j, const std::string& path) {
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path,
                  {"id", "width", "height", "f_px", "cx", "cy", "skew", "k1", "k2", "k3", "p1",
                   "p2", "calibration"});
  Sensor s;
  s.id = RequireString(ctx, j, "id", path);
  Intrinsics& k = s.intrinsics;
  k.width = RequireInt(ctx, j, "width", path);
  k.height = RequireInt(ctx, j, "height", path);
  k.f = RequireNumber(ctx, j, "f_px", path, true);
  // A missing principal point means the image centre (pixel centres run 0..width-1).
  k.cx = NumberOr(ctx, j, "cx", path, 0.5 * (k.width - 1));
  k.cy = NumberOr(ctx, j, "cy", path, 0.5 * (k.height - 1));
  k.skew = NumberOr(ctx, j, "skew", path, 0.0);
  k.k1 = NumberOr(ctx, j, "k1", path, 0.0);
  k.k2 = NumberOr(ctx, j, "k2", path, 0.0);
  k.k3 = NumberOr(ctx, j, "k3", path, 0.0);
  k.p1 = NumberOr(ctx, j, "p1", path, 0.0);
  k.p2 = NumberOr(ctx, j, "p2", path, 0.0);
  s.calibration = StringOr(ctx, j, "calibration", path, "");
  if (!s.calibration.empty() && s.calibration != "exif")
    Fail(ctx, Join(path, "calibration"),
         "'" + s.calibration + "': expected \"exif\" (nominal, from the image metadata) or \"\"");
  return s;
}

Mounting ReadMounting(const Ctx& ctx, const json& j, const std::string& path) {
  Mounting m;
  if (j.is_null()) return m;
  RequireObject(ctx, j, path);
  WarnUnknownKeys(
      ctx, j, path,
      {"lever_arm_gps_ins", "lever_arm_ins_cam", "boresight_deg", "R_cam_from_ins_nominal"});
  m.lever_arm_gps_ins = Vector3Or(ctx, j, "lever_arm_gps_ins", path, m.lever_arm_gps_ins);
  m.lever_arm_ins_cam = Vector3Or(ctx, j, "lever_arm_ins_cam", path, m.lever_arm_ins_cam);
  m.boresight_deg = Vector3Or(ctx, j, "boresight_deg", path, m.boresight_deg);
  if (const json* r = Member(j, "R_cam_from_ins_nominal"); r && !r->is_null()) {
    const std::string p = Join(path, "R_cam_from_ins_nominal");
    if (!r->is_array() || r->size() != 3) Fail(ctx, p, "expected 3 rows of 3 numbers");
    for (size_t row = 0; row < 3; ++row) {
      const json& jr = (*r)[row];
      if (!jr.is_array() || jr.size() != 3) Fail(ctx, At(p, row), "expected 3 numbers");
      for (size_t col = 0; col < 3; ++col)
        m.R_cam_from_ins_nominal(row, col) = ToNumber(ctx, jr[col], At(At(p, row), col), false);
    }
    const Eigen::Matrix3d& R = m.R_cam_from_ins_nominal;
    if ((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-6 || R.determinant() < 0)
      Fail(ctx, p, "is not a rotation matrix (orthonormal, determinant +1)");
  }
  return m;
}

std::optional<GpsFix> ReadGps(const Ctx& ctx, const json& j, const std::string& path) {
  if (j.is_null()) return std::nullopt;
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path, {"x", "y", "z", "sigma"});
  GpsFix g;
  g.xyz = {RequireNumber(ctx, j, "x", path, true), RequireNumber(ctx, j, "y", path, true),
           RequireNumber(ctx, j, "z", path, true)};
  g.sigma = Vector3Or(ctx, j, "sigma", path, g.sigma, true);
  return g;
}

std::optional<AttitudeFix> ReadAttitude(const Ctx& ctx, const json& j, const std::string& path) {
  if (j.is_null()) return std::nullopt;
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path,
                  {"roll", "pitch", "heading", "omega", "phi", "kappa", "sigma_deg", "source"});
  const bool has_rph = j.contains("roll") || j.contains("pitch") || j.contains("heading");
  const bool has_opk = j.contains("omega") || j.contains("phi") || j.contains("kappa");
  if (has_rph == has_opk)
    Fail(ctx, path,
         has_rph ? "mixes roll/pitch/heading with omega/phi/kappa; give exactly one convention"
                 : "needs roll/pitch/heading or omega/phi/kappa");
  AttitudeFix a;
  if (has_rph)
    a.rph = RollPitchHeading{RequireNumber(ctx, j, "roll", path, true),
                             RequireNumber(ctx, j, "pitch", path, true),
                             RequireNumber(ctx, j, "heading", path, true)};
  else
    a.opk = OmegaPhiKappa{RequireNumber(ctx, j, "omega", path, true),
                          RequireNumber(ctx, j, "phi", path, true),
                          RequireNumber(ctx, j, "kappa", path, true)};
  a.sigma_deg = Vector3Or(ctx, j, "sigma_deg", path, a.sigma_deg, true);
  a.source = StringOr(ctx, j, "source", path, "");
  return a;
}

Image ReadImage(const Ctx& ctx, const json& j, const std::string& path) {
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path, {"name", "path", "sensor", "group", "time", "gps", "attitude"});
  Image im;
  im.name = RequireString(ctx, j, "name", path);
  im.path = StringOr(ctx, j, "path", path, im.name);
  im.sensor = StringOr(ctx, j, "sensor", path, "");
  im.group = StringOr(ctx, j, "group", path, "");
  im.time = OptionalNumber(ctx, j, "time", path);
  if (const json* g = Member(j, "gps")) im.gps = ReadGps(ctx, *g, Join(path, "gps"));
  if (const json* a = Member(j, "attitude"))
    im.attitude = ReadAttitude(ctx, *a, Join(path, "attitude"));
  return im;
}

PointType ReadPointType(const Ctx& ctx, const std::string& text, const std::string& path) {
  std::string t;
  for (char c : text) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "gcp") return PointType::kGcp;
  if (t == "cp") return PointType::kCp;
  Fail(ctx, path, "expected \"gcp\" or \"cp\", got \"" + text + "\"");
}

ControlPoint ReadControlPoint(const Ctx& ctx, const json& j, const std::string& path) {
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path, {"id", "type", "x", "y", "z", "sigma", "observations"});
  ControlPoint cp;
  cp.id = RequireString(ctx, j, "id", path);
  cp.type = ReadPointType(ctx, RequireString(ctx, j, "type", path), Join(path, "type"));
  cp.xyz = {RequireNumber(ctx, j, "x", path, true), RequireNumber(ctx, j, "y", path, true),
            RequireNumber(ctx, j, "z", path, true)};
  cp.sigma = Vector3Or(ctx, j, "sigma", path, cp.sigma, true);
  if (const json* obs = Member(j, "observations"); obs && !obs->is_null()) {
    const std::string p = Join(path, "observations");
    if (!obs->is_array()) Fail(ctx, p, std::string("expected an array, got ") + TypeName(*obs));
    for (size_t i = 0; i < obs->size(); ++i) {
      const json& o = (*obs)[i];
      const std::string op = At(p, i);
      RequireObject(ctx, o, op);
      WarnUnknownKeys(ctx, o, op, {"image", "x", "y", "sigma_px", "source"});
      Observation ob;
      ob.image = RequireString(ctx, o, "image", op);
      ob.px = {RequireNumber(ctx, o, "x", op, true), RequireNumber(ctx, o, "y", op, true)};
      ob.sigma_px = NumberOr(ctx, o, "sigma_px", op, 1.0);
      ob.source = StringOr(ctx, o, "source", op, "");
      cp.observations.push_back(std::move(ob));
    }
  }
  return cp;
}

std::optional<DemRef> ReadDem(const Ctx& ctx, const json& j, const std::string& path) {
  if (j.is_null()) return std::nullopt;
  RequireObject(ctx, j, path);
  WarnUnknownKeys(ctx, j, path, {"path", "vertical"});
  DemRef d;
  d.path = RequireString(ctx, j, "path", path);
  // Heights are never guessed (DESIGN.md §3): the vertical datum is required.
  const std::string v = RequireString(ctx, j, "vertical", path);
  if (v == "egm96")
    d.vertical = DemRef::Vertical::kEgm96;
  else if (v == "ellipsoidal")
    d.vertical = DemRef::Vertical::kEllipsoidal;
  else
    Fail(ctx, Join(path, "vertical"), "expected \"egm96\" or \"ellipsoidal\", got \"" + v + "\"");
  return d;
}

template <typename T, typename F>
std::vector<T> ReadArray(const Ctx& ctx, const json& root, const char* key, F&& read) {
  std::vector<T> out;
  const json* a = Member(root, key);
  if (!a || a->is_null()) return out;
  if (!a->is_array()) Fail(ctx, key, std::string("expected an array, got ") + TypeName(*a));
  out.reserve(a->size());
  for (size_t i = 0; i < a->size(); ++i) out.push_back(read(ctx, (*a)[i], At(key, i)));
  return out;
}

// JSON has no NaN, but Python's json module (and others) write NaN, Infinity and -Infinity as
// bare tokens. A project file is not rejected for that: outside strings such tokens become
// null, which the reader turns into NaN for validation to report. Line structure is kept, so
// parse errors still name the right line. Returns the number of tokens replaced.
int ReplaceNonFiniteTokens(std::string& text) {
  int replaced = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
      continue;
    }
    for (const char* token : {"-Infinity", "Infinity", "NaN"}) {
      const size_t n = std::strlen(token);
      if (text.compare(i, n, token) != 0) continue;
      const bool start_ok = i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]));
      const bool end_ok =
          i + n >= text.size() || !std::isalnum(static_cast<unsigned char>(text[i + n]));
      if (!start_ok || !end_ok) continue;
      text.replace(i, n, "null");
      i += 3;
      ++replaced;
      break;
    }
  }
  return replaced;
}

// ---- writing ----

ordered_json Num(double v) {
  // JSON has no NaN; null is what the reader turns back into NaN.
  return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

// A stored path rewritten relative to `dir` (the folder the file is being written to).
std::string RebasePath(const Project& project, const std::string& stored, const fs::path& dir) {
  const fs::path p(stored);
  // A project built in memory (no file yet) stores paths relative to where it will be saved.
  if (project.file.empty() && !p.is_absolute()) return stored;
  std::error_code ec;
  const fs::path from_dir = fs::weakly_canonical(fs::absolute(project.dir()), ec);
  const fs::path to_dir = fs::weakly_canonical(fs::absolute(dir), ec);
  if (!p.is_absolute() && from_dir == to_dir) return stored;  // unchanged, byte for byte
  const fs::path abs = fs::absolute(project.dir() / p).lexically_normal();
  const fs::path rel = abs.lexically_relative(to_dir);
  return rel.empty() ? abs.string() : rel.generic_string();
}

}  // namespace

Project ParseProject(const std::string& original, const fs::path& file) {
  const Ctx ctx{file.string()};
  std::string text = original;
  if (const int n = ReplaceNonFiniteTokens(text); n > 0)
    LogWarning(ctx.file + ": " + std::to_string(n) +
               " NaN/Infinity value(s), which JSON does not allow, read as null");
  // Bad syntax and numbers beyond a double (1e400) name the line, column and item.
  const json root = json_text::ParseJsonText(text, ctx.file);
  if (!root.is_object())
    throw InputError(Location{ctx.file, 0, ""},
                     std::string("a project file is a JSON object, got ") + TypeName(root));
  WarnUnknownKeys(ctx, root, "",
                  {"format", "version", "crs", "origin", "sensors", "mounting", "images",
                   "control_points", "dem", "ground_plane_height", "settings", "truth"});

  const std::string format = StringOr(ctx, root, "format", "", kProjectFormatName);
  if (format != kProjectFormatName)
    Fail(ctx, "format",
         "expected \"" + std::string(kProjectFormatName) + "\", got \"" + format +
             "\" (not an Aerotri project)");
  Project p;
  p.file = file;
  if (root.contains("version")) {
    p.version = RequireInt(ctx, root, "version", "");
  } else {
    LogWarning(ctx.file + ": no 'version'; assuming " + std::to_string(kProjectFormatVersion));
  }
  if (p.version > kProjectFormatVersion)
    Fail(ctx, "version",
         "format version " + std::to_string(p.version) + " was written by a newer Aerotri (this " +
             "one reads up to " + std::to_string(kProjectFormatVersion) + ")");
  if (p.version < 1) Fail(ctx, "version", "must be >= 1, got " + std::to_string(p.version));
  // Future migrations from older versions go here, before the fields are read.
  p.version = kProjectFormatVersion;

  p.crs = RequireString(ctx, root, "crs", "");
  if (const json* o = Member(root, "origin"); o && !o->is_null()) {
    RequireObject(ctx, *o, "origin");
    WarnUnknownKeys(ctx, *o, "origin", {"lat", "lon", "h"});
    p.origin = geo::Geodetic{RequireNumber(ctx, *o, "lat", "origin"),
                             RequireNumber(ctx, *o, "lon", "origin"),
                             NumberOr(ctx, *o, "h", "origin", 0.0)};
  }
  p.sensors = ReadArray<Sensor>(ctx, root, "sensors", ReadSensor);
  if (const json* m = Member(root, "mounting")) p.mounting = ReadMounting(ctx, *m, "mounting");
  p.images = ReadArray<Image>(ctx, root, "images", ReadImage);
  p.control_points = ReadArray<ControlPoint>(ctx, root, "control_points", ReadControlPoint);
  if (const json* d = Member(root, "dem")) p.dem = ReadDem(ctx, *d, "dem");
  p.ground_plane_height = OptionalNumber(ctx, root, "ground_plane_height", "");
  if (const json* s = Member(root, "settings"); s && !s->is_null()) {
    RequireObject(ctx, *s, "settings");
    p.settings = *s;
  }
  if (const json* t = Member(root, "truth"); t && !t->is_null())
    p.truth = RequireString(ctx, root, "truth", "");
  return p;
}

Project LoadProject(const fs::path& path) {
  // A folder opens as an empty stream on Linux, which would read as "not valid JSON".
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path inside = path / "project.json";
    throw InputError(Location{path.string(), 0, ""},
                     fs::exists(inside, ec)
                         ? "is a folder, not a project file: give " + inside.string()
                         : std::string("is a folder, not a project file (it has no project.json)"));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(Location{path.string(), 0, ""},
                     std::string("cannot open project file: ") + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(Location{path.string(), 0, ""}, "cannot read project file");
  return ParseProject(buf.str(), path);
}

ordered_json ProjectToJson(const Project& p, const fs::path& dir) {
  ordered_json root;
  root["format"] = kProjectFormatName;
  root["version"] = kProjectFormatVersion;
  root["crs"] = p.crs;
  if (p.origin)
    root["origin"] = {{"lat", p.origin->lat_deg}, {"lon", p.origin->lon_deg}, {"h", p.origin->h}};
  else
    root["origin"] = nullptr;

  ordered_json sensors = ordered_json::array();
  for (const Sensor& s : p.sensors) {
    const Intrinsics& k = s.intrinsics;
    ordered_json js = {{"id", s.id},       {"width", k.width}, {"height", k.height},
                       {"f_px", Num(k.f)}, {"cx", Num(k.cx)},  {"cy", Num(k.cy)},
                       {"k1", Num(k.k1)},  {"k2", Num(k.k2)},  {"k3", Num(k.k3)},
                       {"p1", Num(k.p1)},  {"p2", Num(k.p2)}};
    if (k.skew != 0.0) js["skew"] = Num(k.skew);
    if (!s.calibration.empty()) js["calibration"] = s.calibration;
    sensors.push_back(std::move(js));
  }
  root["sensors"] = std::move(sensors);

  ordered_json mounting = {{"lever_arm_gps_ins", json_codec::ToJson(p.mounting.lever_arm_gps_ins)},
                           {"lever_arm_ins_cam", json_codec::ToJson(p.mounting.lever_arm_ins_cam)},
                           {"boresight_deg", json_codec::ToJson(p.mounting.boresight_deg)}};
  if (p.mounting.R_cam_from_ins_nominal != Mounting::DefaultNominal()) {
    ordered_json rows = ordered_json::array();
    for (int r = 0; r < 3; ++r)
      rows.push_back(json_codec::ToJson(Eigen::Vector3d(p.mounting.R_cam_from_ins_nominal.row(r))));
    mounting["R_cam_from_ins_nominal"] = std::move(rows);
  }
  root["mounting"] = std::move(mounting);

  ordered_json images = ordered_json::array();
  for (const Image& im : p.images) {
    ordered_json ji = {{"name", im.name},
                       {"path", RebasePath(p, im.path, dir)},
                       {"sensor", im.sensor},
                       {"group", im.group},
                       {"time", im.time ? Num(*im.time) : ordered_json(nullptr)}};
    if (im.gps)
      ji["gps"] = {{"x", Num(im.gps->xyz.x())},
                   {"y", Num(im.gps->xyz.y())},
                   {"z", Num(im.gps->xyz.z())},
                   {"sigma", json_codec::ToJson(im.gps->sigma)}};
    else
      ji["gps"] = nullptr;
    if (im.attitude && (im.attitude->rph || im.attitude->opk)) {
      const Eigen::Vector3d a = im.attitude->Angles();
      if (im.attitude->rph)
        ji["attitude"] = {{"roll", Num(a[0])}, {"pitch", Num(a[1])}, {"heading", Num(a[2])}};
      else
        ji["attitude"] = {{"omega", Num(a[0])}, {"phi", Num(a[1])}, {"kappa", Num(a[2])}};
      ji["attitude"]["sigma_deg"] = json_codec::ToJson(im.attitude->sigma_deg);
      if (!im.attitude->source.empty()) ji["attitude"]["source"] = im.attitude->source;
    } else {
      ji["attitude"] = nullptr;
    }
    images.push_back(std::move(ji));
  }
  root["images"] = std::move(images);

  ordered_json cps = ordered_json::array();
  for (const ControlPoint& cp : p.control_points) {
    ordered_json obs = ordered_json::array();
    for (const Observation& o : cp.observations) {
      ordered_json jo = {{"image", o.image},
                         {"x", Num(o.px.x())},
                         {"y", Num(o.px.y())},
                         {"sigma_px", Num(o.sigma_px)}};
      if (!o.source.empty()) jo["source"] = o.source;
      obs.push_back(std::move(jo));
    }
    cps.push_back({{"id", cp.id},
                   {"type", ToString(cp.type)},
                   {"x", Num(cp.xyz.x())},
                   {"y", Num(cp.xyz.y())},
                   {"z", Num(cp.xyz.z())},
                   {"sigma", json_codec::ToJson(cp.sigma)},
                   {"observations", std::move(obs)}});
  }
  root["control_points"] = std::move(cps);

  if (p.dem)
    root["dem"] = {{"path", RebasePath(p, p.dem->path, dir)},
                   {"vertical", ToString(p.dem->vertical)}};
  else
    root["dem"] = nullptr;
  root["ground_plane_height"] =
      p.ground_plane_height ? Num(*p.ground_plane_height) : ordered_json(nullptr);
  root["settings"] = ordered_json::parse(p.settings.is_null() ? "{}" : p.settings.dump());
  root["truth"] = p.truth ? ordered_json(RebasePath(p, *p.truth, dir)) : ordered_json(nullptr);
  return root;
}

void SaveProject(const Project& project, const fs::path& path) {
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  const std::string text = ProjectToJson(project, dir).dump(2) + "\n";
  // Temporary file in the same folder, fsync, rename, fsync of the folder (atomic_file.h).
  WriteFileAtomically(path, text);
}

}  // namespace aerotri
