// aerotri-cli runs PROJECT
// Lists the runs stored in the project's workspace (core/pipeline/run_store.h), one per line:
// id, time, matcher, scene, points, reprojection RMS, CP RMSE horizontal / vertical, label.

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
  Workspace workspace(db);
  const auto runs = pipeline::ListRuns(workspace);
  std::printf(
      "id  created               matcher         scene  points  rms_px  cp_h_m   cp_v_m   label\n");
  for (const pipeline::RunInfo& r : runs)
    std::printf("%-3lld %-21s %-15s %-6s %-7d %-7.3f %-8.4f %-8.4f %s\n",
                static_cast<long long>(r.id), r.created.c_str(), r.matcher.c_str(), r.scene.c_str(),
                r.points, r.reprojection_rms_px, r.cp_rmse_horizontal_m, r.cp_rmse_vertical_m,
                r.label.c_str());
  if (runs.empty()) std::printf("no runs\n");
  return 0;
}

const CommandRegistration kRegistration({"runs", kUsage,
                                         "list the runs stored in the project's workspace",
                                         &RunRuns});
}  // namespace

}  // namespace aerotri::cli
