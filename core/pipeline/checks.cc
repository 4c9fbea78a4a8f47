#include "core/pipeline/checks.h"

#include <map>
#include <memory>

#include "core/dem/raster.h"
#include "core/dem/view.h"
#include "core/geo/georeference.h"
#include "core/util/error.h"

namespace aerotri::pipeline {
namespace {

constexpr std::string_view kOutside =
    "footprint not covered by the DEM %1 (%2 of its corner/centre points outside)";
constexpr std::string_view kVoids =
    "footprint touches voids of the DEM %1 (%2 points; they will "
    "be filled)";
constexpr std::string_view kUnreadable = "DEM coverage cannot be checked: %1";

Problem MakeProblem(Problem::Severity severity, std::string kind, std::string id,
                    std::string_view text, std::vector<std::string> args) {
  Problem p;
  p.severity = severity;
  p.kind = std::move(kind);
  p.id = std::move(id);
  p.text = std::string(text);
  p.args = std::move(args);
  p.message = FormatProblemText(p.text, p.args);
  return p;
}

// ENU height of the ground plane the footprints are cut with.
double GroundPlaneZ(const Project& project, const geo::Georeference& georef) {
  const Eigen::Vector3d centre_map = georef.GeodeticToMap(georef.frame().origin());
  double ground_h = centre_map.z();
  if (project.ground_plane_height) {
    ground_h = *project.ground_plane_height;
  } else {
    int n = 0;
    double sum = 0.0;
    for (const auto& cp : project.control_points)
      if (cp.xyz.allFinite()) sum += cp.xyz.z(), ++n;
    if (n > 0) ground_h = sum / n;
  }
  return georef.MapToEnu({centre_map.x(), centre_map.y(), ground_h}).z();
}

}  // namespace

std::vector<Problem> DemCoverageProblems(const Project& project, const CoverageCameraFn& camera) {
  std::vector<Problem> out;
  if (!project.dem) return out;
  std::unique_ptr<geo::Georeference> georef;  // not movable (PROJ handle)
  try {
    georef = std::make_unique<geo::Georeference>(project.crs, ProjectOrigin(project));
  } catch (const InputError&) {
    return out;  // the CRS problem is reported by ValidateProject
  }
  const double plane_z = GroundPlaneZ(project, *georef);

  std::vector<Eigen::Vector3d> points;
  std::vector<size_t> image_of_point;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    CoverageCamera cam;
    if (camera) {
      cam = camera(im);
    } else {
      const Sensor* sensor = project.FindSensor(im.sensor);
      if (!sensor || !sensor->intrinsics.Check().empty()) continue;
      cam.intrinsics = &sensor->intrinsics;
      try {
        cam.pose = MeasuredPose(project, im, *georef);
      } catch (const InputError&) {
        continue;  // reported by the GPS checks
      }
    }
    if (!cam.pose || !cam.intrinsics) continue;
    const Intrinsics& k = *cam.intrinsics;
    const double height = std::max(1.0, cam.pose->C.z() - plane_z);
    const Eigen::Vector2d px[] = {{-0.5, -0.5},
                                  {k.width - 0.5, -0.5},
                                  {k.width - 0.5, k.height - 0.5},
                                  {-0.5, k.height - 0.5},
                                  {0.5 * (k.width - 1), 0.5 * (k.height - 1)}};
    for (const auto& p : px)
      // Oblique corners above the horizon or very far away are not part of the footprint.
      if (auto g = dem::BackProjectToPlane(k, *cam.pose, p, plane_z, 10.0 * height)) {
        points.push_back(*g);
        image_of_point.push_back(i);
      }
  }
  if (points.empty()) return out;
  dem::DemCoverage cov;
  try {
    cov =
        dem::CheckDemCoverage(project.Resolve(project.dem->path).string(), georef->frame(), points);
  } catch (const std::exception& e) {
    out.push_back(
        MakeProblem(Problem::Severity::kError, "dem", project.dem->path, kUnreadable, {e.what()}));
    return out;
  }
  std::map<size_t, int> outside, in_void;
  for (size_t k : cov.outside) ++outside[image_of_point[k]];
  for (size_t k : cov.in_void) ++in_void[image_of_point[k]];
  for (const auto& [i, n] : outside)
    out.push_back(MakeProblem(Problem::Severity::kError, "image", project.images[i].name, kOutside,
                              {project.dem->path, std::to_string(n)}));
  for (const auto& [i, n] : in_void)
    out.push_back(MakeProblem(Problem::Severity::kWarning, "image", project.images[i].name, kVoids,
                              {project.dem->path, std::to_string(n)}));
  return out;
}

const std::vector<std::string_view>& CheckTexts() {
  static const std::vector<std::string_view> texts = {kOutside, kVoids, kUnreadable};
  return texts;
}

}  // namespace aerotri::pipeline
