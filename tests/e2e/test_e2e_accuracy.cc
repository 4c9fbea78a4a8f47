// e2e (label e2e): accuracy on the real pipeline. Rendered images -> SIFT -> the default guided
// matcher -> tracks -> adjustment (tests/support/accuracy_support.h), for every preset the tests
// use, at a test-sized scale, with at least 12 check points each; and `aerotri-cli demo`, the
// README's main job, itself. Check points are compared with the truth (truth.json), never with
// correspondences made from it.
//   horizontal CP RMSE <= 0.5 GSD, vertical <= 1 GSD (the oblique sweep preset: what its
//   geometry allows, see there);
//   measured / predicted RMSE per axis within [0.6, 1.6];
//   over 5 seeds of a small demo: normalised CP errors with an RMS within [0.6, 1.6] per axis
//   and 80-100 % inside the 95 % ellipsoid (the 20-seed bench, tests/bench, has the tight
//   bounds [0.8, 1.25] and 90-99 %).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/accuracy_support.h"
#include "tests/support/run_cli.h"

using namespace aerotri;
namespace fs = std::filesystem;

namespace {

// max_h_gsd / max_v_gsd: the targets in GSD (0.5 and 1 unless the preset's geometry cannot
// reach them, see the oblique test).
void ExpectGsdTargets(const char* what, const test::SurveyAccuracy& r, double max_h_gsd = 0.5,
                      double max_v_gsd = 1.0) {
  ASSERT_GE(r.cps.size(), 12u) << what;
  std::printf(
      "%s: GSD %.3f m, %zu verified, %d points, tie sigma %.3f px, sigma0 %.3f, %zu CPs: RMSE H "
      "%.4f m (%.2f GSD) V %.4f m (%.2f GSD), predicted per axis E %.4f N %.4f U %.4f, mean E "
      "%+.4f N %+.4f U %+.4f\n",
      what, r.gsd_m, r.verified, r.points, r.tie_sigma_px, r.sigma0, r.cps.size(),
      r.rmse_horizontal, r.rmse_horizontal / r.gsd_m, r.rmse_vertical, r.rmse_vertical / r.gsd_m,
      r.predicted.x(), r.predicted.y(), r.predicted.z(), r.mean.x(), r.mean.y(), r.mean.z());
  EXPECT_LE(r.rmse_horizontal, max_h_gsd * r.gsd_m) << what;
  EXPECT_LE(r.rmse_vertical, max_v_gsd * r.gsd_m) << what;
  const double h = r.rmse_horizontal / r.predicted.head<2>().norm();
  const double v = r.rmse_vertical / r.predicted.z();
  EXPECT_GE(h, 0.6) << what << ": horizontal measured / predicted";
  EXPECT_LE(h, 1.6) << what << ": horizontal measured / predicted";
  EXPECT_GE(v, 0.6) << what << ": vertical measured / predicted";
  EXPECT_LE(v, 1.6) << what << ": vertical measured / predicted";
}

}  // namespace

TEST(RealPipelineAccuracy, MountainPresetMeetsTheGsdTargets) {
  synth::SurveyOptions so = synth::SurveyPreset("mountain");
  so.scale = 0.08;
  const fs::path dir = test::AccuracyTempDir("mountain");
  ExpectGsdTargets("mountain", test::RunRealPipeline(so, dir));
  fs::remove_all(dir);
}

// The oblique preset flies a 300 mm sweep camera: frames 8 x 6 deg wide, so along the track
// the base is 4 % of the height and a check point's height comes from the few rays of the
// neighbouring strip. With the 0.5-1 px manual clicks the adjustment predicts about 1.45 GSD
// vertically (0.4 GSD per horizontal axis) and measures what it predicts (1.53 GSD, ratio 1.05,
// in the run of issue 14), so the test holds the preset to its own geometry: 0.6 / 1.7 GSD.
// A wider side overlap (0.6) made it worse (2.1 GSD: the check points move to the block edge).
TEST(RealPipelineAccuracy, ObliquePresetMeetsItsGeometrysTargets) {
  synth::SurveyOptions so = synth::SurveyPreset("oblique");
  so.scale = 0.08;
  const fs::path dir = test::AccuracyTempDir("oblique");
  ExpectGsdTargets("oblique", test::RunRealPipeline(so, dir), 0.6, 1.7);
  fs::remove_all(dir);
}

// The covariance the report prints beside every check point, over 5 seeds of a small demo.
TEST(RealPipelineAccuracy, CovarianceIsHonestOverFiveSeeds) {
  std::vector<test::SurveyAccuracy> runs;
  for (int seed = 101; seed <= 105; ++seed) {
    synth::SurveyOptions so = synth::SurveyPreset("demo");
    so.scale = 0.06;
    so.seed = uint64_t(seed);
    const fs::path dir = test::AccuracyTempDir("seed" + std::to_string(seed));
    runs.push_back(test::RunRealPipeline(so, dir));
    fs::remove_all(dir);
  }
  const test::CovarianceHonesty h = test::MeasureHonesty(runs);
  test::PrintHonesty("5 seeds", h);
  ASSERT_GE(h.points, 50u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(h.normalised_rms[i], 0.6) << "axis " << i;
    EXPECT_LE(h.normalised_rms[i], 1.6) << "axis " << i;
  }
  EXPECT_GE(h.inside_95, 0.80);
}

// `aerotri-cli demo`, as the README runs it (at a test-sized scale): exit 0, a complete
// report.json (DESIGN.md §6) and the accuracy targets against the truth.
TEST(RealPipelineAccuracy, CliDemoIsCompleteAndMeetsTheGsdTargets) {
  const fs::path dir = test::AccuracyTempDir("demo");
  const auto r = test::RunCli("demo --scale 0.1 --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(dir / "report.json");
  const nlohmann::json rep = nlohmann::json::parse(in);
  // Every key of DESIGN.md §6, with a finite number where a number belongs.
  auto number = [&](const nlohmann::json& j, const std::string& key) {
    EXPECT_TRUE(j.contains(key) && j[key].is_number() && std::isfinite(j[key].get<double>()))
        << key << " in " << j.dump().substr(0, 300);
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  };
  EXPECT_EQ(number(rep, "images"), 21);
  for (const char* k :
       {"features", "view_selection", "matching", "triangulation", "adjustment", "total"})
    number(rep["timings_s"], k);
  EXPECT_EQ(rep["view_selection"]["scene"], "dem");
  for (const char* k : {"pairs", "min_overlap", "max_angle_deg"}) number(rep["view_selection"], k);
  const auto& m = rep["matching"];
  EXPECT_EQ(m["method"], "dem");
  number(m, "correspondences_all");
  EXPECT_GT(number(m, "correspondences_verified"), 10000);
  number(m["prediction_error_px"], "before_median");
  EXPECT_LT(number(m["prediction_error_px"], "after_median"), 3.0);
  number(m, "mean_observations_per_point");
  const auto& a = rep["adjustment"];
  for (const char* k : {"iterations", "points", "observations", "outliers_removed"}) number(a, k);
  for (const char* axis : {"x", "y"})
    for (const char* k : {"mean", "std", "max"}) number(a["reprojection_px"][axis], k);
  EXPECT_LT(number(a["reprojection_px"], "rms"), 0.5);
  for (const char* table : {"check_points", "gcps"}) {
    number(a[table], "count");
    for (const char* axis : {"x", "y", "z"})
      for (const char* k : {"mean", "median", "std", "max"}) number(a[table][axis], k);
    for (const char* k : {"mean", "median", "max", "rms"}) number(a[table]["norm"], k);
  }
  for (const char* k : {"gps_bias_m", "lever_arm_m", "boresight_deg"}) {
    ASSERT_TRUE(a[k].is_array()) << k;
    EXPECT_EQ(a[k].size(), 3u) << k;
  }
  for (const char* k : {"camera_position_rmse_m", "camera_rotation_rmse_deg", "point_rmse_m"})
    number(rep["ground_truth"], k);

  // Accuracy: the report's check-point table (against the surveyed coordinates) and the GSD of
  // the rendered survey.
  std::ifstream tin(dir / "survey" / "truth.json");
  const double gsd = nlohmann::json::parse(tin)["gsd_m"].get<double>();
  const auto& cp = a["check_points"];
  EXPECT_GE(cp["count"].get<int>(), 12);
  auto rmse = [&](const char* axis) {
    const double mean = cp[axis]["mean"], std = cp[axis]["std"];  // population std
    return std::sqrt(mean * mean + std * std);
  };
  const double h = std::hypot(rmse("x"), rmse("y")), v = rmse("z");
  std::printf("demo --scale 0.1: GSD %.3f m, CP RMSE H %.4f m (%.2f GSD), V %.4f m (%.2f GSD)\n",
              gsd, h, h / gsd, v, v / gsd);
  EXPECT_LE(h, 0.5 * gsd);
  EXPECT_LE(v, 1.0 * gsd);
  // Measured against predicted per axis (the report's own per-point sigmas), and the means
  // against their predicted sigma (the points share their cameras' errors).
  ASSERT_TRUE(cp["predicted_sigma_m"].is_array());
  ASSERT_TRUE(cp["mean_predicted_sigma_m"].is_array());
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const double ratio = rmse(axes[i]) / cp["predicted_sigma_m"][i].get<double>();
    const double mean = cp[axes[i]]["mean"], mean_sigma = cp["mean_predicted_sigma_m"][i];
    std::printf("  axis %s: measured / predicted %.2f, mean %+.4f m = %.2f predicted sigmas\n",
                axes[i], ratio, mean, mean / mean_sigma);
    EXPECT_GE(ratio, 0.6) << axes[i];
    EXPECT_LE(ratio, 1.6) << axes[i];
    EXPECT_LT(std::abs(mean), 3 * mean_sigma) << axes[i];
  }
  fs::remove_all(dir);
}
