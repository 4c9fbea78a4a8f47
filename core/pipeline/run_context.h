#pragma once
// What the stages of one run share (internal to core/pipeline: run.cc walks the stage table,
// run_stages.cc holds the stage functions). A stage reads its inputs from here and leaves its
// outputs here, for the later stages and for the RunResult.

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/matching/stage.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/run.h"
#include "core/pipeline/stage_table.h"

namespace aerotri::pipeline {

struct RunContext {
  RunContext(const Project& p, Workspace& w, const RunOptions& o, RunResult& r)
      : project(p), workspace(w), options(o), result(r) {}

  const Project& project;
  Workspace& workspace;
  const RunOptions& options;
  RunResult& result;
  StagePlan plan;
  StageExecutor* executor = nullptr;  // features and matching elsewhere (nullptr: here)
  Progress* progress = nullptr;       // the running stage's share of the run's progress
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  SceneKind scene_kind = SceneKind::kPlane;
  std::string method;  // the matching method (stored name once matching ran)
  std::optional<MatchingInputs> matching_inputs;  // view selection -> matching
  std::vector<std::pair<int, int>> pairs;         // indices into matching_inputs
  std::optional<size_t> matched_all;  // correspondences before verification, when matched now
  Correspondences correspondences;
  AdjustmentStageOptions adjustment;  // the run's adjustment options after auto-systematics
  // What the completed stages committed to the workspace ("features of 21 images", "matches
  // (method dem)"), for RunCancelled.
  std::vector<std::string> kept;
};

}  // namespace aerotri::pipeline
