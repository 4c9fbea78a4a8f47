// aerotri-cli demo [--out DIR] [--matcher M] [--scale S] [--seed N] [--correspondences-from-truth]
// The synthetic demo survey (core/synth preset "demo") into DIR/survey, then the whole run
// (core/pipeline/run.h) with its report.json, report.html and cameras.csv in DIR; the run is
// stored in the survey's workspace (core/pipeline/run_store.h).

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/synth/survey.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage =
    "demo [--out DIR] [--matcher auto|flann|homography|dem|reconstructing] [--scale S] [--seed N]"
    " [--correspondences-from-truth]";

int RunDemo(const Argv& argv, Progress& progress) {
  Args args("demo", argv, {"out", "matcher", "scale", "seed"}, {"correspondences-from-truth"});
  args.RequirePositional(0, kUsage);
  const std::filesystem::path out = args.GetOr("out", "aerotri-demo");
  synth::SurveyOptions so = synth::SurveyPreset("demo");
  if (const auto v = args.GetDouble("scale")) so.scale = *v;
  if (const auto v = args.GetInt("seed")) {
    if (*v < 0) throw InputError("aerotri-cli demo: --seed must be >= 0");
    so.seed = uint64_t(*v);
  }
  const bool from_truth = args.Has("correspondences-from-truth");
  if (from_truth) so.render_images = false;  // nothing to match
  auto p_synth = progress.Sub(0.0, 0.3, "survey: ");
  synth::GenerateSurvey(so, out / "survey", *p_synth);
  const Project project = LoadProject(out / "survey" / "project.json");
  pipeline::RunOptions o = pipeline::RunOptionsFromProject(project);
  // The demo survey has a DEM: the defaults (scene and matcher "auto") run it over the DEM with
  // the DEM-guided matcher, as `run` does for any project with a DEM.
  if (const auto m = args.Get("matcher")) o.matcher = *m;
  if (from_truth) pipeline::UseTruthCorrespondences(&o);        // the tie sigma as `run` sets it
  for (const Problem& w : pipeline::GateBeforeRun(project, o))  // as `run` (exit 1 on errors)
    std::fprintf(stderr, "%s\n", w.ToString().c_str());
  const WorkspaceLock lock(Workspace::PathForProject(project.file));  // one writer per workspace
  Workspace workspace(Workspace::PathForProject(project.file));
  auto p_run = progress.Sub(0.3, 1.0, "");
  const pipeline::RunResult r = pipeline::RunPipeline(project, workspace, o, *p_run);
  if (const auto failed = pipeline::FailedRunReason(r.report)) throw InputError(*failed);
  pipeline::WriteReport(r.report, r.state, out);
  const int64_t run_id = pipeline::SaveRun(workspace, project, o, r, "demo");

  const auto& a = r.report.adjustment;
  const double gsd = r.report.gsd_m.value_or(0);
  std::printf("demo: %d images, matcher %s, %zu correspondences verified\n", r.report.images,
              r.report.matching_method.c_str(), r.report.correspondences_verified);
  std::printf(
      "adjustment: %d points, %d observations, %d outliers removed, reprojection rms %.3f "
      "px, sigma0 %.3f\n",
      a.points, a.observations, a.loop.removed_total, a.reprojection.rms, a.loop.final.sigma0);
  std::printf("check points %zu: rmse horizontal %.4f m (%.2f GSD), vertical %.4f m (%.2f GSD)\n",
              a.check_points.count, a.check_points.rmse_horizontal,
              gsd > 0 ? a.check_points.rmse_horizontal / gsd : 0.0, a.check_points.rmse_vertical,
              gsd > 0 ? a.check_points.rmse_vertical / gsd : 0.0);
  if (r.report.ground_truth)
    std::printf("ground truth: camera position rmse %.4f m, rotation rmse %.5f deg\n",
                r.report.ground_truth->camera_position_rmse_m,
                r.report.ground_truth->camera_rotation_rmse_deg);
  if (r.report.matching_from_truth)
    std::printf("NOTE: test-only correspondences synthesized from truth.json\n");
  for (const std::string& w : pipeline::ReportWarnings(r.report))
    std::printf("WARNING: %s\n", w.c_str());
  std::printf(
      "wrote %s/report.json, report.html, cameras.csv (survey in %s/survey); stored as run %lld "
      "in %s\n",
      out.string().c_str(), out.string().c_str(), static_cast<long long>(run_id),
      workspace.path().string().c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"demo", kUsage, "generate the synthetic demo survey and run the whole pipeline on it",
     &RunDemo});
}  // namespace

}  // namespace aerotri::cli
