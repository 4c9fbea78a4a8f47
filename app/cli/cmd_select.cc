// aerotri-cli select PROJECT [--scene plane|dem] [--out FILE] [--force]
// Pose-based view selection. Writes the pairs as JSON to FILE (if given) and to
// <project dir>/workspace/selection.json, stores it in the workspace database as the latest
// selection of its scene (what the GUI's view graph shows), and prints the number of pairs.
// It writes the workspace, so it holds the workspace lock like `run`; FILE must not be the
// project's own files, and an existing FILE needs --force (app/cli/overwrite.h). Both JSON files
// are replaced atomically.

#include <cstdio>
#include <filesystem>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/overwrite.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

constexpr const char* kUsage = "select PROJECT [--scene auto|plane|dem] [--out FILE] [--force]";

void WriteJson(const std::filesystem::path& path, const nlohmann::ordered_json& j) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  WriteFileAtomically(path, j.dump(1) + "\n");
}

int RunSelect(const Argv& argv, Progress& progress) {
  Args args("select", argv, {"scene", "out"}, {"force"});
  args.RequirePositional(1, kUsage);
  std::optional<selection::SceneKind> kind;
  if (const auto v = args.Get("scene"); v && !pipeline::SceneSettingFromName(*v, &kind))
    throw InputError("aerotri-cli select: --scene must be 'auto', 'plane' or 'dem' (got '" + *v +
                     "')");
  const Project project = LoadProject(args.positional()[0]);
  const auto out = args.Get("out");
  if (out) CheckOverwrite(*out, project.file, args.Has("force"));  // before any work
  const WorkspaceLock lock(Workspace::PathForProject(project.file));
  const auto options = pipeline::ProjectSelectionOptions::FromProject(project);
  auto p_scene = progress.Sub(0.0, 0.4, "scene: ");
  Workspace scene_workspace(Workspace::PathForProject(project.file));
  const pipeline::ProjectScene scene =
      pipeline::BuildProjectScene(project, kind, *p_scene, &scene_workspace);
  auto p_select = progress.Sub(0.4, 1.0, "view selection: ");
  const pipeline::ProjectSelection s =
      pipeline::SelectViewsForProject(project, scene.ForSelection(), options, *p_select);
  const nlohmann::ordered_json j = pipeline::SelectionToJson(s, options.selection);
  WriteJson(project.dir() / "workspace" / "selection.json", j);
  {
    Workspace workspace(Workspace::PathForProject(project.file));
    pipeline::SaveSelection(workspace,
                            pipeline::MakeStoredSelection(project, s, options.selection));
  }
  if (out) WriteJson(*out, j);
  std::printf("%zu pairs\n", s.result.pairs.size());
  return 0;
}

const CommandRegistration kRegistration(
    {"select", kUsage, "pose-based view selection; writes the pairs as JSON and prints their count",
     &RunSelect});
}  // namespace

}  // namespace aerotri::cli
