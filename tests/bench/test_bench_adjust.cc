// Benchmark (label bench): bundle adjustment time against the number of image observations,
// 1e5 .. 1e6, on synthetic nadir blocks (GPS + INS priors, 0.5 px noise, 6 fixed GCPs,
// initial values from the priors). Prints one line per size; asserts only convergence.
// Run: ctest -L bench -R test_bench_adjust --output-on-failure  (or the binary directly,
// optionally with AEROTRI_BENCH_MAX_OBS=300000 to stop earlier).

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/adjust/bundle_adjuster.h"
#include "tests/unit/test_adjust_synthetic.h"

using namespace aerotri;

TEST(BenchAdjust, TimeAgainstObservations) {
  double max_obs = 1.05e6;
  if (const char* env = std::getenv("AEROTRI_BENCH_MAX_OBS")) max_obs = std::atof(env);
  std::printf("%10s %8s %8s %6s %10s %10s %8s %s\n", "obs", "cameras", "points", "iter", "solve_s",
              "s/iter", "sigma0", "solver");
  // (strips, images per strip, tie points) chosen for ~1e5, 3e5, 1e6 observations.
  const int sizes[][3] = {{6, 16, 11000}, {10, 24, 33000}, {16, 40, 110000}};
  for (const auto& s : sizes) {
    test::SynthOptions so;
    so.strips = s[0];
    so.per_strip = s[1];
    so.tie_points = s[2];
    so.noise_px = 0.5;
    so.cps = 0;
    so.seed = 3;
    test::Synth synth = test::MakeSynth(so);
    if (double(synth.block.observations.size()) > max_obs) break;
    synth.block.mounting.boresight_deg.setZero();
    test::InitialiseFromPriors(synth.block);
    adjust::AdjustOptions o;
    o.max_iterations = 30;
    const auto t0 = std::chrono::steady_clock::now();
    const adjust::AdjustSummary sum = adjust::Adjust(synth.block, o, Progress::Null());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(sum.usable) << sum.termination;
    EXPECT_NEAR(sum.sigma0, 1.0, 0.1);
    std::printf("%10d %8d %8d %6d %10.2f %10.3f %8.3f %s\n", sum.observations, sum.cameras,
                sum.points, sum.iterations, t, t / std::max(1, sum.iterations), sum.sigma0,
                sum.solver.c_str());
    std::fflush(stdout);
  }
}
