#pragma once
// The project and the workspace adapted to the features and matching modules (which take plain
// inputs): the "features" and "matching" settings of a project, its images as files, the posed
// images with their stored features, and the matches of a run into the workspace.
//
// Settings (Project::settings, all optional; defaults = the options structs' defaults): an
// unknown key or a value of the wrong type or range throws InputError naming
// "settings.<stage>.<key>" (option_schema.h).

#include <memory>
#include <utility>
#include <vector>

#include "core/features/sift.h"
#include "core/matching/matcher.h"
#include "core/matching/stage.h"
#include "core/pipeline/project_selection.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

SiftOptions SiftOptionsFromProject(const Project& project);
matching::MatchingOptions MatchingOptionsFromProject(const Project& project);

// Images of the project with their files, for ExtractFeatures (feature_store.h).
std::vector<ImageToExtract> ImagesToExtract(const Project& project);

struct MatchingInputs {
  std::vector<matching::MatchImage> images;     // images with a measured pose and stored features
  std::vector<int> project_index;               // index of images[k] in project.images
  double plane_height = 0;                      // ground plane, ENU z
  std::unique_ptr<matching::SceneModel> scene;  // the run's scene (DEM or ground plane)
};

// Loads everything the matchers need over the run's scene (BuildProjectScene: the DEM TIN or
// the ground plane, and the plane height in ENU z). Images without a measured pose or without
// stored features are skipped with a warning.
// MatchImage::group: the images of an Image::group whose exposure times all exist and span at
// most camera_group_max_span_s (a rig or sweep camera; strips and flights span far more).
MatchingInputs PrepareMatching(const Project& project, const Workspace& workspace,
                               std::unique_ptr<matching::SceneModel> scene, double plane_height,
                               Progress& progress, double camera_group_max_span_s = 2.0);

// Writes the verified matches of a run (method = MatcherName) in one transaction, replacing
// earlier matches of that method, with the run's statistics in the stage log.
void StoreMatches(Workspace& workspace, const matching::MatchingRun& run);

// The selected view pairs as indices into in.images (the images with features). Throws
// InputError naming the project when no selected pair has features in both images. Shared by
// the view selection stage and aerotri-cli bench-matching.
std::vector<std::pair<int, int>> MatchingPairsFromSelection(const Project& project,
                                                            const MatchingInputs& in,
                                                            const pipeline::ProjectSelection& sel);

}  // namespace aerotri::pipeline
