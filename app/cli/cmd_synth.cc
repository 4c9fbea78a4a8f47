// aerotri-cli synth --preset NAME --out DIR [--seed N] [--scale S] [--dem FILE]
// Writes a synthetic survey with ground truth (core/synth/survey.h) and prints a summary.

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/synth/survey.h"
#include "core/util/error.h"

namespace aerotri::cli {
namespace {

int RunSynth(const Argv& argv, Progress& progress) {
  const char* usage =
      "synth --preset NAME --out DIR [--seed N] [--scale S] [--dem FILE] [--dem-vertical "
      "egm96|ellipsoidal]"
      " [--nav ca|dgps|rtk|ppk] [--no-images] [--force]";
  Args args("synth", argv, {"preset", "out", "seed", "scale", "dem", "dem-vertical", "nav"},
            {"no-images", "force"});
  args.RequirePositional(0, usage);
  const auto out = args.Get("out");
  if (!out) throw InputError(std::string("aerotri-cli ") + usage + ": --out is required");
  synth::SurveyOptions options = synth::SurveyPreset(args.GetOr("preset", "demo"));
  if (const auto seed = args.GetInt("seed")) {
    if (*seed < 0)
      throw InputError("aerotri-cli synth: --seed must be >= 0 (got " + std::to_string(*seed) +
                       ")");
    options.seed = static_cast<uint64_t>(*seed);
  }
  if (const auto scale = args.GetDouble("scale")) options.scale = *scale;
  if (const auto dem = args.Get("dem")) options.dem_file = *dem;
  if (const auto v = args.Get("dem-vertical")) options.dem_vertical = *v;
  if (const auto nav = args.Get("nav"))
    options.nav = synth::NavErrorOptions::Preset(synth::ParseNavGrade(*nav));
  if (args.Has("no-images")) options.render_images = false;

  // A folder that already holds a project: replacing it needs --force, and then its workspace
  // goes too (its runs belong to the old survey and would attach themselves to the new one).
  // Not while a run writes it: the workspace lock is taken first ("workspace in use by PID").
  const std::filesystem::path dir = *out;
  if (std::filesystem::exists(dir / "project.json")) {
    if (!args.Has("force"))
      throw InputError(Location{(dir / "project.json").string(), 0, "--out"},
                       "holds a project already; pass --force to replace it (its workspace with "
                       "the stored runs is removed)");
    const std::filesystem::path db = Workspace::PathForProject(dir / "project.json");
    const WorkspaceLock lock(db);
    std::filesystem::remove_all(db.parent_path());
  }
  const synth::SurveyReport r = synth::GenerateSurvey(options, *out, progress);
  std::printf(
      "synth %s: %d images (%d rendered, %dx%d px, GSD %.3f m, flying height %.0f m), "
      "%d control observations, %zu buildings, %zu trees\n",
      options.preset.c_str(), r.images, r.rendered, options.sensor.Scaled(options.scale).width,
      options.sensor.Scaled(options.scale).height, r.gsd_m, r.flying_height_m, r.observations,
      r.buildings, r.trees);
  std::printf("time: scene %.1f s, rendering %.1f s, total %.1f s (CPU %.1f s)\n", r.seconds_scene,
              r.seconds_render, r.seconds_total, r.cpu_seconds);
  std::printf("wrote %s/project.json\n", out->c_str());
  return 0;
}

const CommandRegistration kRegistration(
    {"synth",
     "synth --preset demo|mountain|oblique|block-10k --out DIR [--seed N] [--scale S] [--dem FILE]"
     " [--dem-vertical egm96|ellipsoidal] [--nav ca|dgps|rtk|ppk] [--no-images]",
     "generate a synthetic survey with ground truth (project.json, truth.json, images/)",
     &RunSynth});
}  // namespace

}  // namespace aerotri::cli
