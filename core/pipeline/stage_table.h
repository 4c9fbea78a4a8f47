#pragma once
// The stages of a run, in one table (DESIGN.md §2, issue 16): id, name, progress weight and the
// function that runs it. RunPipeline (run.h) walks the table; the CLI's progress line, the GUI's
// per-stage bars and the tests all read the stages and their progress ranges from here, so no
// progress split is written twice.
//
// Progress: each stage runs under progress.Sub(begin, end, name + ": ", int(id)), so every
// report carries the stage id (ProgressUpdate::stage, core/util/progress.h) and the fraction of
// the stage done. A run of a subset of the stages (stored matches, test-only correspondences,
// --until) spreads the whole [0, 1] over the stages it runs, in proportion to their weights.

#include <span>
#include <string>
#include <utility>
#include <vector>

namespace aerotri::pipeline {

struct RunOptions;
struct RunContext;  // the state a run's stages share (run_context.h, internal)

enum class Stage : int {
  kFeatures,       // SIFT into the workspace (cached by settings hash)
  kScene,          // ground plane or DEM, once for selection, matching and the adjustment
  kViewSelection,  // footprints, O_ij and the view-angle test: the pairs to match
  kMatching,       // guided matching, verified matches into the workspace
  kTriangulation,  // correspondences -> tracks -> DLT points
  kAdjustment,     // bundle adjustment with the outlier loop, precision, evaluation
  kReport,         // the run's report numbers (estimated systematics, ground truth)
};

struct StageInfo {
  Stage id;
  const char* name;  // lower case, one or two words: progress prefix, `run --until`, GUI key
  double weight;     // share of the progress of a run of every stage (the weights sum to 1)
  void (*run)(RunContext& context);
};

// Every stage, in the order a run executes them.
std::span<const StageInfo> StageTable();
const StageInfo& StageInfoOf(Stage stage);
// The stage of a name ("view selection"; also "view-selection"); nullopt-like: false when none.
bool ParseStage(const std::string& name, Stage* stage);
// "features, scene, view selection, ..." (for messages and usage).
std::string StageNameList();

// The stages a run executes: every stage up to `last`, without features, view selection and
// matching when the run uses stored matches (run_matching = false) or test-only
// correspondences.
struct StagePlan {
  std::vector<Stage> stages;

  bool Has(Stage stage) const;
  // The stage's [begin, end] within the run's progress: the plan's stages share [0, 1] in
  // proportion to their weights. {0, 0} for a stage not in the plan.
  std::pair<double, double> Range(Stage stage) const;
};
StagePlan PlanStages(const RunOptions& options, Stage last = Stage::kReport);

}  // namespace aerotri::pipeline
