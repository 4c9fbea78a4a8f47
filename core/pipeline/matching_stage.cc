#include "core/pipeline/matching_stage.h"

#include <chrono>

#include "core/features/sift.h"
#include "core/matching/stage.h"
#include "core/selection/project_selection.h"
#include "core/util/error.h"

namespace aerotri::pipeline {

std::vector<std::pair<int, int>> MatchingPairsFromSelection(
    const Project& project, const matching::MatchingInputs& in,
    const selection::ProjectSelection& sel) {
  std::vector<int> match_of_project(project.images.size(), -1);
  for (size_t k = 0; k < in.project_index.size(); ++k)
    match_of_project[in.project_index[k]] = int(k);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& vp : sel.result.pairs) {
    const int a = match_of_project[sel.image_index[vp.i]];
    const int b = match_of_project[sel.image_index[vp.j]];
    if (a >= 0 && b >= 0) pairs.emplace_back(a, b);
  }
  if (pairs.empty())
    throw InputError(Location{project.file.string(), 0, "images"},
                     "view selection found no overlapping image pairs with features");
  return pairs;
}

MatchingStageSummary run_matching(const Project& project, Workspace& workspace,
                                  const ProjectScene& scene, const MatchingStageOptions& options,
                                  Progress& progress) {
  const auto kind = matching::ParseMatcher(options.method);
  if (!kind)
    throw InputError(Location{"", 0, "matcher '" + options.method + "'"},
                     "unknown matcher (" + matching::MatcherNameList() + ")");
  MatchingStageSummary s;
  s.method = matching::MatcherName(*kind);
  using clock = std::chrono::steady_clock;
  auto since = [](clock::time_point t) {
    return std::chrono::duration<double>(clock::now() - t).count();
  };

  auto t = clock::now();
  const SiftOptions sift = matching::SiftOptionsFromProject(project);
  auto p_features = progress.Sub(0.0, 0.4, "features: ");
  ExtractFeatures(matching::ImagesToExtract(project), workspace, sift, *p_features);
  s.features_s = since(t);

  t = clock::now();
  auto p_prepare = progress.Sub(0.4, 0.45, "prepare: ");
  const matching::MatchingInputs in =
      matching::PrepareMatching(project, workspace, scene.ForMatching(), scene.plane_z, *p_prepare);
  const auto selection_options = selection::ProjectSelectionOptions::FromProject(project);
  auto p_select = progress.Sub(0.45, 0.5, "view selection: ");
  const selection::ProjectSelection sel =
      selection::SelectViewsForProject(project, scene.ForSelection(), selection_options, *p_select);
  const std::vector<std::pair<int, int>> pairs = MatchingPairsFromSelection(project, in, sel);
  s.view_selection_s = since(t);
  s.pairs = pairs.size();
  s.min_overlap = selection_options.selection.min_overlap;
  s.max_angle_deg = selection_options.selection.max_angle_deg;
  s.selection = sel;
  s.selection_options = selection_options.selection;

  t = clock::now();
  const matching::MatchingOptions mo = matching::MatchingOptionsFromProject(project);
  auto p_match = progress.Sub(0.5, 1.0, s.method + ": ");
  const matching::MatchingRun run =
      matching::MatchPairs(in.images, pairs, *kind, in.scene.get(), in.plane_height, mo, *p_match);
  matching::StoreMatches(workspace, run);
  s.matching_s = since(t);
  s.correspondences_all = run.statistics.correspondences_all;
  s.correspondences_verified = run.statistics.correspondences_verified;
  if (run.statistics.prediction_before_median_px >= 0)
    s.prediction_before_median_px = run.statistics.prediction_before_median_px;
  if (run.statistics.prediction_after_median_px >= 0)
    s.prediction_after_median_px = run.statistics.prediction_after_median_px;
  return s;
}

}  // namespace aerotri::pipeline
