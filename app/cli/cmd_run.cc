// aerotri-cli run PROJECT [--out DIR] [--settings FILE] [--until STAGE] [flags of the schema]:
// chains the stages (core/pipeline/run.h) with the project's settings
// (core/pipeline/settings.h: project.json "settings" sections run, block, triangulation,
// adjustment), then a settings file and the flags on top; writes report.json, report.html and
// cameras.csv into the output folder (default: <project dir>/run) and stores the run in the
// project's workspace (run_store.h). --until STAGE stops after that stage of the stage table
// (core/pipeline/stage_table.h; e.g. "matching": features, view selection and matching into the
// workspace, no report and no stored run), the same subset the GUI runs with its adjustment off.
// --distributed (builds with AEROTRI_MPI): the command is one rank of an MPI job (mpirun -np N,
// srun); rank 0 runs the pipeline and alone opens the workspace, the other ranks compute the
// features and the matches rank 0 sends them (core/distributed/executor.h). MPI is initialised
// only with --distributed.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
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
#ifdef AEROTRI_MPI
#include "core/distributed/executor.h"
#include "core/distributed/session.h"
#endif

namespace aerotri::cli {
namespace {

// The flags that set settings come from the schema (settings.h RunSchema; docs/settings.md).
const std::string kUsage =
    "run PROJECT [--out DIR] [--settings FILE.json] [--label TEXT] "
    "[--until STAGE] [--distributed]" +
    pipeline::RunFlagsUsage() +
    "\n\nflags (each sets one settings key, after the project's "
    "settings and the settings file):\n" +
    pipeline::RunFlagsHelp() + "\n--until STAGE  stop after this stage (" +
    pipeline::StageNameList() +
    "); before the report nothing is stored as a run\n--distributed  one rank of an MPI job "
    "(mpirun -np N aerotri-cli run PROJECT --distributed): features and matching over the "
    "ranks, rank 0 writes the workspace";

// A run stopped after `last`: what its stages did (nothing is stored as a run).
int PrintPartialRun(const pipeline::RunReport& r, pipeline::Stage last) {
  std::printf("run until %s: %d images", pipeline::StageInfoOf(last).name, r.images);
  if (r.pairs) std::printf(", %zu pairs selected", *r.pairs);
  if (!r.matching_method.empty())
    std::printf(", %zu verified correspondences (%s)", r.correspondences_verified,
                r.matching_method.c_str());
  const char* sep = "; timings: ";
  for (const auto& [name, t] : {std::pair{"features", r.timings.features},
                                {"view selection", r.timings.view_selection},
                                {"matching", r.timings.matching}})
    if (t) {
      std::printf("%s%s %.1f s", sep, name, *t);
      sep = ", ";
    }
  std::printf("\n");
  std::printf("no run stored (it stops before the report)\n");
  return 0;
}

int RunRun(const Argv& argv, Progress& progress) {
  std::set<std::string> value_flags = {"out", "settings", "label", "until"};
  for (const std::string& f : pipeline::RunValueFlags()) value_flags.insert(f);
  const std::vector<std::string> switches = pipeline::RunSwitches();
  std::set<std::string> flags(switches.begin(), switches.end());
  flags.insert("distributed");
  Args args("run", argv, value_flags, flags);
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
  std::map<std::string, std::string> values;
  for (const std::string& f : pipeline::RunValueFlags())
    if (const auto v = args.Get(f)) values[f] = *v;
  std::set<std::string> given;
  for (const std::string& f : switches)
    if (args.Has(f)) given.insert(f);
  pipeline::ApplyRunFlags(values, given, &o);
  pipeline::Stage last = pipeline::Stage::kReport;
  if (const auto until = args.Get("until"); until && !pipeline::ParseStage(*until, &last))
    throw InputError(Location{"", 0, "--until '" + *until + "'"},
                     "unknown stage (" + pipeline::StageNameList() + ")");
  if (const auto p = o.Check(); !p.empty()) throw InputError("aerotri-cli run: " + p.front());
#ifdef AEROTRI_MPI
  // Rank 0 goes on below; the other ranks serve it until it is done (the Session's destructor
  // on rank 0 ends them, also when rank 0 fails).
  std::optional<distributed::Session> session;
  std::optional<distributed::MpiStageExecutor> executor;
  if (args.Has("distributed")) {
    session.emplace();
    if (session->rank() != 0) return distributed::RunWorker(*session, project, o, progress);
    executor.emplace(*session);
  }
  pipeline::StageExecutor* const stage_executor = executor ? &*executor : nullptr;
#else
  if (args.Has("distributed"))
    throw InputError(Location{"", 0, "--distributed"},
                     "this aerotri-cli is built without MPI (configure with -DAEROTRI_MPI=ON; "
                     "Debian: openmpi-bin libopenmpi-dev)");
  pipeline::StageExecutor* const stage_executor = nullptr;
#endif
  // The gate: what `check` reports as an error stops the run before any stage (exit 1).
  for (const Problem& w : pipeline::GateBeforeRun(project, o, &progress))
    std::fprintf(stderr, "%s\n", w.ToString().c_str());

  const std::filesystem::path out = args.GetOr("out", (project.dir() / "run").string());
  // One writer per workspace for the whole run ("workspace in use by PID n" otherwise).
  const WorkspaceLock lock(Workspace::PathForProject(project.file));
  Workspace workspace(Workspace::PathForProject(project.file));
  const pipeline::RunResult r =
      pipeline::RunPipeline(project, workspace, o, progress, last, stage_executor);
  if (last != pipeline::Stage::kReport) return PrintPartialRun(r.report, last);
  if (const auto failed = pipeline::FailedRunReason(r.report)) throw InputError(*failed);
  pipeline::WriteReport(r.report, r.state, out);
  const int64_t run_id = pipeline::SaveRun(workspace, project, o, r, args.GetOr("label", ""));

  const auto& a = r.report.adjustment;
  std::printf("run: %d images, %zu points, %d observations, %d outliers removed, sigma0 %.3f\n",
              r.report.images, size_t(a.points), a.observations, a.loop.removed_total,
              a.loop.final.sigma0);
  std::printf("reprojection rms %.3f px; ", a.reprojection.rms);
  if (a.check_points.count == 0)  // no zeros that read as a perfect result
    std::printf("no check points: the accuracy is not verified against independent points");
  else
    std::printf("check points %zu: rmse horizontal %.4f m, vertical %.4f m", a.check_points.count,
                a.check_points.rmse_horizontal, a.check_points.rmse_vertical);
  if (a.check_points.count > 0 && a.check_points.predicted_horizontal)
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
    {"run", kUsage.c_str(),
     "triangulate and adjust the block, write report.json, report.html and cameras.csv, store "
     "the run in the workspace",
     &RunRun});
}  // namespace

}  // namespace aerotri::cli
