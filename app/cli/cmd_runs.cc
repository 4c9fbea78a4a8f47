// aerotri-cli runs PROJECT
// Lists the runs stored in the project's workspace (core/pipeline/run_store.h), one per line:
// id, time, matcher, scene, points, reprojection RMS, CP RMSE horizontal / vertical, label.

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/run_store.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

const char* kUsage = "runs PROJECT";

int RunRuns(const Argv& argv, Progress&) {
  Args args("runs", argv, {}, {});
  args.RequirePositional(1, kUsage);
  const Project project = LoadProject(args.positional()[0]);
  const std::filesystem::path db = Workspace::PathForProject(project.file);
  if (!std::filesystem::exists(db)) {
    std::printf("no runs (no workspace yet)\n");
    return 0;
  }
  const Workspace workspace(db, Workspace::Mode::kReadOnly);  // never writes (read-only media)
  const auto runs = pipeline::ListRuns(workspace);
  // Column width of the matcher from the longest name (test-only sources have long ones).
  int w = 7;
  for (const pipeline::RunInfo& r : runs) w = std::max(w, int(r.matcher.size()));
  std::printf("%-4s %-20s  %-*s  %-5s  %7s  %7s  %8s  %8s  %s\n", "id", "created", w, "matcher",
              "scene", "points", "rms_px", "cp_h_m", "cp_v_m", "label");
  for (const pipeline::RunInfo& r : runs)
    std::printf("%-4lld %-20s  %-*s  %-5s  %7d  %7.3f  %8.4f  %8.4f  %s\n",
                static_cast<long long>(r.id), r.created.c_str(), w, r.matcher.c_str(),
                r.scene.c_str(), r.points, r.reprojection_rms_px, r.cp_rmse_horizontal_m,
                r.cp_rmse_vertical_m, r.label.c_str());
  if (runs.empty()) std::printf("no runs\n");
  return 0;
}

const CommandRegistration kRegistration({"runs", kUsage,
                                         "list the runs stored in the project's workspace",
                                         &RunRuns});
}  // namespace

}  // namespace aerotri::cli
