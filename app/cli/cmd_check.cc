// aerotri-cli check PROJECT
// Prints the project's problems one per line ("error: image 'IMG_3.tif': file not found: ..."),
// then a summary on stderr. Exit 1 if any error, 0 otherwise (warnings alone are fine).
// Besides ValidateProject it checks what core/project cannot see: the DEM's coverage of the
// footprints and the stage settings of `run` (core/pipeline/settings.h), so that a typo in
// project.json's "settings" is reported here and not only when a run starts.

#include <cstdio>
#include <map>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/dem/raster.h"
#include "core/dem/view.h"
#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "core/project/validation.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

// DEM coverage of the block's footprints (ValidationOptions::dem_coverage): the four image
// corners and the centre of every image with a measured pose, intersected with the ground plane
// (ground_plane_height, else the mean control point height, else 0), must lie on the DEM.
// core/dem cannot see core/project, so the link is made here.
std::vector<Problem> DemCoverageProblems(const Project& project) {
  std::vector<Problem> out;
  const geo::Georeference georef = MakeGeoreference(project);
  const Eigen::Vector3d centre_map = georef.GeodeticToMap(georef.frame().origin());
  double ground_h = 0.0;
  if (project.ground_plane_height) {
    ground_h = *project.ground_plane_height;
  } else {
    int n = 0;
    double sum = 0.0;
    for (const auto& cp : project.control_points)
      if (cp.xyz.allFinite()) sum += cp.xyz.z(), ++n;
    if (n > 0) ground_h = sum / n;
  }
  const double plane_z = georef.MapToEnu({centre_map.x(), centre_map.y(), ground_h}).z();

  std::vector<Eigen::Vector3d> points;
  std::vector<size_t> image_of_point;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    const Sensor* sensor = project.FindSensor(im.sensor);
    if (!sensor || !sensor->intrinsics.Check().empty()) continue;
    std::optional<Pose> pose;
    try {
      pose = MeasuredPose(project, im, georef);
    } catch (const InputError&) {
      continue;  // reported by the GPS checks
    }
    if (!pose) continue;
    const Intrinsics& k = sensor->intrinsics;
    const double height = std::max(1.0, pose->C.z() - plane_z);
    const Eigen::Vector2d px[] = {{-0.5, -0.5},
                                  {k.width - 0.5, -0.5},
                                  {k.width - 0.5, k.height - 0.5},
                                  {-0.5, k.height - 0.5},
                                  {0.5 * (k.width - 1), 0.5 * (k.height - 1)}};
    for (const auto& p : px)
      // Oblique corners above the horizon or very far away are not part of the footprint.
      if (auto g = dem::BackProjectToPlane(k, *pose, p, plane_z, 10.0 * height)) {
        points.push_back(*g);
        image_of_point.push_back(i);
      }
  }
  if (points.empty()) return out;
  const dem::DemCoverage cov =
      dem::CheckDemCoverage(project.Resolve(project.dem->path).string(), georef.frame(), points);
  std::map<size_t, int> outside, in_void;
  for (size_t k : cov.outside) ++outside[image_of_point[k]];
  for (size_t k : cov.in_void) ++in_void[image_of_point[k]];
  for (const auto& [i, n] : outside)
    out.push_back({Problem::Severity::kError, "image", project.images[i].name,
                   "footprint not covered by the DEM " + project.dem->path + " (" +
                       std::to_string(n) + " of its corner/centre points outside)"});
  for (const auto& [i, n] : in_void)
    out.push_back({Problem::Severity::kWarning, "image", project.images[i].name,
                   "footprint touches voids of the DEM " + project.dem->path + " (" +
                       std::to_string(n) + " points; they will be filled)"});
  return out;
}

int RunCheck(const Argv& argv, Progress& progress) {
  Args args("check", argv, {}, {});
  args.RequirePositional(1, "check PROJECT");
  const Project project = LoadProject(args.positional()[0]);
  ValidationOptions options;
  options.progress = &progress;
  options.dem_coverage = DemCoverageProblems;
  std::vector<Problem> problems = ValidateProject(project, options);
  try {
    (void)pipeline::RunOptionsFromProject(project);
  } catch (const InputError& e) {
    problems.push_back({Problem::Severity::kError, "project", "settings", e.what()});
  }
  int errors = 0, warnings = 0;
  for (const Problem& p : problems) {
    std::printf("%s\n", p.ToString().c_str());
    (p.IsError() ? errors : warnings)++;
  }
  std::fflush(stdout);
  std::fprintf(stderr, "%s: %d error%s, %d warning%s\n", args.positional()[0].c_str(), errors,
               errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s");
  return errors > 0 ? 1 : 0;
}

const CommandRegistration kRegistration(
    {"check", "check PROJECT", "validate a project: problems one per line; exit 1 on errors",
     &RunCheck});
}  // namespace
}  // namespace aerotri::cli
