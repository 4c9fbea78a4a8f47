#pragma once
// From the view selection to the pairs the matchers take (the view selection and matching
// stages of the stage table, run_stages.cc, and aerotri-cli bench-matching).

#include <utility>
#include <vector>

#include "core/matching/stage.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/project/project.h"

namespace aerotri::pipeline {

// The selected view pairs as indices into in.images (the images with features). Throws
// InputError naming the project when no selected pair has features in both images. Shared by
// the view selection stage and aerotri-cli bench-matching.
std::vector<std::pair<int, int>> MatchingPairsFromSelection(const Project& project,
                                                            const MatchingInputs& in,
                                                            const pipeline::ProjectSelection& sel);

}  // namespace aerotri::pipeline
