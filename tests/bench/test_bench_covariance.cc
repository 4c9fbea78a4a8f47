// bench (label bench): is the adjustment's covariance honest? Over 20 seeds of a small rendered
// demo survey run through the real pipeline (tests/support/accuracy_support.h), the check
// points' errors against the truth, divided by their predicted sigma, must have an RMS within
// [0.8, 1.25] on every axis, and the 95 % error ellipsoid must hold 90-99 % of the points.
// The mean error per axis must lie within 3 standard errors of zero (no bias).
// AEROTRI_BENCH_SEEDS (default 20) and AEROTRI_BENCH_SCALE (default 0.08) override the size.

#include <gtest/gtest.h>

#include <cstdlib>

#include "tests/support/accuracy_support.h"

using namespace aerotri;

TEST(CovarianceBench, NormalisedCheckPointErrorsOverTwentySeeds) {
  const char* seeds_env = std::getenv("AEROTRI_BENCH_SEEDS");
  const char* scale_env = std::getenv("AEROTRI_BENCH_SCALE");
  const int seeds = seeds_env ? std::atoi(seeds_env) : 20;
  const double scale = scale_env ? std::atof(scale_env) : 0.08;
  std::vector<test::SurveyAccuracy> runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.scale = scale;
    so.seed = uint64_t(seed);
    const auto dir = test::AccuracyTempDir("cov" + std::to_string(seed));
    runs.push_back(test::RunRealPipeline(so, dir));
    const auto& r = runs.back();
    std::printf(
        "seed %2d: GSD %.3f m, %zu verified, %d points, tie sigma %.3f px, sigma0 %.3f, %zu CPs: "
        "RMSE H %.4f V %.4f m, predicted E %.4f N %.4f U %.4f, mean E %+.4f N %+.4f U %+.4f "
        "(predicted %.4f %.4f %.4f)\n",
        seed, r.gsd_m, r.verified, r.points, r.tie_sigma_px, r.sigma0, r.cps.size(),
        r.rmse_horizontal, r.rmse_vertical, r.predicted.x(), r.predicted.y(), r.predicted.z(),
        r.mean.x(), r.mean.y(), r.mean.z(), r.cov_mean ? std::sqrt((*r.cov_mean)(0, 0)) : NAN,
        r.cov_mean ? std::sqrt((*r.cov_mean)(1, 1)) : NAN,
        r.cov_mean ? std::sqrt((*r.cov_mean)(2, 2)) : NAN);
    std::fflush(stdout);
    std::filesystem::remove_all(dir);
  }
  const test::CovarianceHonesty h = test::MeasureHonesty(runs);
  test::PrintHonesty("covariance bench", h);
  ASSERT_GE(h.points, size_t(10 * seeds));
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(h.normalised_rms[i], 0.8) << "axis " << i;
    EXPECT_LE(h.normalised_rms[i], 1.25) << "axis " << i;
    // The shared part: each survey's mean error against its predicted sigma (wider: one value
    // per survey, 20 values).
    EXPECT_GE(h.normalised_mean_rms[i], 0.65) << "axis " << i;
    EXPECT_LE(h.normalised_mean_rms[i], 1.5) << "axis " << i;
    EXPECT_LT(std::abs(h.mean[i]), 3 * h.mean_se[i]) << "axis " << i;
  }
  EXPECT_GE(h.inside_95, 0.90);
  EXPECT_LE(h.inside_95, 0.99);
}
