#pragma once
// Where the features and matching stages compute (issue 19). RunPipeline (run.h) takes an
// optional StageExecutor: without one (the default, the GUI and a plain `aerotri-cli run`) both
// stages compute in this process; core/distributed's MPI executor spreads them over the ranks of
// an MPI job. Either way the stages themselves are unchanged: the features stage stores what the
// executor hands its sink, in input order, in its one transaction (feature_store.h), and the
// matching stage stores the returned run with StoreMatches. An executor must give exactly the
// results of the local functions it stands for (the same features, matches and statistics in
// the same order), so a distributed run is identical to a single-process one.

#include <functional>
#include <utility>
#include <vector>

#include "core/features/sift.h"
#include "core/matching/matcher.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/scene.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

class StageExecutor {
 public:
  virtual ~StageExecutor() = default;

  // The contract of ExtractSiftFiles (core/features/sift.h): sink(i, image) for images[i] in
  // input order, on the calling thread or under a lock; Cancelled / InputError propagate and the
  // sink sees no further image.
  virtual void ExtractSift(
      const std::vector<ImageToExtract>& images, const SiftOptions& options, Progress& progress,
      const std::function<void(size_t index, ExtractedImage&& image)>& sink) = 0;

  // The contract of matching::MatchPairs over the run's inputs and scene.
  virtual matching::MatchingRun MatchPairs(const MatchingInputs& inputs,
                                           const std::vector<std::pair<int, int>>& pairs,
                                           matching::MatcherKind kind, const ProjectScene& scene,
                                           const matching::MatchingOptions& options,
                                           Progress& progress) = 0;
};

}  // namespace aerotri::pipeline
