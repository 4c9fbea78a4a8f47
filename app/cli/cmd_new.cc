// aerotri-cli new PROJECT --images DIR [--poses CSV --poses-crs CRS --attitude rpy|opk|ypr-camera]
//     [--sensor f_mm=F,pixel_um=P | --sensor f_px=F] [--control FILE [--control-crs CRS]]
//     [--dem FILE --dem-vertical egm96|ellipsoidal] [--ground-height H] [--crs CRS] [--force]
// Builds a project headless from the importers (core/project/new_project.h), checks it with the
// gate `check` and `run` use (core/pipeline/checks.h) and saves it. An input error (a pose height
// of 1e308, a GCP pixel outside its image, a DEM that does not cover the block or cannot be
// placed) stops it with exit 1 before anything is written; what only a run needs (check point
// observations) does not: those problems and the warnings are printed, as `check` would.

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/checks.h"
#include "core/project/new_project.h"
#include "core/project/validation.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri::cli {
namespace {

constexpr const char* kUsage =
    "new PROJECT --images DIR [--poses CSV --poses-crs CRS --attitude rpy|opk|ypr-camera] "
    "[--sensor f_mm=F,pixel_um=P | --sensor f_px=F] [--control FILE [--control-crs CRS]] "
    "[--dem FILE --dem-vertical egm96|ellipsoidal] [--ground-height H] [--crs CRS] [--force]";

// "f_mm=35,pixel_um=4.6" or "f_px=7600".
void ParseSensor(const std::string& text, NewProjectOptions& o) {
  for (const std::string& part : Split(text, ",")) {
    const auto kv = Split(part, "=");
    const std::string key = kv.empty() ? "" : ToLower(Trim(kv[0]));
    const auto value = kv.size() == 2 ? ParseFiniteDouble(kv[1]) : std::nullopt;
    if (!value)
      throw InputError("aerotri-cli new: --sensor '" + text + "': '" + part +
                       "' is not KEY=NUMBER (keys f_mm, pixel_um, f_px)");
    if (key == "f_mm")
      o.f_mm = *value;
    else if (key == "pixel_um")
      o.pixel_um = *value;
    else if (key == "f_px")
      o.f_px = *value;
    else
      throw InputError("aerotri-cli new: --sensor: unknown key '" + key +
                       "' (keys f_mm, pixel_um, f_px)");
  }
}

int RunNew(const Argv& argv, Progress& progress) {
  Args args("new", argv,
            {"images", "poses", "poses-crs", "attitude", "sensor", "control", "control-crs", "dem",
             "dem-vertical", "crs", "ground-height"},
            {"force"});
  args.RequirePositional(1, kUsage);
  NewProjectOptions o;
  o.project_file = args.positional()[0];
  if (std::filesystem::exists(o.project_file) && !args.Has("force"))
    throw InputError(Location{o.project_file.string(), 0, ""},
                     "exists already; use --force to overwrite it");
  if (!args.Get("images"))
    throw InputError(std::string("aerotri-cli ") + kUsage + ": --images DIR is required");
  o.images_dir = *args.Get("images");
  if (auto v = args.Get("poses")) o.poses_csv = *v;
  o.poses_crs = args.GetOr("poses-crs", "");
  if (auto v = args.Get("attitude")) o.attitude = ParseAttitudeConvention(*v);
  if (auto v = args.Get("sensor")) ParseSensor(*v, o);
  if (auto v = args.Get("control")) o.control_file = *v;
  o.control_crs = args.GetOr("control-crs", "");
  if (auto v = args.Get("dem")) o.dem = *v;
  if (auto v = args.Get("dem-vertical")) {
    if (*v == "egm96")
      o.dem_vertical = DemRef::Vertical::kEgm96;
    else if (*v == "ellipsoidal")
      o.dem_vertical = DemRef::Vertical::kEllipsoidal;
    else
      throw InputError("aerotri-cli new: --dem-vertical '" + *v + "' is not egm96 or ellipsoidal");
  }
  o.crs = args.GetOr("crs", "");
  if (auto v = args.Get("ground-height")) {
    o.ground_plane_height = ParseFiniteDouble(*v);
    if (!o.ground_plane_height)
      throw InputError("aerotri-cli new: --ground-height '" + *v +
                       "' is not a finite number (metres, project CRS heights)");
  }

  auto build = progress.Sub(0.0, 0.8, "new");
  const Project project = CreateProject(o, *build);
  auto check = progress.Sub(0.8, 1.0, "check");
  pipeline::GateOptions gate;
  gate.purpose = pipeline::GateFor::kNewProject;
  gate.check_image_files = false;  // CreateProject has read every image's header
  gate.progress = check.get();
  const std::vector<Problem> problems = pipeline::ProjectProblems(WithAbsolutePaths(project), gate);
  pipeline::ThrowIfBlocked(project, problems, pipeline::GateFor::kNewProject);
  if (o.project_file.has_parent_path())
    std::filesystem::create_directories(o.project_file.parent_path());
  SaveProject(project, o.project_file);
  std::printf("created %s: %zu images, %zu sensors, %zu control points, CRS %s\n",
              o.project_file.string().c_str(), project.images.size(), project.sensors.size(),
              project.control_points.size(), project.crs.c_str());
  for (const Problem& p : problems) std::printf("%s\n", p.ToString().c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"new", kUsage, "create a project headless from images, poses, control points and a DEM",
     &RunNew});
}  // namespace
}  // namespace aerotri::cli
