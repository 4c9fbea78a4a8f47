// aerotri-cli run PROJECT [--matcher auto|M] [--scene auto|plane|dem] [--out DIR] [--settings FILE]
// [...] Chains the stages (core/pipeline/run.h) with the project's settings
// (core/pipeline/settings.h: project.json "settings" sections run, block, triangulation,
// adjustment), then a settings file and the flags on top; writes report.json, report.html and
// cameras.csv into the output folder (default: <project dir>/run) and stores the run in the
// project's workspace (run_store.h).

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/settings.h"
#include "core/project/json_text.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage =
    "run PROJECT [--matcher auto|flann|homography|dem|reconstructing] [--scene auto|plane|dem] "
    "[--out DIR]"
    " [--settings FILE.json] [--label TEXT] [--stored-matches] [--scene-term] [--rounds N] "
    "[--tau-px PX] [--tau-m M] [--loss NAME] "
    "[--no-precision]"
    " [--correspondences-from-truth [--truth-noise-px PX] [--truth-points-per-image N]"
    " [--truth-outliers F] [--seed N]]";

int RunRun(const Argv& argv, Progress& progress) {
  Args args("run", argv,
            {"matcher", "scene", "out", "rounds", "tau-px", "tau-m", "loss", "truth-noise-px",
             "truth-points-per-image", "truth-outliers", "seed", "settings", "label"},
            {"correspondences-from-truth", "scene-term", "no-precision", "stored-matches"});
  args.RequirePositional(1, kUsage);
  const Project project = LoadProject(args.positional()[0]);

  // Project defaults, then a settings file (same layout), then the flags.
  pipeline::RunOptions o = pipeline::RunOptionsFromProject(project);
  if (const auto file = args.Get("settings")) {
    std::ifstream in(*file, std::ios::binary);
    if (!in) throw InputError(Location{*file, 0, ""}, "cannot read the settings file");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    // Syntax errors and out-of-range numbers name the line, column and item.
    const nlohmann::json j = json_text::ParseJsonText(text, *file);
    o = pipeline::RunOptionsFromJson(j, o, *file, "", false);
  }
  if (const auto v = args.Get("matcher")) o.matcher = *v;
  if (args.Has("stored-matches")) o.run_matching = false;
  if (const auto scene = args.Get("scene")) {
    if (!pipeline::SceneSettingFromName(*scene, &o.scene))
      throw InputError("aerotri-cli run: --scene must be auto, plane or dem (got '" + *scene +
                       "')");
  }
  if (args.Has("scene-term")) o.scene_term = true;
  if (const auto v = args.GetInt("rounds")) o.adjustment.outliers.rounds = int(*v);
  if (const auto v = args.GetDouble("tau-px")) o.adjustment.outliers.max_reprojection_px = *v;
  if (const auto v = args.GetDouble("tau-m")) o.adjustment.outliers.max_scene_distance_m = *v;
  if (const auto v = args.Get("loss")) {
    const auto t = adjust::LossTypeFromString(*v);
    if (!t)
      throw InputError(
          "aerotri-cli run: --loss must be squared, huber, pseudo-huber, cauchy, "
          "blake-zisserman or corrupted-gaussian (got '" +
          *v + "')");
    o.adjustment.adjust.reprojection.loss.type = *t;
  }
  if (args.Has("no-precision")) o.adjustment.compute_precision = false;
  if (args.Has("correspondences-from-truth")) o.correspondences_from_truth = true;
  if (const auto v = args.GetDouble("truth-noise-px")) o.truth_correspondences.noise_px = *v;
  if (const auto v = args.GetInt("truth-points-per-image"))
    o.truth_correspondences.points_per_image = int(*v);
  if (const auto v = args.GetDouble("truth-outliers"))
    o.truth_correspondences.outlier_fraction = *v;
  if (const auto v = args.GetInt("seed")) o.truth_correspondences.seed = uint64_t(*v);
  if (args.Has("correspondences-from-truth"))  // the keypoint sigma is the simulated noise
    o.triangulation.tie_sigma_px = std::max(0.05, o.truth_correspondences.noise_px);
  // The gate: what `check` reports as an error stops the run before any stage (exit 1).
  for (const Problem& w : pipeline::GateBeforeRun(project, o, &progress))
    std::fprintf(stderr, "%s\n", w.ToString().c_str());

  const std::filesystem::path out = args.GetOr("out", (project.dir() / "run").string());
  // One writer per workspace for the whole run ("workspace in use by PID n" otherwise).
  const WorkspaceLock lock(Workspace::PathForProject(project.file));
  Workspace workspace(Workspace::PathForProject(project.file));
  const pipeline::RunResult r = pipeline::RunPipeline(project, workspace, o, progress);
  if (const auto failed = pipeline::FailedRunReason(r.report)) throw InputError(*failed);
  pipeline::WriteReport(r.report, r.state, out);
  const int64_t run_id = pipeline::SaveRun(workspace, project, o, r, args.GetOr("label", ""));

  const auto& a = r.report.adjustment;
  std::printf("run: %d images, %zu points, %d observations, %d outliers removed, sigma0 %.3f\n",
              r.report.images, size_t(a.points), a.observations, a.loop.removed_total,
              a.loop.final.sigma0);
  std::printf("reprojection rms %.3f px; check points %zu: rmse horizontal %.4f m, vertical %.4f m",
              a.reprojection.rms, a.check_points.count, a.check_points.rmse_horizontal,
              a.check_points.rmse_vertical);
  if (a.check_points.predicted_horizontal)
    std::printf(" (predicted %.4f / %.4f m)", *a.check_points.predicted_horizontal,
                *a.check_points.predicted_vertical);
  std::printf("\n");
  if (r.report.ground_truth)
    std::printf(
        "ground truth: camera position rmse %.4f m, rotation rmse %.5f deg, control point "
        "rmse %.4f m\n",
        r.report.ground_truth->camera_position_rmse_m,
        r.report.ground_truth->camera_rotation_rmse_deg, r.report.ground_truth->point_rmse_m);
  if (r.report.matching_from_truth)
    std::printf("NOTE: test-only correspondences synthesized from truth.json\n");
  for (const std::string& w : pipeline::ReportWarnings(r.report))
    std::printf("WARNING: %s\n", w.c_str());
  std::printf("wrote %s/report.json, report.html, cameras.csv; stored as run %lld in %s\n",
              out.string().c_str(), static_cast<long long>(run_id),
              workspace.path().string().c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"run", kUsage,
     "triangulate and adjust the block, write report.json, report.html and cameras.csv, store "
     "the run in the workspace",
     &RunRun});
}  // namespace

}  // namespace aerotri::cli
