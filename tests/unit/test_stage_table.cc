// The stage table (core/pipeline/stage_table.h): which stages a run executes and the share of
// the progress each gets. The GUI's bars and the CLI's progress line read these ranges, and
// every report carries its stage (test_e2e_cancel checks a real run against the plan).

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/pipeline/run.h"
#include "core/pipeline/stage_table.h"
#include "core/util/progress.h"

using namespace aerotri;
using pipeline::Stage;

namespace {

std::vector<Stage> Plan(const pipeline::RunOptions& o, Stage last = Stage::kReport) {
  return pipeline::PlanStages(o, last).stages;
}

// The plan's ranges tile [0, 1] in order, each in proportion to its stage's weight.
void ExpectRangesTileTheRun(const pipeline::StagePlan& plan) {
  double total = 0;
  for (Stage s : plan.stages) total += pipeline::StageInfoOf(s).weight;
  double at = 0;
  for (Stage s : plan.stages) {
    const auto [begin, end] = plan.Range(s);
    EXPECT_NEAR(begin, at, 1e-12) << pipeline::StageInfoOf(s).name;
    EXPECT_NEAR(end - begin, pipeline::StageInfoOf(s).weight / total, 1e-12);
    at = end;
  }
  EXPECT_NEAR(at, 1.0, 1e-12);
}

}  // namespace

TEST(StageTable, EveryStageOnceWithANameAndAWeightSummingToOne) {
  std::set<std::string> names;
  std::set<int> ids;
  double sum = 0;
  for (const pipeline::StageInfo& s : pipeline::StageTable()) {
    EXPECT_TRUE(names.insert(s.name).second) << s.name;
    EXPECT_TRUE(ids.insert(int(s.id)).second) << s.name;
    EXPECT_GT(s.weight, 0) << s.name;
    EXPECT_NE(s.run, nullptr) << s.name;
    EXPECT_EQ(&pipeline::StageInfoOf(s.id), &s);
    Stage parsed;
    ASSERT_TRUE(pipeline::ParseStage(s.name, &parsed)) << s.name;
    EXPECT_EQ(parsed, s.id);
    sum += s.weight;
  }
  EXPECT_EQ(names.size(), 7u);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  Stage parsed;
  EXPECT_TRUE(pipeline::ParseStage("view-selection", &parsed));  // a shell-friendly spelling
  EXPECT_EQ(parsed, Stage::kViewSelection);
  EXPECT_FALSE(pipeline::ParseStage("bundle", &parsed));
}

TEST(StageTable, ThePlanFollowsTheOptions) {
  pipeline::RunOptions o;
  const std::vector<Stage> all = {Stage::kFeatures, Stage::kScene,         Stage::kViewSelection,
                                  Stage::kMatching, Stage::kTriangulation, Stage::kAdjustment,
                                  Stage::kReport};
  EXPECT_EQ(Plan(o), all);
  // Matching only (the GUI with its adjustment off, `run --until matching`).
  EXPECT_EQ(Plan(o, Stage::kMatching), std::vector<Stage>(all.begin(), all.begin() + 4));
  // Stored matches: no features, view selection or matching.
  o.run_matching = false;
  const std::vector<Stage> stored = {Stage::kScene, Stage::kTriangulation, Stage::kAdjustment,
                                     Stage::kReport};
  EXPECT_EQ(Plan(o), stored);
  // Stopping after a skipped stage stops there, not at the end.
  EXPECT_EQ(Plan(o, Stage::kMatching), std::vector<Stage>{Stage::kScene});
  // Test-only correspondences skip them too, whatever run_matching says.
  o.run_matching = true;
  o.correspondences_from_truth = true;
  EXPECT_EQ(Plan(o), stored);
  EXPECT_EQ(Plan(o, Stage::kScene), std::vector<Stage>{Stage::kScene});
}

TEST(StageTable, RangesTileTheProgressOfEveryPlan) {
  pipeline::RunOptions o;
  ExpectRangesTileTheRun(pipeline::PlanStages(o));
  ExpectRangesTileTheRun(pipeline::PlanStages(o, Stage::kMatching));
  o.run_matching = false;
  const pipeline::StagePlan stored = pipeline::PlanStages(o);
  ExpectRangesTileTheRun(stored);
  EXPECT_EQ(stored.Range(Stage::kMatching), (std::pair<double, double>{0, 0}));
  EXPECT_FALSE(stored.Has(Stage::kFeatures));
  EXPECT_TRUE(stored.Has(Stage::kAdjustment));
}

// A report from inside a stage's Sub carries the stage and the stage's own fraction, through
// further untagged subs; the nearest tag wins.
TEST(StageTable, ReportsCarryTheStageAndItsFraction) {
  std::vector<ProgressUpdate> seen;
  CallbackProgress root([&](const ProgressUpdate& u) { seen.push_back(u); });
  auto stage = root.Sub(0.2, 0.6, "matching: ", int(Stage::kMatching));
  auto inner = stage->Sub(0.5, 1.0, "dem: ");
  inner->Report(0.5, "pair 3/4");
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].stage, int(Stage::kMatching));
  EXPECT_DOUBLE_EQ(seen[0].stage_fraction, 0.75);
  EXPECT_DOUBLE_EQ(seen[0].fraction, 0.2 + 0.75 * 0.4);
  EXPECT_EQ(seen[0].message, "matching: dem: pair 3/4");
  auto nested = inner->Sub(0.0, 1.0, "", int(Stage::kScene));
  nested->Report(0.25, "x");
  EXPECT_EQ(seen.back().stage, int(Stage::kScene));
  EXPECT_DOUBLE_EQ(seen.back().stage_fraction, 0.25);
  root.Report(0.1, "before any stage");
  EXPECT_EQ(seen.back().stage, -1);
}
