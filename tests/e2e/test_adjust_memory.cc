// The adjustment's memory estimate (core/adjust/memory.h) against the memory an adjustment of a
// synthetic block really takes (the process' peak resident set before and after, with the
// outlier loop, the variance components and the precision as the pipeline runs them), and the
// refusal of a block that does not fit.

#include <gtest/gtest.h>
#include <sys/resource.h>

#include "core/adjust/bundle_adjuster.h"
#include "core/adjust/memory.h"
#include "tests/unit/test_adjust_synthetic.h"

using namespace aerotri;
using namespace aerotri::adjust;

namespace {

double PeakRssBytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return double(ru.ru_maxrss) * 1024.0;
}

}  // namespace

TEST(AdjustMemory, EstimateCoversTheMeasuredPeakWithoutWastingMemory) {
  test::SynthOptions so;
  so.strips = 4;
  so.per_strip = 10;
  so.tie_points = 20000;  // ~0.2 M observations: the adjustment dominates the peak
  so.noise_px = 0.5;
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  const MemoryEstimate e = EstimateAdjustmentMemory(
      int64_t(b.observations.size()), int64_t(b.points.size()), int64_t(b.cameras.size()), 16,
      SolverChoice::kAuto, /*precision=*/true);
  const double before = PeakRssBytes();
  AdjustOptions o;
  const OutlierLoopResult loop = AdjustWithOutlierRemoval(b, o, OutlierOptions{}, Progress::Null(),
                                                          FinalAdjustment::kAfterRemoval);
  AdjustSummary final = loop.final;
  EstimateTieVariance(b, o, VarianceComponentOptions{}, &final, Progress::Null());
  const Precision p = ComputePrecision(b, o, PrecisionOptions{}, final.sigma0, Progress::Null());
  EXPECT_TRUE(p.available) << p.message;
  const double used = PeakRssBytes() - before;
  std::printf("%zu observations, %zu points: estimate %.0f MB, measured peak growth %.0f MB\n",
              b.observations.size(), b.points.size(), e.total() / 1e6, used / 1e6);
  EXPECT_GE(e.total(), used);
  EXPECT_LE(e.total(), 3.0 * used);
}

TEST(AdjustMemory, ABlockThatDoesNotFitIsRefusedWithItsNumbers) {
  // 10,000 frames of 85k features: ~5e7 observations; the precision's dense camera block alone
  // is (6e4)^2 doubles.
  const MemoryEstimate big = EstimateAdjustmentMemory(50'000'000, 15'000'000, 10'000, 30,
                                                      SolverChoice::kIterativeSchur, true);
  EXPECT_GT(big.precision_bytes, 5e10);
  const std::string why = MemoryRefusal(big, 100e9);
  EXPECT_NE(why.find("GB"), std::string::npos) << why;
  EXPECT_NE(why.find("precision"), std::string::npos) << why;
  // Without the precision the solver (~84 GB) fits in 100 GB.
  const MemoryEstimate solver_only = EstimateAdjustmentMemory(50'000'000, 15'000'000, 10'000, 30,
                                                              SolverChoice::kIterativeSchur, false);
  EXPECT_EQ(MemoryRefusal(solver_only, 100e9), "");
  EXPECT_NE(MemoryRefusal(solver_only, 8e9).find("more memory"), std::string::npos);
  const auto available = AvailableMemoryBytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 1e8);
}
