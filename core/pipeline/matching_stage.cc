#include "core/pipeline/matching_stage.h"

#include "core/matching/stage.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/util/error.h"

namespace aerotri::pipeline {

std::vector<std::pair<int, int>> MatchingPairsFromSelection(const Project& project,
                                                            const MatchingInputs& in,
                                                            const pipeline::ProjectSelection& sel) {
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

}  // namespace aerotri::pipeline
