// aerotri-cli bench-matching PROJECT [--out FILE] [--methods LIST] [--scene plane|dem]
//                                    [--min-overlap F] [--threads N] [--force]
// Runs every matcher on the same stored features in one process (features are extracted first
// if the workspace lacks them, incrementally), prints a table and writes it as JSON with a
// "methods" array (one object per matcher, the report.json "matching" shape plus timings).
// Pairs come from view selection (core/selection, the project's "selection" settings; scene:
// the DEM when the project has one, else the ground plane); --min-overlap overrides O_ij.
// It may store features, so it holds the workspace lock like `run`. FILE is checked before any
// work (never the project's own files; an existing one needs --force) and replaced atomically.

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/overwrite.h"
#include "core/features/sift.h"
#include "core/matching/stage.h"
#include "core/pipeline/feature_store.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/settings.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/store/workspace_lock.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri::cli {
namespace {

std::vector<matching::MatcherKind> ParseMethods(const std::string& list) {
  std::vector<matching::MatcherKind> out;
  size_t start = 0;
  while (start <= list.size()) {
    const size_t comma = list.find(',', start);
    const std::string name =
        list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!name.empty()) {
      const auto kind = matching::ParseMatcher(name);
      if (!kind)
        throw InputError("aerotri-cli bench-matching: unknown method '" + name + "' (" +
                         matching::MatcherNameList() + ")");
      out.push_back(*kind);
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string Fmt(double v, const char* f = "%.2f") {
  if (v < 0) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

constexpr const char* kUsage =
    "bench-matching PROJECT [--out FILE] [--methods LIST] [--scene auto|plane|dem] "
    "[--min-overlap F] [--threads N] [--force]";

int RunBenchMatching(const Argv& argv, Progress& progress) {
  Args args("bench-matching", argv, {"out", "methods", "scene", "min-overlap", "threads"},
            {"force"});
  args.RequirePositional(1, kUsage);
  const Project project = LoadProject(args.positional()[0]);
  const auto out_file = args.Get("out");
  if (out_file) CheckOverwrite(*out_file, project.file, args.Has("force"));  // before any work
  const auto methods = ParseMethods(
      args.GetOr("methods", "flann-kdtree,flann-kmeans,homography,dem,reconstructing"));
  auto selection_options = pipeline::ProjectSelectionOptions::FromProject(project);
  if (const auto v = args.GetDouble("min-overlap")) {
    if (!(*v >= 0 && *v < 1))
      throw InputError("aerotri-cli bench-matching: --min-overlap must be in [0, 1)");
    selection_options.selection.min_overlap = *v;
  }
  std::optional<selection::SceneKind> scene_kind;
  if (const auto v = args.Get("scene"); v && !pipeline::SceneSettingFromName(*v, &scene_kind))
    throw InputError("aerotri-cli bench-matching: --scene must be auto, plane or dem (got '" + *v +
                     "')");

  const WorkspaceLock lock(Workspace::PathForProject(project.file));
  Workspace workspace(Workspace::PathForProject(project.file));
  SiftOptions sift = pipeline::SiftOptionsFromProject(project);
  matching::MatchingOptions options = pipeline::MatchingOptionsFromProject(project);
  if (const auto t = args.GetInt("threads")) {
    if (*t < 0) throw InputError("aerotri-cli bench-matching: --threads must be >= 0");
    sift.num_threads = options.num_threads = static_cast<int>(*t);
  }
  auto p_features = progress.Sub(0.0, 0.3, "features: ");
  const pipeline::ExtractionSummary extraction =
      pipeline::ExtractFeatures(pipeline::ImagesToExtract(project), workspace, sift, *p_features);
  auto p_scene = progress.Sub(0.3, 0.33, "scene: ");
  const pipeline::ProjectScene scene =
      pipeline::BuildProjectScene(project, scene_kind, *p_scene, &workspace);
  auto p_prepare = progress.Sub(0.33, 0.35, "prepare: ");
  const pipeline::MatchingInputs in =
      pipeline::PrepareMatching(project, workspace, scene.ForMatching(), scene.plane_z, *p_prepare);
  auto p_select = progress.Sub(0.35, 0.4, "view selection: ");
  const pipeline::ProjectSelection sel =
      pipeline::SelectViewsForProject(project, scene.ForSelection(), selection_options, *p_select);
  const std::vector<std::pair<int, int>> pairs =
      pipeline::MatchingPairsFromSelection(project, in, sel);
  size_t total_features = 0;
  for (const auto& im : in.images) total_features += im.features.size();
  const double mean_features =
      in.images.empty() ? 0.0 : static_cast<double>(total_features) / in.images.size();

  nlohmann::json out = {{"project", project.file.string()},
                        {"images", in.images.size()},
                        {"pairs", pairs.size()},
                        {"min_overlap", selection_options.selection.min_overlap},
                        {"scene", in.scene->Name()},
                        {"features_per_image_mean", mean_features},
                        {"feature_extraction",
                         {{"extracted", extraction.extracted},
                          {"skipped", extraction.skipped},
                          {"seconds", extraction.seconds}}},
                        {"methods", nlohmann::json::array()}};
  std::vector<matching::MatchingStatistics> stats;
  for (size_t m = 0; m < methods.size(); ++m) {
    auto sub = progress.Sub(0.4 + 0.6 * m / methods.size(), 0.4 + 0.6 * (m + 1) / methods.size(),
                            std::string(matching::MatcherName(methods[m])) + ": ");
    const matching::MatchingRun run = matching::MatchPairs(
        in.images, pairs, methods[m], in.scene.get(), in.plane_height, options, *sub);
    pipeline::StoreMatches(workspace, run);
    stats.push_back(run.statistics);
    out["methods"].push_back(matching::StatisticsToJson(run.statistics));
  }
  // Speed-up of every method's matching time against the FLANN kd-tree baseline.
  double flann_s = -1;
  for (const auto& s : stats)
    if (s.method == "flann-kdtree") flann_s = s.matching_s;
  for (size_t m = 0; m < stats.size(); ++m)
    out["methods"][m]["matching_speedup_vs_flann_kdtree"] =
        flann_s > 0 && stats[m].matching_s > 0 ? nlohmann::json(flann_s / stats[m].matching_s)
                                               : nlohmann::json(nullptr);

  std::printf("%zu images, %zu pairs, %.0f features/image, scene %s\n", in.images.size(),
              pairs.size(), mean_features, in.scene->Name().c_str());
  std::printf("%-13s %9s %8s %8s %8s %8s %9s %9s %8s %8s %7s\n", "method", "match_s", "adjust_s",
              "verify_s", "wall_s", "speedup", "all", "verified", "pred_bef", "pred_aft", "obs/pt");
  for (const auto& s : stats) {
    const double speedup = flann_s > 0 && s.matching_s > 0 ? flann_s / s.matching_s : -1;
    std::printf("%-13s %9s %8s %8s %8s %8s %9zu %9zu %8s %8s %7s\n", s.method.c_str(),
                Fmt(s.matching_s, "%.3f").c_str(), Fmt(s.adjustment_s, "%.3f").c_str(),
                Fmt(s.verification_s, "%.3f").c_str(), Fmt(s.wall_s).c_str(),
                Fmt(speedup, "%.1fx").c_str(), s.correspondences_all, s.correspondences_verified,
                Fmt(s.prediction_before_median_px).c_str(),
                Fmt(s.prediction_after_median_px).c_str(),
                Fmt(s.mean_observations_per_point).c_str());
  }
  std::fflush(stdout);
  if (out_file) WriteFileAtomically(*out_file, out.dump(2) + "\n");
  return 0;
}

const CommandRegistration kRegistration(
    {"bench-matching", kUsage,
     "run every matcher on the same stored features; table + JSON with a \"methods\" array",
     &RunBenchMatching});
}  // namespace
}  // namespace aerotri::cli
