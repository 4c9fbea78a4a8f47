#pragma once
// The features stage's store: SIFT (core/features, plain files in, features out) into the
// workspace, cached by the settings hash.

#include <vector>

#include "core/features/sift.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

class StageExecutor;

struct ExtractionSummary {
  size_t extracted = 0;  // images processed now
  size_t skipped = 0;    // images already in the workspace with the same settings hash
  size_t features = 0;   // keypoints written now
  double seconds = 0.0;  // wall clock
};

// Extracts every image not yet stored with options.Hash() (ExtractSiftFiles) and writes them to
// the workspace in input order inside one transaction: the workspace gives an image its id when
// it is first written and later stages read matches in id order, so the ids, and through them
// the run, do not depend on thread timing. On cancellation or error nothing is written (the
// workspace is unchanged) and the exception propagates (Cancelled, InputError naming the file).
// executor: where the features are computed (stage_executor.h); nullptr: ExtractSiftFiles here.
ExtractionSummary ExtractFeatures(const std::vector<ImageToExtract>& images, Workspace& workspace,
                                  const SiftOptions& options, Progress& progress,
                                  StageExecutor* executor = nullptr);

}  // namespace aerotri::pipeline
