// aerotri-cli suggest PROJECT POINT [--run ID] [--all]
// Where a control point should appear in every image (core/pipeline/suggestions.h): the point
// located from its observations (intersection; or one ray cut with the DEM, or with the plane at
// the surveyed height without a DEM or where the ray misses it; or the surveyed coordinates),
// projected with the measured GPS/INS poses, or with the adjusted poses of the stored run ID.
// The first line names the source (and for one ray the surface it was cut with), then one line
// per image, best ranked first: image, predicted pixel x y, sigma_px (semi-major axis of the
// 1-sigma prediction ellipse, cameras taken as exact; "nan" when unknown), inside (1/0),
// observed (1/0). Images where the prediction falls outside are listed only with --all.

#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/suggestions.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage = "suggest PROJECT POINT [--run ID] [--all]";

const char* SourceName(sfm::PointSource s) {
  switch (s) {
    case sfm::PointSource::kNone:
      return "none";
    case sfm::PointSource::kSurveyed:
      return "surveyed";
    case sfm::PointSource::kSingleRay:
      return "single-ray";
    case sfm::PointSource::kTriangulated:
      return "triangulated";
  }
  return "?";
}

std::unique_ptr<pipeline::StoredRun> LoadRunArg(const Project& project, long long id) {
  const std::filesystem::path db = Workspace::PathForProject(project.file);
  if (!std::filesystem::exists(db))
    throw InputError(Location{db.string(), 0, "workspace"},
                     "no workspace yet; run `aerotri-cli run` first");
  const Workspace workspace(db, Workspace::Mode::kReadOnly);
  return std::make_unique<pipeline::StoredRun>(pipeline::LoadRun(workspace, id));
}

int RunSuggest(const Argv& argv, Progress&) {
  Args args("suggest", argv, {"run"}, {"all"});
  args.RequirePositional(2, kUsage);
  const Project project = LoadProject(args.positional()[0]);
  std::unique_ptr<pipeline::StoredRun> run;
  if (const auto id = args.GetInt("run")) run = LoadRunArg(project, *id);
  const pipeline::PointSuggestions s =
      pipeline::SuggestControlPoint(project, run.get(), args.positional()[1]);
  const Eigen::Vector3d& X = s.position.enu;
  const std::string note = s.position.note.empty() ? "" : " (" + s.position.note + ")";
  std::printf("# point %s: %s%s, ENU %.3f %.3f %.3f; poses: %s\n", args.positional()[1].c_str(),
              SourceName(s.position.source), note.c_str(), X.x(), X.y(), X.z(),
              run ? ("run " + std::to_string(run->info.id)).c_str() : "measured");
  std::printf("%-24s %10s %10s %9s %6s %8s\n", "image", "x", "y", "sigma_px", "inside", "observed");
  for (const sfm::Suggestion& g : s.images)
    if (g.inside || args.Has("all"))
      std::printf("%-24s %10.2f %10.2f %9.3f %6d %8d\n", g.image.c_str(), g.px.x(), g.px.y(),
                  g.sigma_px, g.inside ? 1 : 0, g.observed ? 1 : 0);
  return 0;
}

const CommandRegistration kRegistration(
    {"suggest", kUsage,
     "predicted pixel and precision of a control point in every image (for placing it)",
     &RunSuggest});
}  // namespace

}  // namespace aerotri::cli
