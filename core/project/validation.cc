#include "core/project/validation.h"

#include <cmath>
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
  void Error(const std::string& kind, const std::string& id, const std::string& message) {
    out_.push_back({Problem::Severity::kError, kind, id, message});
  }
  void Warning(const std::string& kind, const std::string& id, const std::string& message) {
    out_.push_back({Problem::Severity::kWarning, kind, id, message});
  }

 private:
  std::vector<Problem>& out_;
};

void CheckSigma(Collector& c, const std::string& kind, const std::string& id, const char* what,
                const Eigen::Vector3d& sigma) {
  for (int i = 0; i < 3; ++i)
    if (!(sigma[i] > 0) || !std::isfinite(sigma[i])) {
      c.Error(kind, id,
              std::string(what) + " sigma[" + std::to_string(i) +
                  "] must be a positive number (got " + Num(sigma[i]) + ")");
      return;
    }
}

void CheckAttitude(Collector& c, const Image& im) {
  const AttitudeFix& a = *im.attitude;
  if (!a.rph && !a.opk) {
    c.Error("image", im.name, "attitude has no angles");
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
      c.Error("image", im.name, std::string("attitude ") + name + " is " + Num(angles[i]));
    } else if (std::abs(angles[i]) > kLimit[i]) {
      c.Error("image", im.name,
              std::string("attitude ") + name + " = " + Num(angles[i]) + " deg is outside [-" +
                  Num(kLimit[i]) + ", " + Num(kLimit[i]) + "]");
    }
  }
  CheckSigma(c, "image", im.name, "attitude", a.sigma_deg);
}

}  // namespace

std::vector<Problem> ValidateProject(const Project& project, const ValidationOptions& options) {
  std::vector<Problem> out;
  Collector c(out);
  for (const auto& o : options.Check()) c.Error("project", "", "validation option: " + o);
  Progress& progress = options.progress ? *options.progress : Progress::Null();

  // ---- project
  std::optional<geo::CrsInfo> crs_info;
  if (project.crs.empty()) {
    c.Error("project", "", "no CRS ('crs' is empty)");
  } else {
    try {
      crs_info = geo::DescribeCrs(project.crs);
    } catch (const InputError& e) {
      c.Error("project", "", std::string("unknown CRS: ") + e.what());
    }
  }
  // To test that every position can be transformed to WGS84 (and so into the ENU frame).
  std::optional<geo::CrsTransform> to_wgs84;
  if (crs_info && options.check_transforms) {
    try {
      to_wgs84.emplace(project.crs, geo::kWgs84);
    } catch (const InputError& e) {
      c.Error("project", "", std::string("CRS cannot be transformed to WGS84: ") + e.what());
    }
  }
  if (project.sensors.empty()) c.Error("project", "", "no sensors");
  if (project.images.empty()) c.Error("project", "", "no images");

  // ---- sensors
  std::set<std::string> sensor_ids;
  for (const Sensor& s : project.sensors) {
    if (s.id.empty()) c.Error("sensor", s.id, "empty id");
    if (!sensor_ids.insert(s.id).second) c.Error("sensor", s.id, "duplicate sensor id");
    for (const auto& p : s.intrinsics.Check()) c.Error("sensor", s.id, p);
  }

  // ---- images
  std::map<std::string, int> image_count;
  for (const Image& im : project.images) ++image_count[im.name];
  std::set<std::string> reported_duplicates;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    progress.ThrowIfCancelled();
    progress.Report(0.9 * static_cast<double>(i) / project.images.size(), "checking images");
    if (im.name.empty()) c.Error("image", im.name, "empty name");
    if (image_count[im.name] > 1 && reported_duplicates.insert(im.name).second)
      c.Error("image", im.name,
              "duplicate image name (" + std::to_string(image_count[im.name]) + " images)");
    const Sensor* sensor = project.FindSensor(im.sensor);
    if (!sensor)
      c.Error("image", im.name,
              im.sensor.empty() ? "no sensor given" : "unknown sensor '" + im.sensor + "'");

    if (options.check_image_files) {
      const fs::path file = project.Resolve(im.path);
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        c.Error("image", im.name, "file not found: " + im.path);
      } else {
        try {
          const ImageSize size = ReadImageSize(file);
          if (sensor &&
              (size.width != sensor->intrinsics.width || size.height != sensor->intrinsics.height))
            c.Error("image", im.name,
                    "is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                        " px but sensor '" + sensor->id + "' is " +
                        std::to_string(sensor->intrinsics.width) + "x" +
                        std::to_string(sensor->intrinsics.height));
        } catch (const InputError& e) {
          c.Error("image", im.name, "unreadable: " + std::string(e.what()));
        }
      }
    }

    if (!im.gps) {
      c.Warning("image", im.name, "no GPS position");
    } else {
      const GpsFix& g = *im.gps;
      static const char* kAxis[] = {"x", "y", "z"};
      bool finite = true;
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(g.xyz[a])) {
          c.Error("image", im.name, std::string("GPS ") + kAxis[a] + " is " + Num(g.xyz[a]));
          finite = false;
        }
      if (finite) {
        if (g.xyz.z() < options.min_height_m || g.xyz.z() > options.max_height_m)
          c.Error("image", im.name,
                  "GPS height " + Num(g.xyz.z()) + " m is outside the plausible range [" +
                      Num(options.min_height_m) + ", " + Num(options.max_height_m) + "]");
        if (crs_info && crs_info->kind == geo::CrsKind::kGeographic &&
            (std::abs(g.xyz.y()) > 90 || std::abs(g.xyz.x()) > 360)) {
          c.Error("image", im.name,
                  "GPS longitude/latitude (" + Num(g.xyz.x()) + ", " + Num(g.xyz.y()) +
                      ") out of range");
        } else if (to_wgs84) {
          try {
            const Eigen::Vector3d ll = to_wgs84->Apply(g.xyz);
            if (!ll.allFinite() || std::abs(ll.y()) > 90)
              throw InputError("outside the CRS's domain");
          } catch (const InputError& e) {
            c.Error("image", im.name,
                    "GPS position cannot be transformed from " + project.crs + ": " + e.what());
          }
        }
      }
      CheckSigma(c, "image", im.name, "GPS", g.sigma);
    }
    if (im.attitude) CheckAttitude(c, im);
  }

  // ---- control points
  std::map<std::string, int> point_count;
  for (const ControlPoint& cp : project.control_points) ++point_count[cp.id];
  reported_duplicates.clear();
  for (const ControlPoint& cp : project.control_points) {
    const char* kind = cp.type == PointType::kGcp ? "GCP" : "check point";
    if (cp.id.empty()) c.Error("control point", cp.id, "empty id");
    if (point_count[cp.id] > 1 && reported_duplicates.insert(cp.id).second)
      c.Error("control point", cp.id, "duplicate point id");
    if (!cp.xyz.allFinite())
      c.Error("control point", cp.id,
              "coordinates (" + Num(cp.xyz.x()) + ", " + Num(cp.xyz.y()) + ", " + Num(cp.xyz.z()) +
                  ") are not all numbers");
    CheckSigma(c, "control point", cp.id, "coordinate", cp.sigma);
    const size_t n = cp.observations.size();
    if (cp.type == PointType::kCp && n < 2)
      c.Error("control point", cp.id,
              std::string(kind) + " has " + std::to_string(n) + " observation" +
                  (n == 1 ? "" : "s") + "; it needs at least 2 to be intersected and checked");
    if (cp.type == PointType::kGcp && n == 0)
      c.Warning("control point", cp.id, "GCP has no observations and is unused");
    std::set<std::string> images_seen;
    for (const Observation& o : cp.observations) {
      const std::string oid = cp.id + "@" + o.image;
      const Image* im = project.FindImage(o.image);
      if (!im) {
        c.Error("observation", oid, "names unknown image '" + o.image + "'");
        continue;
      }
      if (!images_seen.insert(o.image).second)
        c.Error("observation", oid, "the point is observed twice in this image");
      if (!o.px.allFinite()) {
        c.Error("observation", oid,
                "pixel coordinates (" + Num(o.px.x()) + ", " + Num(o.px.y()) + ") are not numbers");
        continue;
      }
      if (!(o.sigma_px > 0))
        c.Error("observation", oid, "sigma_px must be positive (got " + Num(o.sigma_px) + ")");
      if (const Sensor* s = project.FindSensor(im->sensor); s && !s->intrinsics.Contains(o.px))
        c.Error("observation", oid,
                "pixel (" + Num(o.px.x()) + ", " + Num(o.px.y()) + ") is outside the " +
                    std::to_string(s->intrinsics.width) + "x" +
                    std::to_string(s->intrinsics.height) + " image");
    }
  }

  // ---- DEM
  if (project.dem) {
    bool dem_ok = true;
    if (options.check_dem_file) {
      const fs::path file = project.Resolve(project.dem->path);
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        c.Error("dem", project.dem->path, "file not found: " + project.dem->path);
        dem_ok = false;
      } else {
        try {
          ReadImageSize(file);
        } catch (const InputError& e) {
          c.Error("dem", project.dem->path, "unreadable: " + std::string(e.what()));
          dem_ok = false;
        }
      }
    }
    if (dem_ok && options.dem_coverage) {
      try {
        for (auto& p : options.dem_coverage(project)) out.push_back(std::move(p));
      } catch (const InputError& e) {
        c.Error("dem", project.dem->path, std::string("coverage check failed: ") + e.what());
      }
    }
  }
  progress.Report(1.0, "checking images");
  return out;
}

}  // namespace aerotri
