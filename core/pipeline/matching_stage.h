#pragma once
// The stages before triangulation, chained from the modules that provide them: features
// (core/features, SIFT into the workspace), view selection (core/selection, O_ij pairs) and
// guided matching (core/matching, verified matches into the workspace). Settings come from the
// project ("features", "selection", "matching"; see those modules).

#include <optional>
#include <string>

#include "core/matching/stage.h"
#include "core/pipeline/scene.h"
#include "core/project/project.h"
#include "core/selection/project_selection.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

struct MatchingStageOptions {
  std::string method = "dem";  // matching::ParseMatcher name
};

struct MatchingStageSummary {
  std::string method;  // stored method name (workspace matches)
  double features_s = 0, view_selection_s = 0, matching_s = 0;  // wall clock
  size_t pairs = 0;
  double min_overlap = 0, max_angle_deg = 0;
  size_t correspondences_all = 0, correspondences_verified = 0;
  std::optional<double> prediction_before_median_px, prediction_after_median_px;
  selection::ProjectSelection selection;          // the view selection matched on
  selection::SelectionOptions selection_options;  // its thresholds
};

// Throws InputError for an unknown method or when no image pair overlaps.
// The selected view pairs as indices into in.images (the images with features). Throws
// InputError naming the project when no selected pair has features in both images. Shared by
// run_matching and aerotri-cli bench-matching.
std::vector<std::pair<int, int>> MatchingPairsFromSelection(const Project& project,
                                                            const matching::MatchingInputs& in,
                                                            const selection::ProjectSelection& sel);

// Features, view selection and matching over the run's scene (BuildProjectScene).
MatchingStageSummary run_matching(const Project& project, Workspace& workspace,
                                  const ProjectScene& scene, const MatchingStageOptions& options,
                                  Progress& progress);

}  // namespace aerotri::pipeline
