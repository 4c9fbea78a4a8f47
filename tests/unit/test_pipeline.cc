// core/pipeline: statistics, histogram fits, residual patterns, report.json shape (DESIGN.md §6)
// and cameras.csv conventions.

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/camera/attitude.h"
#include "core/pipeline/evaluation.h"
#include "core/pipeline/report.h"
#include "test_adjust_synthetic.h"

using namespace aerotri;
using namespace aerotri::pipeline;

TEST(Evaluation, StatsOfAKnownSample) {
  const Stats s = ComputeStats({1, -2, 3, 4});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 1.5);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_NEAR(s.std, std::sqrt((0.25 + 12.25 + 2.25 + 6.25) / 4), 1e-12);
  EXPECT_NEAR(s.rms, std::sqrt(30.0 / 4), 1e-12);
  EXPECT_DOUBLE_EQ(s.max_abs, 4.0);
  EXPECT_DOUBLE_EQ(s.min, -2.0);
  EXPECT_EQ(ComputeStats({}).count, 0u);
}

TEST(Evaluation, HistogramFitsRecoverTheGeneratingDistribution) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.2, 0.7);
  std::exponential_distribution<double> e(1.0 / 0.4);
  std::vector<double> gauss, laplace;
  for (int i = 0; i < 20000; ++i) {
    gauss.push_back(g(rng));
    laplace.push_back((i % 2 ? 1 : -1) * e(rng));
  }
  const Histogram hg = MakeHistogram(gauss), hl = MakeHistogram(laplace);
  EXPECT_NEAR(hg.gauss_mean, 0.2, 0.02);
  EXPECT_NEAR(hg.gauss_sigma, 0.7, 0.02);
  EXPECT_NEAR(hl.laplace_b, 0.4, 0.02);
  // The right model has the higher likelihood.
  EXPECT_GT(hg.gauss_loglik, hg.laplace_loglik);
  EXPECT_GT(hl.laplace_loglik, hl.gauss_loglik);
  size_t total = 0;
  double expected = 0;
  for (size_t i = 0; i < hg.counts.size(); ++i) {
    total += hg.counts[i];
    expected += hg.GaussCount(hg.lo + i * hg.bin_width, hg.lo + (i + 1) * hg.bin_width);
  }
  EXPECT_EQ(total, gauss.size());
  EXPECT_NEAR(expected / double(total), 0.99, 0.01);  // the range covers ~99 %
}

TEST(Evaluation, TileAndRadialResidualsShowAnUnmodelledDistortion) {
  test::SynthOptions so;
  so.tie_points = 600;
  test::Synth s = test::MakeSynth(so);
  adjust::Block& b = s.block;
  // Observations made with k1 = 0.01 while the block models none: the observed pixels are pushed
  // outwards, so the residual predicted - observed points inwards (dr < 0) and grows with r.
  Intrinsics k = b.sensors[0].Current();
  k.k1 = 0.01;
  for (adjust::Observation& ob : b.observations)
    ob.pixel = *ProjectPoint(k, s.true_poses[ob.camera], s.true_points[ob.point]);
  const ReprojectionEvaluation e = EvaluateReprojection(b, 4, 4, 5);
  ASSERT_GT(e.count, 1000u);
  for (size_t i = 1; i < e.radial.size(); ++i)
    if (e.radial[i].count && e.radial[i - 1].count) {
      EXPECT_LT(e.radial[i].mean_dr, e.radial[i - 1].mean_dr);
    }
  EXPECT_LT(e.radial.back().mean_dr, -0.5);
  // Corner tiles: the mean vector points towards the image centre.
  const TileResidual& top_left = e.tiles[0];
  EXPECT_GT(top_left.mean.x(), 0);
  EXPECT_GT(top_left.mean.y(), 0);
  const TileResidual& bottom_right = e.tiles.back();
  EXPECT_LT(bottom_right.mean.x(), 0);
  EXPECT_LT(bottom_right.mean.y(), 0);
}

TEST(Report, JsonHasExactlyTheDesignKeys) {
  RunReport r;
  r.images = 3;
  r.gps_bias_m = {Eigen::Vector3d(1, 2, 3)};
  r.ground_truth = GroundTruthEvaluation{};
  const auto j = ReportToJson(r);
  auto keys = [](const nlohmann::ordered_json& o) {
    std::set<std::string> k;
    for (auto it = o.begin(); it != o.end(); ++it) k.insert(it.key());
    return k;
  };
  EXPECT_EQ(keys(j), (std::set<std::string>{"images", "timings_s", "view_selection", "matching",
                                            "adjustment", "ground_truth"}));
  EXPECT_EQ(keys(j["timings_s"]), (std::set<std::string>{"features", "view_selection", "matching",
                                                         "triangulation", "adjustment", "total"}));
  EXPECT_EQ(keys(j["view_selection"]),
            (std::set<std::string>{"scene", "pairs", "min_overlap", "max_angle_deg",
                                   "pairs_added_for_connectivity"}));
  EXPECT_EQ(keys(j["matching"]),
            (std::set<std::string>{"method", "correspondences_all", "correspondences_verified",
                                   "prediction_error_px", "mean_observations_per_point"}));
  EXPECT_EQ(keys(j["matching"]["prediction_error_px"]),
            (std::set<std::string>{"before_median", "after_median"}));
  const auto& a = j["adjustment"];
  EXPECT_EQ(keys(a), (std::set<std::string>{"iterations", "points", "observations",
                                            "outliers_removed", "reprojection_px", "check_points",
                                            "gcps", "gps_bias_m", "lever_arm_m", "boresight_deg"}));
  EXPECT_EQ(keys(a["reprojection_px"]), (std::set<std::string>{"x", "y", "rms"}));
  EXPECT_EQ(keys(a["reprojection_px"]["x"]), (std::set<std::string>{"mean", "std", "max"}));
  for (const char* cp : {"check_points", "gcps"}) {
    EXPECT_EQ(keys(a[cp]), (std::set<std::string>{"count", "x", "y", "z", "norm"}));
    EXPECT_EQ(keys(a[cp]["z"]), (std::set<std::string>{"mean", "median", "std", "max"}));
    EXPECT_EQ(keys(a[cp]["norm"]), (std::set<std::string>{"mean", "median", "max", "rms"}));
  }
  EXPECT_EQ(a["gps_bias_m"], nlohmann::ordered_json::array({1.0, 2.0, 3.0}));
  EXPECT_EQ(keys(j["ground_truth"]),
            (std::set<std::string>{"camera_position_rmse_m", "camera_rotation_rmse_deg",
                                   "point_rmse_m"}));
  r.ground_truth.reset();
  EXPECT_FALSE(ReportToJson(r).contains("ground_truth"));
  // HTML is self-contained: inline SVG, no scripts or external references.
  const std::string html = ReportToHtml(r, adjust::Block());
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
}

TEST(Report, CamerasCsvUsesTheProjectCrsAndOmegaPhiKappa) {
  PipelineState st;
  const geo::Georeference at =
      geo::Georeference::AtMapPoint("EPSG:32632", {650000.0, 5200000.0, 0.0});
  st.georef = std::make_shared<const geo::Georeference>(
      "EPSG:32632", at.MapToGeodetic({650000.0, 5200000.0, 0.0}));
  adjust::Camera c;
  c.name = "IMG_1";
  const Eigen::Vector3d map(650123.25, 5200456.5, 812.75);
  const OmegaPhiKappa opk{1.5, -2.25, 33.0};
  Pose p;
  p.C = st.georef->MapToEnu(map);
  p.R_cam_from_world = CameraRotationFromOpk(opk, st.georef->R_enu_from_grid(map));
  c.SetPose(p);
  st.block.cameras.push_back(c);
  st.has_pose = {1};
  const std::string csv = CamerasCsv(st);
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "name,x,y,z,omega,phi,kappa");
  EXPECT_NE(
      csv.find("IMG_1,650123.2500,5200456.5000,812.7500,1.500000000,-2.250000000,33.000000000"),
      std::string::npos)
      << csv;
}

// A GCP seen by the normal stereo case: two nadir cameras at height H with base B (focal f px,
// pixel sigma s). Textbook precision of the intersection: sigma_Z = sqrt(2) H^2 s / (B f) and,
// for the point midway below the base, sigma_X = s H / (f sqrt(2)) (x from both images), sigma_Y
// the same. The report's GCP sigma is exactly this intersection precision.
TEST(Evaluation, GcpSigmaIsTheNormalCaseIntersectionPrecision) {
  const double H = 1000, B = 300, f = 5000, s = 0.5;
  adjust::Block b;
  b.sensors.push_back(adjust::Sensor::FromIntrinsics("cam", Intrinsics::Ideal(8000, 6000, f)));
  for (double x : {-B / 2, B / 2}) {
    adjust::Camera c;
    c.name = "c" + std::to_string(b.cameras.size());
    Pose pose;
    pose.C = Eigen::Vector3d(x, 0, H);
    pose.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();  // looking down
    c.SetPose(pose);
    b.cameras.push_back(c);
  }
  adjust::Point gcp;
  gcp.kind = adjust::PointKind::kGcp;
  gcp.id = "G1";
  gcp.X = gcp.known = Eigen::Vector3d(0, 0, 0);
  b.points.push_back(gcp);
  for (int c = 0; c < 2; ++c) {
    adjust::Observation ob;
    ob.camera = c;
    ob.point = 0;
    ob.pixel = *ProjectPoint(b.sensors[0].Current(), b.cameras[c].pose(), gcp.X);
    ob.sigma_px = s;
    b.observations.push_back(ob);
  }
  const ControlEvaluation e = EvaluateControl(b, adjust::PointKind::kGcp, nullptr);
  ASSERT_EQ(e.points.size(), 1u);
  ASSERT_TRUE(e.points[0].sigma);
  const Eigen::Vector3d sigma = *e.points[0].sigma;
  EXPECT_NEAR(sigma.z(), std::sqrt(2.0) * H * H * s / (B * f), 1e-4);
  EXPECT_NEAR(sigma.x(), s * H / (f * std::sqrt(2.0)), 1e-5);
  EXPECT_NEAR(sigma.y(), s * H / (f * std::sqrt(2.0)), 1e-5);
  EXPECT_LT(e.points[0].error.norm(), 1e-6);
  ASSERT_TRUE(e.predicted_vertical);
  EXPECT_NEAR(*e.predicted_vertical, sigma.z(), 1e-9);
}
