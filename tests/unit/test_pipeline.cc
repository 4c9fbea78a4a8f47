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
  // Sample standard error of the mean: sum of squared deviations 21 over n - 1 = 3, / sqrt(4).
  EXPECT_NEAR(s.mean_standard_error, std::sqrt(21.0 / 3) / 2, 1e-12);
  EXPECT_TRUE(std::isnan(ComputeStats({5.0}).mean_standard_error));
}

namespace {
// A block of check points whose errors are the given vectors (triangulated = known + error),
// each with the covariance-predicted sigma `point_sigma` and the survey sigma `survey_sigma`.
struct ControlBlock {
  adjust::Block block;
  adjust::Precision precision;
};
ControlBlock CheckPointsWithErrors(const std::vector<Eigen::Vector3d>& errors,
                                   const Eigen::Vector3d& point_sigma = Eigen::Vector3d::Zero(),
                                   const Eigen::Vector3d& survey_sigma = Eigen::Vector3d::Zero()) {
  ControlBlock c;
  for (size_t i = 0; i < errors.size(); ++i) {
    adjust::Point p;
    p.kind = adjust::PointKind::kCheck;
    p.id = "CP" + std::to_string(i + 1);
    p.known = Eigen::Vector3d(100.0 * double(i), -50.0, 20.0);
    p.X = p.known + errors[i];
    p.sigma = survey_sigma;
    c.block.points.push_back(p);
    adjust::PointPrecision pp;
    pp.point = int(i);
    pp.sigma = point_sigma;
    pp.cov = point_sigma.cwiseAbs2().asDiagonal();
    c.precision.check_points.push_back(pp);
  }
  c.precision.available = true;
  return c;
}
// n errors on one axis: mean m plus the alternating pattern +s, -s, ... (n even: sample std
// s sqrt(n / (n - 1)), so the standard error of the mean is s / sqrt(n - 1)).
std::vector<Eigen::Vector3d> AlternatingErrors(int n, int axis, double m, double s) {
  std::vector<Eigen::Vector3d> e(size_t(n), Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) e[size_t(i)][axis] = m + (i % 2 ? -s : s);
  return e;
}
}  // namespace

// Mean and standard error per axis from constructed CP errors, and the 3-standard-error rule:
// 8 points with the north errors 0.05 +- 0.01 m (SE 0.01 / sqrt(7)) carry an offset of 13.2
// SE; a mean at 2.9 SE passes, one at 3.1 SE is reported, and with 4 points nothing is said.
TEST(Evaluation, ControlMeanErrorStandardErrorAndBiasWarning) {
  const double s = 0.01, se = s / std::sqrt(7.0);
  {
    auto errors = AlternatingErrors(8, 1, 0.05, s);
    for (size_t i = 0; i < errors.size(); ++i) errors[i].x() = i % 2 ? 0.02 : -0.02;  // mean 0
    const ControlBlock c = CheckPointsWithErrors(errors);
    const ControlEvaluation e = EvaluateControl(c.block, adjust::PointKind::kCheck, &c.precision);
    ASSERT_EQ(e.count, 8u);
    EXPECT_NEAR(e.y.mean, 0.05, 1e-12);
    EXPECT_NEAR(e.y.mean_standard_error, se, 1e-12);
    EXPECT_NEAR(e.x.mean, 0.0, 1e-12);
    EXPECT_NEAR(e.x.mean_standard_error, 0.02 / std::sqrt(7.0), 1e-12);
    EXPECT_NEAR(e.z.mean_standard_error, 0.0, 1e-12);  // all zero: mean 0, no warning either
    const auto biases = SignificantMeanBiases(e.x, e.y, e.z);
    ASSERT_EQ(biases.size(), 1u);
    EXPECT_EQ(biases[0].axis, 1);
    EXPECT_EQ(biases[0].count, 8u);
    EXPECT_NEAR(biases[0].Ratio(), 0.05 / se, 1e-9);
    // The warning names the axis, the mean, the ratio, the SE and the count.
    RunReport r;
    r.adjustment.check_points = e;
    const auto w = ReportWarnings(r);
    ASSERT_EQ(w.size(), 1u);
    char want[200];
    std::snprintf(want, sizeof want, "mean Y (north) error +0.0500 m lies %.1f standard errors",
                  0.05 / se);
    EXPECT_NE(w[0].find("Check points"), std::string::npos) << w[0];
    EXPECT_NE(w[0].find(want), std::string::npos) << w[0];
    char se_text[100];
    std::snprintf(se_text, sizeof se_text, "standard error %.4f m over 8 points", se);
    EXPECT_NE(w[0].find(se_text), std::string::npos) << w[0];
    // report.html shows it with the notes, once (also when a caller copied it into them).
    auto count = [](const std::string& html, const std::string& text) {
      int n = 0;
      for (size_t at = html.find(text); at != std::string::npos; at = html.find(text, at + 1)) ++n;
      return n;
    };
    EXPECT_EQ(count(ReportToHtml(r, c.block), w[0]), 1);
    r.notes.push_back(w[0]);
    EXPECT_EQ(count(ReportToHtml(r, c.block), w[0]), 1);
  }
  // The threshold, on the vertical axis: 2.9 SE passes, 3.1 SE (negative) is reported.
  for (const double k : {2.9, -3.1}) {
    const ControlBlock c = CheckPointsWithErrors(AlternatingErrors(8, 2, k * se, s));
    const ControlEvaluation e = EvaluateControl(c.block, adjust::PointKind::kCheck, &c.precision);
    EXPECT_NEAR(e.z.mean / e.z.mean_standard_error, k, 1e-9);
    const auto biases = SignificantMeanBiases(e.x, e.y, e.z);
    EXPECT_EQ(biases.size(), k > 0 ? 0u : 1u) << k;
    if (!biases.empty()) {
      EXPECT_EQ(biases[0].axis, 2);
      EXPECT_NEAR(biases[0].mean, k * se, 1e-12);
    }
  }
  // The check points share their cameras' errors: a mean of 3.1 standard errors is still
  // within 3 predicted sigmas of the mean when that is larger (1.1 SE), and the warning names
  // it; a predicted sigma below the standard error leaves the standard error the yardstick.
  {
    const ControlBlock c = CheckPointsWithErrors(AlternatingErrors(8, 2, -3.1 * se, s));
    const ControlEvaluation e = EvaluateControl(c.block, adjust::PointKind::kCheck, &c.precision);
    EXPECT_TRUE(SignificantMeanBiases(e.x, e.y, e.z, Eigen::Vector3d::Constant(1.1 * se)).empty());
    const auto biases = SignificantMeanBiases(e.x, e.y, e.z, Eigen::Vector3d::Constant(0.5 * se));
    ASSERT_EQ(biases.size(), 1u);
    EXPECT_NEAR(biases[0].Ratio(), 3.1, 1e-9);
    const auto near = SignificantMeanBiases(e.x, e.y, e.z, Eigen::Vector3d::Constant(1.02 * se));
    ASSERT_EQ(near.size(), 1u);
    EXPECT_NEAR(near[0].Ratio(), 3.1 / 1.02, 1e-9);
    EXPECT_NE(MeanBiasWarning("Check points", near[0]).find("predicted sigma of the mean"),
              std::string::npos);
  }
  // Too few points for the standard error to mean anything: 4 say nothing, 5 do.
  for (const int n : {4, 5}) {
    auto errors = AlternatingErrors(n, 0, 0.5, s);
    const ControlBlock c = CheckPointsWithErrors(errors);
    const ControlEvaluation e = EvaluateControl(c.block, adjust::PointKind::kCheck, &c.precision);
    EXPECT_EQ(SignificantMeanBiases(e.x, e.y, e.z).size(), n >= 5 ? 1u : 0u) << n;
  }
}

// The CP error is triangulated minus SURVEYED: its predicted sigma adds the survey sigma to the
// covariance-predicted sigma in quadrature, per point (report.json points) and as the RMS per
// axis (predicted_sigma_m).
TEST(Evaluation, CheckPointPredictedSigmaIncludesTheSurveySigma) {
  const Eigen::Vector3d point(0.03, 0.04, 0.08), survey(0.04, 0.03, 0.06);
  ControlBlock c = CheckPointsWithErrors(
      {Eigen::Vector3d(0.01, -0.02, 0.03), Eigen::Vector3d(-0.01, 0.0, -0.05)}, point, survey);
  c.precision.check_points[1].sigma = Eigen::Vector3d(0.0, 0.0, 0.0);  // survey sigma alone
  const ControlEvaluation e = EvaluateControl(c.block, adjust::PointKind::kCheck, &c.precision);
  ASSERT_EQ(e.points.size(), 2u);
  ASSERT_TRUE(e.points[0].sigma && e.points[1].sigma);
  EXPECT_NEAR(e.points[0].sigma->x(), 0.05, 1e-12);  // 3-4-5
  EXPECT_NEAR(e.points[0].sigma->y(), 0.05, 1e-12);
  EXPECT_NEAR(e.points[0].sigma->z(), 0.10, 1e-12);
  EXPECT_NEAR((*e.points[1].sigma - survey).norm(), 0, 1e-12);
  ASSERT_TRUE(e.predicted_sigma);
  const Eigen::Vector3d rms(std::sqrt((0.05 * 0.05 + 0.04 * 0.04) / 2),
                            std::sqrt((0.05 * 0.05 + 0.03 * 0.03) / 2),
                            std::sqrt((0.10 * 0.10 + 0.06 * 0.06) / 2));
  EXPECT_NEAR((*e.predicted_sigma - rms).norm(), 0, 1e-12);
  EXPECT_NEAR(*e.predicted_horizontal, rms.head<2>().norm(), 1e-12);
  EXPECT_NEAR(*e.predicted_vertical, rms.z(), 1e-12);
  // Without a covariance there is no prediction: the survey sigma alone is not one.
  const ControlEvaluation none = EvaluateControl(c.block, adjust::PointKind::kCheck, nullptr);
  EXPECT_FALSE(none.points[0].sigma);
  EXPECT_FALSE(none.predicted_sigma);
  // report.json: per point and per axis.
  RunReport r;
  r.adjustment.check_points = e;
  r.adjustment.gcps = none;
  const auto j = ReportToJson(r);
  const auto& cp = j["adjustment"]["check_points"];
  ASSERT_EQ(cp["points"].size(), 2u);
  EXPECT_EQ(cp["points"][0]["id"], "CP1");
  EXPECT_EQ(cp["points"][0]["observations"], 0);
  EXPECT_NEAR(cp["points"][0]["error_m"][1].get<double>(), -0.02, 1e-12);
  EXPECT_NEAR(cp["points"][0]["predicted_sigma_m"][2].get<double>(), 0.10, 1e-12);
  EXPECT_NEAR(cp["predicted_sigma_m"][0].get<double>(), rms.x(), 1e-12);
  EXPECT_NEAR(cp["x"]["mean_standard_error"].get<double>(), e.x.mean_standard_error, 1e-15);
  const auto& gcps = j["adjustment"]["gcps"];  // (the CPs again, without predictions)
  EXPECT_TRUE(gcps["predicted_sigma_m"].is_null());
  EXPECT_TRUE(gcps["points"][1]["predicted_sigma_m"].is_null());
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
    // DESIGN.md §6 plus (issue 14) the predicted sigma per axis and the per-point list.
    EXPECT_EQ(keys(a[cp]),
              (std::set<std::string>{"count", "x", "y", "z", "norm", "predicted_sigma_m",
                                     "mean_predicted_sigma_m", "points"}));
    EXPECT_TRUE(a[cp]["mean_predicted_sigma_m"].is_null());
    for (const char* axis : {"x", "y", "z"})  // plus the standard error of the mean
      EXPECT_EQ(keys(a[cp][axis]),
                (std::set<std::string>{"mean", "median", "std", "max", "mean_standard_error"}));
    EXPECT_EQ(keys(a[cp]["norm"]), (std::set<std::string>{"mean", "median", "max", "rms"}));
    EXPECT_TRUE(a[cp]["points"].is_array());
    EXPECT_TRUE(a[cp]["predicted_sigma_m"].is_null());  // no points, no prediction
    EXPECT_TRUE(a[cp]["z"]["mean_standard_error"].is_null());
    // No points: no statistics, rather than zeros that read as a perfect result.
    EXPECT_EQ(a[cp]["count"].get<int>(), 0);
    for (const char* axis : {"x", "y", "z"})
      for (const char* k : {"mean", "median", "std", "max"})
        EXPECT_TRUE(a[cp][axis][k].is_null()) << cp << " " << axis << " " << k;
    for (const char* k : {"mean", "median", "max", "rms"})
      EXPECT_TRUE(a[cp]["norm"][k].is_null()) << cp << " norm " << k;
  }
  {
    // The per-point object.
    RunReport rp;
    PointError pe;
    pe.id = "CP7";
    pe.observations = 3;
    pe.error = Eigen::Vector3d(0.1, 0.2, 0.3);
    rp.adjustment.check_points.points = {pe};
    const auto pj = ReportToJson(rp)["adjustment"]["check_points"]["points"];
    ASSERT_EQ(pj.size(), 1u);
    EXPECT_EQ(keys(pj[0]),
              (std::set<std::string>{"id", "observations", "error_m", "predicted_sigma_m"}));
    EXPECT_EQ(pj[0]["error_m"], nlohmann::ordered_json::array({0.1, 0.2, 0.3}));
    EXPECT_TRUE(pj[0]["predicted_sigma_m"].is_null());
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
  // The error is measured against the surveyed coordinate: its survey sigma adds in quadrature.
  b.points[0].sigma = Eigen::Vector3d(0.02, 0.02, 0.03);
  const ControlEvaluation surveyed = EvaluateControl(b, adjust::PointKind::kGcp, nullptr);
  ASSERT_TRUE(surveyed.points[0].sigma);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR((*surveyed.points[0].sigma)[a], std::hypot(sigma[a], b.points[0].sigma[a]), 1e-12);
}
