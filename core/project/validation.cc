#include "core/project/validation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/geo/crs.h"
#include "core/project/importers.h"
#include "core/util/error.h"

namespace aerotri {

namespace fs = std::filesystem;

std::string Problem::ToString() const {
  std::string s = IsError() ? "error: " : "warning: ";
  s += kind;
  if (!id.empty()) s += " '" + id + "'";
  return s + ": " + message;
}

std::string FormatProblemText(std::string_view text, const std::vector<std::string>& args) {
  std::string out;
  out.reserve(text.size() + 32);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 1 < text.size() && text[i + 1] >= '1' && text[i + 1] <= '9') {
      const size_t a = static_cast<size_t>(text[i + 1] - '1');
      if (a < args.size()) {
        out += args[a];
        ++i;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

bool HasErrors(const std::vector<Problem>& problems) {
  for (const auto& p : problems)
    if (p.IsError()) return true;
  return false;
}

std::vector<std::string> ValidationOptions::Check() const {
  std::vector<std::string> problems;
  if (!(min_height_m < max_height_m)) problems.push_back("min_height_m must be below max_height_m");
  return problems;
}

namespace {

// The message templates (Problem::text). The GUI translates them (app/gui/problem_text.cc holds
// the same strings in a QT_TRANSLATE_NOOP catalogue; a GUI test checks that it lists all of
// these). Changing a text here changes `aerotri-cli check` output and needs a new translation.
namespace text {
constexpr const char* kOption = "validation option: %1";
constexpr const char* kNoCrs = "no CRS ('crs' is empty)";
constexpr const char* kUnknownCrs = "unknown CRS: %1";
constexpr const char* kCrsNoWgs84 = "CRS cannot be transformed to WGS84: %1";
constexpr const char* kNoSensors = "no sensors";
constexpr const char* kNoImages = "no images";
constexpr const char* kEmptyId = "empty id";
constexpr const char* kDuplicateSensor = "duplicate sensor id";
constexpr const char* kVerbatim = "%1";  // messages of other modules (Intrinsics::Check)
constexpr const char* kEmptyName = "empty name";
constexpr const char* kDuplicateImage = "duplicate image name (%1 images)";
constexpr const char* kNoSensor = "no sensor given";
constexpr const char* kUnknownSensor = "unknown sensor '%1'";
constexpr const char* kFileNotFound = "file not found: %1";
constexpr const char* kSizeMismatch = "is %1x%2 px but sensor '%3' is %4x%5";
constexpr const char* kUnreadable = "unreadable: %1";
constexpr const char* kNoGps = "no GPS position";
constexpr const char* kGpsNaN = "GPS %1 is %2";
constexpr const char* kGpsHeight = "GPS height %1 m is outside the plausible range [%2, %3]";
constexpr const char* kGpsLonLat = "GPS longitude/latitude (%1, %2) out of range";
constexpr const char* kGpsTransform = "GPS position cannot be transformed from %1: %2";
constexpr const char* kGpsNearArea =
    "%1 GPS positions lie a little outside the area of use of %2 and are transformed anyway; "
    "check the CRS (first: image '%3': %4)";
constexpr const char* kGpsSigma = "GPS sigma[%1] must be a positive number (got %2)";
constexpr const char* kAttitudeSigma = "attitude sigma[%1] must be a positive number (got %2)";
constexpr const char* kPointSigma = "coordinate sigma[%1] must be a positive number (got %2)";
constexpr const char* kNoAngles = "attitude has no angles";
constexpr const char* kAngleNaN = "attitude %1 is %2";
constexpr const char* kAngleRange = "attitude %1 = %2 deg is outside [-%3, %3]";
constexpr const char* kDuplicatePoint = "duplicate point id";
constexpr const char* kCoordinatesNaN = "coordinates (%1, %2, %3) are not all numbers";
constexpr const char* kCpOneObservation =
    "check point has 1 observation; it needs at least 2 to be intersected and checked";
constexpr const char* kCpObservations =
    "check point has %1 observations; it needs at least 2 to be intersected and checked";
constexpr const char* kGcpUnused = "GCP has no observations and is unused";
constexpr const char* kUnknownImage = "names unknown image '%1'";
constexpr const char* kObservedTwice = "the point is observed twice in this image";
constexpr const char* kPixelNaN = "pixel coordinates (%1, %2) are not numbers";
constexpr const char* kSigmaPx = "sigma_px must be positive (got %1)";
constexpr const char* kPixelOutside = "pixel (%1, %2) is outside the %3x%4 image";
constexpr const char* kCoverageFailed = "coverage check failed: %1";
constexpr const char* kPrincipalPoint = "principal point (%1, %2) lies outside the %3x%4 image";
// Plausibility: control points far from the block (%1 km, %2 footprints of %3 m).
constexpr const char* kCpFar =
    "lies %1 km from the block of camera positions (%2 footprints of %3 m): its coordinates or "
    "their CRS are wrong";
constexpr const char* kCpFarRead =
    "lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit "
    "the block (%4 m off) as %5 coordinates: they were probably read as %6 (the project CRS); "
    "give the control file's CRS";
constexpr const char* kCpFarConverted =
    "lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit "
    "the block (%4 m off) as %5 coordinates (the project CRS): they were probably converted "
    "from %6; correct the control file's CRS";
constexpr const char* kCpFarBoth =
    "lies %1 km from the block of camera positions (%2 footprints of %3 m); its coordinates fit "
    "the block (%4 m off) as %5 coordinates read as %6 (the project CRS), or as %6 coordinates "
    "converted from %7: check the control file's CRS";
// What `run` will need (core/project/validation.h "run needs").
constexpr const char* kNoFocal =
    "no focal length (f_px is %1): run needs one; set it with aerotri-cli new --sensor "
    "f_mm=F,pixel_um=P or --sensor f_px=F, or \"f_px\" of this sensor in project.json";
constexpr const char* kGpsNoAttitude =
    "%1 of %2 images with GPS have no attitude (e.g. '%3'): run leaves them out (no measured "
    "pose); add roll/pitch/yaw columns to the poses CSV (aerotri-cli new --poses CSV --attitude "
    "ypr-camera|rpy|opk), or create the project with aerotri-cli new, which derives priors from "
    "XMP gimbal angles or the strip heading";
constexpr const char* kNoGroundHeight =
    "neither a DEM nor a ground height: run estimates the ground height from the first matches; "
    "to set it: aerotri-cli new --ground-height H or \"ground_plane_height\" in project.json";
}  // namespace text

std::string Num(double v) {
  if (std::isnan(v)) return "null/NaN";
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

class Collector {
 public:
  explicit Collector(std::vector<Problem>& out) : out_(out) {}
  void Error(const std::string& kind, const std::string& id, const char* text,
             std::vector<std::string> args = {}) {
    Add(Problem::Severity::kError, kind, id, text, std::move(args));
  }
  void Warning(const std::string& kind, const std::string& id, const char* text,
               std::vector<std::string> args = {}) {
    Add(Problem::Severity::kWarning, kind, id, text, std::move(args));
  }
  // An error that only says the project is not ready to run (Problem::run_readiness).
  void Readiness(const std::string& kind, const std::string& id, const char* text,
                 std::vector<std::string> args = {}) {
    Add(Problem::Severity::kError, kind, id, text, std::move(args));
    out_.back().run_readiness = true;
  }

 private:
  void Add(Problem::Severity severity, const std::string& kind, const std::string& id,
           const char* text, std::vector<std::string> args) {
    Problem p{severity, kind, id, FormatProblemText(text, args)};
    p.text = text;
    p.args = std::move(args);
    out_.push_back(std::move(p));
  }
  std::vector<Problem>& out_;
};

void CheckSigma(Collector& c, const std::string& kind, const std::string& id,
                const char* sigma_text, const Eigen::Vector3d& sigma) {
  for (int i = 0; i < 3; ++i)
    if (!(sigma[i] > 0) || !std::isfinite(sigma[i])) {
      c.Error(kind, id, sigma_text, {std::to_string(i), Num(sigma[i])});
      return;
    }
}

void CheckAttitude(Collector& c, const Image& im) {
  const AttitudeFix& a = *im.attitude;
  if (!a.rph && !a.opk) {
    c.Error("image", im.name, text::kNoAngles);
    return;
  }
  static const char* kRph[] = {"roll", "pitch", "heading"};
  static const char* kOpk[] = {"omega", "phi", "kappa"};
  // Ranges: the middle angle of both sequences is within +-90 degrees; the others within a turn.
  static const double kLimit[] = {180.0, 90.0, 360.0};
  const Eigen::Vector3d angles = a.Angles();
  for (int i = 0; i < 3; ++i) {
    const char* name = a.rph ? kRph[i] : kOpk[i];
    if (!std::isfinite(angles[i])) {
      c.Error("image", im.name, text::kAngleNaN, {name, Num(angles[i])});
    } else if (std::abs(angles[i]) > kLimit[i]) {
      c.Error("image", im.name, text::kAngleRange, {name, Num(angles[i]), Num(kLimit[i])});
    }
  }
  CheckSigma(c, "image", im.name, text::kAttitudeSigma, a.sigma_deg);
}

// ---- plausibility of the control points' positions

constexpr double kEarthRadiusM = 6371008.8;
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

// The cameras' bounding box in metres: in the plane of a projected project CRS as it is (a
// UTM grid is true to 0.5 % even a zone beyond its edge), in a local equirectangular frame
// around the cameras' mean for a geographic one (< 1 % over hundreds of kilometres). Enough to
// tell a point one UTM zone away from one beside the block.
class BlockBox {
 public:
  BlockBox(const std::vector<Eigen::Vector3d>& cameras, bool geographic) : geographic_(geographic) {
    if (geographic_) {
      double lat = 0, east = 0, north = 0;
      for (const auto& p : cameras) {
        lat += p.y();
        east += std::cos(p.x() * kDegToRad);
        north += std::sin(p.x() * kDegToRad);
      }
      lat0_ = lat / cameras.size();
      lon0_ = std::atan2(north, east) / kDegToRad;
    }
    for (const auto& p : cameras) {
      const Eigen::Vector2d m = Local(p);
      lo_ = lo_.cwiseMin(m);
      hi_ = hi_.cwiseMax(m);
    }
  }
  // Horizontal distance (metres) of a point in the project CRS from the box; 0 inside.
  double Distance(const Eigen::Vector3d& p) const {
    if (!p.allFinite()) return std::numeric_limits<double>::infinity();
    const Eigen::Vector2d m = Local(p);
    return (lo_ - m).cwiseMax(m - hi_).cwiseMax(Eigen::Vector2d::Zero()).norm();
  }
  Eigen::Vector3d Centre() const {
    const Eigen::Vector2d c = 0.5 * (lo_ + hi_);
    if (!geographic_) return {c.x(), c.y(), 0.0};
    return {lon0_ + c.x() / (kEarthRadiusM * std::cos(lat0_ * kDegToRad) * kDegToRad),
            lat0_ + c.y() / (kEarthRadiusM * kDegToRad), 0.0};
  }

 private:
  Eigen::Vector2d Local(const Eigen::Vector3d& p) const {
    if (!geographic_) return p.head<2>();
    double dlon = p.x() - lon0_;
    dlon -= 360.0 * std::round(dlon / 360.0);
    return {kEarthRadiusM * std::cos(lat0_ * kDegToRad) * dlon * kDegToRad,
            kEarthRadiusM * (p.y() - lat0_) * kDegToRad};
  }
  bool geographic_;
  double lat0_ = 0, lon0_ = 0;
  Eigen::Vector2d lo_{1e300, 1e300}, hi_{-1e300, -1e300};
};

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "EPSG:32633 (WGS 84 / UTM zone 33N)".
std::string CrsLabel(const std::string& crs) {
  try {
    const geo::CrsInfo info = geo::DescribeCrs(crs);
    const std::string id = info.id.empty() ? info.definition : info.id;
    return info.name.empty() || info.name == "unknown" ? id : id + " (" + info.name + ")";
  } catch (const InputError&) {
    return crs;
  }
}

// The CRS a misread control file may have had: the UTM zones around the block (two either
// side in its hemisphere, one either side in the other; WGS84, or ETRS89 when the project uses
// ETRS89 UTM). The project CRS itself is left out.
std::vector<std::string> CandidateCrs(const std::string& project_id, double lon, double lat) {
  const int zone = std::clamp(int(std::floor((lon + 180.0) / 6.0)) + 1, 1, 60);
  const bool etrs89 = project_id.rfind("EPSG:258", 0) == 0;
  const bool north = etrs89 || lat >= 0;
  std::vector<std::string> out;
  auto add = [&](int z, bool n) {
    const int zz = (z - 1 + 60) % 60 + 1;
    char id[32];
    if (etrs89 && n)
      std::snprintf(id, sizeof id, "EPSG:258%02d", zz);
    else
      std::snprintf(id, sizeof id, "EPSG:32%d%02d", n ? 6 : 7, zz);
    if (id != project_id && std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  };
  for (int d : {0, -1, 1, -2, 2}) add(zone + d, north);
  if (!etrs89)
    for (int d : {0, -1, 1}) add(zone + d, !north);
  return out;
}

// Control points farther than a few footprints from the block (core/project/validation.h), and
// which CRS would put them at the block. `to_wgs84` (may be null: no CRS search) places the
// block's centre for the UTM zones to try.
void CheckControlDistances(Collector& c, const Project& project, const geo::CrsInfo& crs,
                           const geo::CrsTransform* to_wgs84,
                           const std::vector<Eigen::Vector3d>& cameras) {
  if (cameras.empty() || project.control_points.empty()) return;
  if (crs.kind != geo::CrsKind::kProjected && crs.kind != geo::CrsKind::kGeographic) return;
  // The footprint: the diagonal of a nadir image at the median height above the ground (the
  // stated ground plane, else the control points' median height).
  std::vector<double> ratios, ground, heights;
  for (const Image& im : project.images)
    if (const Sensor* s = project.FindSensor(im.sensor);
        s && s->intrinsics.f > 0 && std::isfinite(s->intrinsics.f) && s->intrinsics.width > 0 &&
        s->intrinsics.height > 0)
      ratios.push_back(std::hypot(s->intrinsics.width, s->intrinsics.height) / s->intrinsics.f);
  for (const ControlPoint& cp : project.control_points)
    if (cp.xyz.allFinite()) ground.push_back(cp.xyz.z());
  for (const auto& p : cameras) heights.push_back(p.z());
  if (ratios.empty() || ground.empty()) return;
  const double ground_z =
      project.ground_plane_height ? *project.ground_plane_height : Median(ground);
  // At least 50 m above the ground: heights that put the cameras below the points are their own
  // problem, and a footprint of a few metres would call every point far.
  const double above = std::max(50.0, Median(heights) - ground_z);
  const double footprint = above * Median(ratios);
  const BlockBox box(cameras, crs.kind == geo::CrsKind::kGeographic);

  struct Far {
    const ControlPoint* cp;
    double distance;
  };
  std::vector<Far> far;
  for (const ControlPoint& cp : project.control_points)
    if (cp.xyz.allFinite())
      if (const double d = box.Distance(cp.xyz); d > kFarControlWarningFootprints * footprint)
        far.push_back({&cp, d});
  if (far.empty()) return;

  // Which CRS fits: the coordinates read in another CRS (the file had no CRS or the wrong one
  // and was taken as the project's), or converted from another CRS into the project's (the file
  // stated the wrong CRS and its numbers are the project CRS's).
  const std::string project_id = crs.id.empty() ? crs.definition : crs.id;
  struct Candidate {
    std::string crs;
    std::optional<geo::CrsTransform> read_as;         // candidate -> project
    std::optional<geo::CrsTransform> converted_from;  // project -> candidate
  };
  std::vector<Candidate> candidates;
  std::optional<Eigen::Vector3d> centre_ll;
  if (to_wgs84) {
    try {
      centre_ll = to_wgs84->Apply(box.Centre());
    } catch (const InputError&) {
    }
  }
  if (centre_ll) {
    std::vector<std::string> ids = CandidateCrs(project_id, centre_ll->x(), centre_ll->y());
    if (crs.kind != geo::CrsKind::kGeographic) ids.push_back("EPSG:4326");  // degrees
    for (const std::string& id : ids) {
      Candidate k{id, std::nullopt, std::nullopt};
      try {
        k.read_as.emplace(id, project.crs);
      } catch (const InputError&) {
      }
      if (id != "EPSG:4326") try {
          k.converted_from.emplace(project.crs, id);
        } catch (const InputError&) {
        }
      candidates.push_back(std::move(k));
    }
  }
  const double fit_m = kFarControlWarningFootprints * footprint;
  const std::string project_label = CrsLabel(project.crs);

  for (const Far& f : far) {
    const ControlPoint& cp = *f.cp;
    // Best fit of each reading: {distance, crs}.
    std::pair<double, std::string> read{std::numeric_limits<double>::infinity(), ""};
    std::pair<double, std::string> converted = read;
    for (const Candidate& k : candidates) {
      try {
        if (k.read_as &&
            (k.crs != "EPSG:4326" || (std::abs(cp.xyz.x()) <= 180 && std::abs(cp.xyz.y()) <= 90)))
          if (const double d = box.Distance(k.read_as->Apply(cp.xyz)); d < read.first)
            read = {d, k.crs};
      } catch (const InputError&) {
      }
      try {
        // The numbers the file had in the candidate CRS, taken as the project CRS's.
        if (k.converted_from)
          if (const double d = box.Distance(k.converted_from->Apply(cp.xyz)); d < converted.first)
            converted = {d, k.crs};
      } catch (const InputError&) {
      }
    }
    const bool read_fits = read.first <= fit_m, converted_fits = converted.first <= fit_m;
    char km[32], n[32], fp[32], off[32];
    std::snprintf(km, sizeof km, "%.1f", f.distance / 1000.0);
    std::snprintf(n, sizeof n, "%.0f", f.distance / footprint);
    std::snprintf(fp, sizeof fp, "%.0f", footprint);
    std::snprintf(
        off, sizeof off, "%.0f",
        std::min(read_fits ? read.first : 1e300, converted_fits ? converted.first : 1e300));
    const bool error =
        !cp.observations.empty() && f.distance > kFarControlErrorFootprints * footprint;
    auto add = [&](const char* templ, std::vector<std::string> args) {
      if (error)
        c.Error("control point", cp.id, templ, std::move(args));
      else
        c.Warning("control point", cp.id, templ, std::move(args));
    };
    if (read_fits && converted_fits)
      add(text::kCpFarBoth,
          {km, n, fp, off, CrsLabel(read.second), project_label, CrsLabel(converted.second)});
    else if (read_fits)
      add(text::kCpFarRead, {km, n, fp, off, CrsLabel(read.second), project_label});
    else if (converted_fits)
      add(text::kCpFarConverted, {km, n, fp, off, project_label, CrsLabel(converted.second)});
    else
      add(text::kCpFar, {km, n, fp});
  }
}

}  // namespace

const std::vector<std::string_view>& ProblemTexts() {
  using namespace text;
  static const std::vector<std::string_view> all = {
      kOption,         kNoCrs,        kUnknownCrs,      kCrsNoWgs84,     kNoSensors,
      kNoImages,       kEmptyId,      kDuplicateSensor, kVerbatim,       kEmptyName,
      kDuplicateImage, kNoSensor,     kUnknownSensor,   kFileNotFound,   kSizeMismatch,
      kUnreadable,     kNoGps,        kGpsNaN,          kGpsHeight,      kGpsLonLat,
      kGpsTransform,   kGpsSigma,     kAttitudeSigma,   kPointSigma,     kNoAngles,
      kAngleNaN,       kAngleRange,   kDuplicatePoint,  kCoordinatesNaN, kCpOneObservation,
      kCpObservations, kGcpUnused,    kUnknownImage,    kObservedTwice,  kPixelNaN,
      kSigmaPx,        kPixelOutside, kCoverageFailed,  kNoFocal,        kGpsNoAttitude,
      kNoGroundHeight, kCpFar,        kCpFarRead,       kCpFarConverted, kCpFarBoth,
      kPrincipalPoint, kGpsNearArea};
  return all;
}

std::vector<Problem> ValidateProject(const Project& project, const ValidationOptions& options) {
  std::vector<Problem> out;
  Collector c(out);
  for (const auto& o : options.Check()) c.Error("project", "", text::kOption, {o});
  Progress& progress = options.progress ? *options.progress : Progress::Null();

  // ---- project
  std::optional<geo::CrsInfo> crs_info;
  if (project.crs.empty()) {
    c.Error("project", "", text::kNoCrs);
  } else {
    try {
      crs_info = geo::DescribeCrs(project.crs);
    } catch (const InputError& e) {
      c.Error("project", "", text::kUnknownCrs, {e.what()});
    }
  }
  // To test that every position can be transformed to WGS84 (and so into the ENU frame).
  std::optional<geo::CrsTransform> to_wgs84;
  if (crs_info && options.check_transforms) {
    try {
      to_wgs84.emplace(project.crs, geo::kWgs84);
    } catch (const InputError& e) {
      c.Error("project", "", text::kCrsNoWgs84, {e.what()});
    }
  }
  if (project.sensors.empty()) c.Error("project", "", text::kNoSensors);
  if (project.images.empty()) c.Error("project", "", text::kNoImages);

  // ---- sensors
  std::set<std::string> sensor_ids;
  for (const Sensor& s : project.sensors) {
    if (s.id.empty()) c.Error("sensor", s.id, text::kEmptyId);
    if (!sensor_ids.insert(s.id).second) c.Error("sensor", s.id, text::kDuplicateSensor);
    for (const auto& p : s.intrinsics.Check())
      if (!(std::isnan(s.intrinsics.f) && p.rfind("f_px", 0) == 0))  // named with its fix below
        c.Error("sensor", s.id, text::kVerbatim, {p});
    if (std::isnan(s.intrinsics.f))
      c.Readiness("sensor", s.id, text::kNoFocal, {Num(s.intrinsics.f)});
    // The principal point lies in the image (a shift lens moves it by a fraction of the frame).
    const Intrinsics& k = s.intrinsics;
    if (k.width > 0 && k.height > 0 && std::isfinite(k.cx) && std::isfinite(k.cy) &&
        (k.cx < -0.5 || k.cx > k.width - 0.5 || k.cy < -0.5 || k.cy > k.height - 0.5))
      c.Error("sensor", s.id, text::kPrincipalPoint,
              {Num(k.cx), Num(k.cy), std::to_string(k.width), std::to_string(k.height)});
  }

  // ---- images
  std::map<std::string, int> image_count;
  for (const Image& im : project.images) ++image_count[im.name];
  std::set<std::string> reported_duplicates;
  // The finite GPS positions (project CRS), for the plausibility of the control points.
  std::vector<Eigen::Vector3d> cameras;
  // GPS positions transformed with a warning (a little outside the CRS's area of use).
  int near_area_count = 0;
  std::string near_area_first, near_area_reason;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    progress.ThrowIfCancelled();
    progress.Report(0.9 * static_cast<double>(i) / project.images.size(), "checking images");
    if (im.name.empty()) c.Error("image", im.name, text::kEmptyName);
    if (image_count[im.name] > 1 && reported_duplicates.insert(im.name).second)
      c.Error("image", im.name, text::kDuplicateImage, {std::to_string(image_count[im.name])});
    const Sensor* sensor = project.FindSensor(im.sensor);
    if (!sensor) {
      if (im.sensor.empty())
        c.Error("image", im.name, text::kNoSensor);
      else
        c.Error("image", im.name, text::kUnknownSensor, {im.sensor});
    }

    if (options.check_image_files) {
      const fs::path file = project.Resolve(im.path);
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        if (options.require_image_files) c.Error("image", im.name, text::kFileNotFound, {im.path});
      } else {
        try {
          const ImageSize size = ReadImageSize(file);
          if (sensor &&
              (size.width != sensor->intrinsics.width || size.height != sensor->intrinsics.height))
            c.Error("image", im.name, text::kSizeMismatch,
                    {std::to_string(size.width), std::to_string(size.height), sensor->id,
                     std::to_string(sensor->intrinsics.width),
                     std::to_string(sensor->intrinsics.height)});
        } catch (const InputError& e) {
          c.Error("image", im.name, text::kUnreadable, {e.what()});
        }
      }
    }

    if (!im.gps) {
      c.Warning("image", im.name, text::kNoGps);
    } else {
      const GpsFix& g = *im.gps;
      static const char* kAxis[] = {"x", "y", "z"};
      bool finite = true;
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(g.xyz[a])) {
          c.Error("image", im.name, text::kGpsNaN, {kAxis[a], Num(g.xyz[a])});
          finite = false;
        }
      if (finite) {
        cameras.push_back(g.xyz);
        if (g.xyz.z() < options.min_height_m || g.xyz.z() > options.max_height_m)
          c.Error("image", im.name, text::kGpsHeight,
                  {Num(g.xyz.z()), Num(options.min_height_m), Num(options.max_height_m)});
        if (crs_info && crs_info->kind == geo::CrsKind::kGeographic &&
            (std::abs(g.xyz.y()) > 90 || std::abs(g.xyz.x()) > 360)) {
          c.Error("image", im.name, text::kGpsLonLat, {Num(g.xyz.x()), Num(g.xyz.y())});
        } else if (to_wgs84) {
          try {
            std::string near_area;
            const Eigen::Vector3d ll = to_wgs84->Apply(g.xyz, &near_area);
            if (!near_area.empty() && near_area_count++ == 0) {
              near_area_first = im.name;
              near_area_reason = near_area;
            }
            if (!ll.allFinite() || std::abs(ll.y()) > 90)
              throw InputError("outside the CRS's domain");
          } catch (const InputError& e) {
            c.Error("image", im.name, text::kGpsTransform, {project.crs, e.what()});
          }
        }
      }
      CheckSigma(c, "image", im.name, text::kGpsSigma, g.sigma);
    }
    if (im.attitude) CheckAttitude(c, im);
  }

  // One warning for the block, not one per image: a block over a zone's edge has many.
  if (near_area_count > 0)
    c.Warning("project", "", text::kGpsNearArea,
              {std::to_string(near_area_count), project.crs, near_area_first, near_area_reason});

  // ---- what run needs: a measured pose (GPS + attitude) per image
  {
    int with_gps = 0, without_attitude = 0, posed = 0;
    std::string example;
    for (const Image& im : project.images) {
      if (!im.gps) continue;
      ++with_gps;
      if (im.attitude) {
        ++posed;
      } else if (++without_attitude == 1) {
        example = im.name;
      }
    }
    if (without_attitude > 0) {
      // Without any measured pose run has no block to start from: an error then.
      const std::vector<std::string> args = {std::to_string(without_attitude),
                                             std::to_string(with_gps), example};
      if (posed == 0)
        c.Readiness("project", "", text::kGpsNoAttitude, args);
      else
        c.Warning("project", "", text::kGpsNoAttitude, args);
    }
  }
  if (!project.images.empty() && !project.dem && !project.ground_plane_height)
    c.Warning("project", "", text::kNoGroundHeight);

  // ---- control points
  std::map<std::string, int> point_count;
  for (const ControlPoint& cp : project.control_points) ++point_count[cp.id];
  reported_duplicates.clear();
  for (const ControlPoint& cp : project.control_points) {
    if (cp.id.empty()) c.Error("control point", cp.id, text::kEmptyId);
    if (point_count[cp.id] > 1 && reported_duplicates.insert(cp.id).second)
      c.Error("control point", cp.id, text::kDuplicatePoint);
    if (!cp.xyz.allFinite())
      c.Error("control point", cp.id, text::kCoordinatesNaN,
              {Num(cp.xyz.x()), Num(cp.xyz.y()), Num(cp.xyz.z())});
    CheckSigma(c, "control point", cp.id, text::kPointSigma, cp.sigma);
    const size_t n = cp.observations.size();
    if (cp.type == PointType::kCp && n == 1)
      c.Readiness("control point", cp.id, text::kCpOneObservation);
    else if (cp.type == PointType::kCp && n < 2)
      c.Readiness("control point", cp.id, text::kCpObservations, {std::to_string(n)});
    if (cp.type == PointType::kGcp && n == 0) c.Warning("control point", cp.id, text::kGcpUnused);
    std::set<std::string> images_seen;
    for (const Observation& o : cp.observations) {
      const std::string oid = cp.id + "@" + o.image;
      const Image* im = project.FindImage(o.image);
      if (!im) {
        c.Error("observation", oid, text::kUnknownImage, {o.image});
        continue;
      }
      if (!images_seen.insert(o.image).second) c.Error("observation", oid, text::kObservedTwice);
      if (!o.px.allFinite()) {
        c.Error("observation", oid, text::kPixelNaN, {Num(o.px.x()), Num(o.px.y())});
        continue;
      }
      if (!(o.sigma_px > 0)) c.Error("observation", oid, text::kSigmaPx, {Num(o.sigma_px)});
      if (const Sensor* s = project.FindSensor(im->sensor); s && !s->intrinsics.Contains(o.px))
        c.Error("observation", oid, text::kPixelOutside,
                {Num(o.px.x()), Num(o.px.y()), std::to_string(s->intrinsics.width),
                 std::to_string(s->intrinsics.height)});
    }
  }

  // ---- plausibility: control points far from the block
  if (crs_info)
    CheckControlDistances(c, project, *crs_info, to_wgs84 ? &*to_wgs84 : nullptr, cameras);

  // ---- DEM
  if (project.dem) {
    bool dem_ok = true;
    if (options.check_dem_file) {
      const fs::path file = project.Resolve(project.dem->path);
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        c.Error("dem", project.dem->path, text::kFileNotFound, {project.dem->path});
        dem_ok = false;
      } else {
        try {
          ReadImageSize(file);
        } catch (const InputError& e) {
          c.Error("dem", project.dem->path, text::kUnreadable, {e.what()});
          dem_ok = false;
        }
      }
    }
    if (dem_ok && options.dem_coverage) {
      try {
        for (auto& p : options.dem_coverage(project)) out.push_back(std::move(p));
      } catch (const InputError& e) {
        c.Error("dem", project.dem->path, text::kCoverageFailed, {e.what()});
      }
    }
  }
  progress.Report(1.0, "checking images");
  return out;
}

}  // namespace aerotri
