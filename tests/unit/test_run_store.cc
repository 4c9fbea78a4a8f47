// Run settings JSON (core/pipeline/settings.h) and run / view-selection storage in the workspace
// (core/pipeline/run_store.h).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>

#include "core/camera/attitude.h"
#include "core/geo/geodesy.h"
#include "core/pipeline/report.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"
#include "tests/support/synthetic_run.h"
#include "tests/unit/test_run_support.h"

namespace aerotri::pipeline {
namespace {

using json = nlohmann::json;

// Every option away from its default, so that a field the JSON forgets shows up.
RunOptions NonDefaultOptions() {
  RunOptions o;
  o.matcher = "homography";
  o.run_matching = false;
  o.scene = SceneKind::kDem;
  o.scene_term = true;
  o.auto_systematics = false;
  o.correspondences_from_truth = true;
  o.truth_correspondences = {0.7, 123, 4.5, 0.05, 99};
  o.block.use_gps = false;
  o.block.use_attitude = false;
  o.block.gps_sigma_m = Eigen::Vector3d(0.1, 0.2, 0.3);
  o.block.attitude_sigma_deg = Eigen::Vector3d(0.01, 0.02, 0.05);
  o.block.gps_bias_per_group = true;
  o.block.drift_per_group = true;
  o.block.estimate_focal = true;
  o.block.estimate_principal_point = true;
  o.block.estimate_distortion = true;
  o.block.distortion_terms = "k1,k2";
  o.triangulation.tie_sigma_px = 0.8;
  o.triangulation.tracks.min_track_length = 3;
  o.triangulation.tracks.conflicts = sfm::ConflictPolicy::kDrop;
  o.triangulation.triangulation.min_angle_deg = 4;
  o.triangulation.triangulation.refine = false;
  o.triangulation.triangulation.max_refine_iterations = 7;
  o.triangulation.triangulation.max_reprojection_px = 12;
  adjust::AdjustOptions& a = o.adjustment.adjust;
  a.reprojection = {false, {adjust::LossType::kCauchy, 2.5, 0.1, 5}};
  a.gps = {false, {adjust::LossType::kHuber, 1.5, 0.11, 11}};
  a.ins = {false, {adjust::LossType::kPseudoHuber, 2, 0.12, 12}};
  a.mounting_priors = {false, {adjust::LossType::kBlakeZisserman, 3.5, 0.02, 13}};
  a.camera_groups = {true, {adjust::LossType::kCorruptedGaussian, 2.2, 0.1, 20}};
  a.scene.loss = {adjust::LossType::kHuber, 4, 0.13, 14};
  a.gcp = {false, {adjust::LossType::kCauchy, 1, 0.14, 15}};
  a.estimate_lever_arm = true;
  a.lever_arm_sigma_m = {0.2, 0.3, 0.4};
  a.estimate_boresight = true;
  a.boresight_sigma_deg = {0.1, 0.2, 0.3};
  a.gps_bias = adjust::GpsBiasMode::kPerFlight;
  a.gps_bias_sigma_m = {1, 2, 3};
  a.estimate_gps_drift = true;
  a.gps_drift_sigma_m_s = {0.001, 0.002, 0.003};
  a.group_sigma_m = 0.01;
  a.group_sigma_deg = 0.004;
  a.scene_sigma_m = 4;
  a.scene_cell_m = 250;
  a.scene_cell_sigma_m = 7;
  a.max_iterations = 42;
  a.function_tolerance = 1e-9;
  a.step_tolerance_px = 2e-3;
  a.parameter_tolerance = 1e-9;
  a.gradient_tolerance = 1e-11;
  a.num_threads = 1;
  a.solver = adjust::SolverChoice::kIterativeSchur;
  a.iterative_min_cameras = 77;
  o.adjustment.outliers = {5, 2.5, 3.5, 3, 1e-5, 0.02};
  o.adjustment.compute_precision = false;
  o.adjustment.precision = {false, false, false};
  o.adjustment.variance_components = {false, 2, 0.05};
  return o;
}

std::string ErrorOf(const json& j, bool allow_other = false) {
  try {
    RunOptionsFromJson(j, RunOptions{}, "s.json", "", allow_other);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunSettings, JsonRoundTripKeepsEveryOption) {
  const RunOptions o = NonDefaultOptions();
  const auto j = RunOptionsToJson(o);
  // Through text, as the workspace stores it.
  const RunOptions back = RunOptionsFromJson(json::parse(j.dump()));
  EXPECT_EQ(RunOptionsToJson(back).dump(), j.dump());
  // And every value differs from the defaults' JSON wherever the option differs: compare leaf
  // by leaf so that a field the writer forgets (both sides default) cannot pass silently.
  const json d = json::parse(RunOptionsToJson(RunOptions{}).dump());
  const json f = json::parse(j.dump()).flatten();
  size_t differing = 0;
  for (auto it = f.begin(); it != f.end(); ++it)
    if (d.flatten().value(it.key(), json()) != *it)
      ++differing;
    else
      ADD_FAILURE() << it.key() << " has its default value in NonDefaultOptions";
  EXPECT_EQ(differing, f.size());
  // Spot checks on the parsed struct itself.
  EXPECT_EQ(back.scene, SceneKind::kDem);
  EXPECT_TRUE(back.scene_term);
  EXPECT_EQ(back.adjustment.adjust.camera_groups.loss.type, adjust::LossType::kCorruptedGaussian);
  EXPECT_DOUBLE_EQ(back.adjustment.adjust.camera_groups.loss.outlier_width, 20);
  EXPECT_EQ(back.adjustment.adjust.gps_bias, adjust::GpsBiasMode::kPerFlight);
  EXPECT_EQ(back.adjustment.adjust.solver, adjust::SolverChoice::kIterativeSchur);
  EXPECT_EQ(back.adjustment.outliers.rounds, 5);
  ASSERT_TRUE(back.block.gps_sigma_m);
  EXPECT_DOUBLE_EQ(back.block.gps_sigma_m->z(), 0.3);
  EXPECT_EQ(back.truth_correspondences.seed, 99u);
  EXPECT_EQ(back.triangulation.tracks.conflicts, sfm::ConflictPolicy::kDrop);
}

TEST(RunSettings, AbsentKeysKeepTheBaseAndNullClearsAnOverride) {
  RunOptions base = NonDefaultOptions();
  const RunOptions same = RunOptionsFromJson(json::object(), base);
  EXPECT_EQ(RunOptionsToJson(same).dump(), RunOptionsToJson(base).dump());
  const RunOptions cleared =
      RunOptionsFromJson(json::parse(R"({"block":{"gps_sigma_m":null}})"), base);
  EXPECT_FALSE(cleared.block.gps_sigma_m);
  EXPECT_TRUE(cleared.block.attitude_sigma_deg);
}

TEST(RunSettings, BadInputNamesTheKey) {
  auto err = ErrorOf(json::parse(R"({"adjustment":{"terms":{"gps":{"loss":{"type":"hubr"}}}}})"));
  EXPECT_NE(err.find("s.json"), std::string::npos) << err;
  EXPECT_NE(err.find("adjustment.terms.gps.loss.type"), std::string::npos) << err;
  EXPECT_NE(err.find("hubr"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"adjustment":{"outlier":{"rounds":2}}})"));
  EXPECT_NE(err.find("adjustment.outlier"), std::string::npos) << err;
  EXPECT_NE(err.find("unknown key"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"block":{"use_gps":1}})"));
  EXPECT_NE(err.find("block.use_gps"), std::string::npos) << err;
  EXPECT_NE(err.find("true or false"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"block":{"gps_sigma_m":[1,2]}})"));
  EXPECT_NE(err.find("block.gps_sigma_m"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"block":{"gps_sigma_m":[1,0,2]}})"));
  EXPECT_NE(err.find("gps_sigma_m must be positive"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"triangulation":{"tie_sigma_px":-1}})"));
  EXPECT_NE(err.find("triangulation"), std::string::npos) << err;
  EXPECT_NE(err.find("tie_sigma_px"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"adjustment":{"outliers":{"rounds":1.5}}})"));
  EXPECT_NE(err.find("adjustment.outliers.rounds"), std::string::npos) << err;
  EXPECT_NE(err.find("integer"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"run":{"scene":"mesh"}})"));
  EXPECT_NE(err.find("run.scene"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"adjustment":{"gps_bias":"per-strip"}})"));
  EXPECT_NE(err.find("adjustment.gps_bias"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"adjustment":{"solver":"qr"}})"));
  EXPECT_NE(err.find("adjustment.solver"), std::string::npos) << err;
  err = ErrorOf(json::parse(R"({"adjustment":{"terms":{"reprojection":{"loss":{"scale":-2}}}}})"));
  EXPECT_NE(err.find("adjustment.terms.reprojection.loss"), std::string::npos) << err;
  // Sections of the earlier stages: an error in a run settings file, fine in a project.
  err = ErrorOf(json::parse(R"({"features":{"max_features":100}})"));
  EXPECT_NE(err.find("features"), std::string::npos) << err;
  EXPECT_EQ(ErrorOf(json::parse(R"({"features":{"max_features":100}})"), true), "(no error)");
  EXPECT_NE(ErrorOf(json::parse("[1,2]")).find("must be an object"), std::string::npos);
}

TEST(RunSettings, ProjectDefaultsComeFromTheProjectSettings) {
  Project p;
  p.file = "/data/block/project.json";
  p.settings = json::parse(R"({"features":{"max_features":5000},
      "run":{"scene":"dem","matcher":"dem"},
      "adjustment":{"outliers":{"rounds":1,"max_reprojection_px":2.0},
                    "terms":{"gps":{"loss":{"type":"cauchy","scale":2}}},
                    "estimate_lever_arm":true},
      "block":{"estimate_focal":true}})");
  const RunOptions o = RunOptionsFromProject(p);
  EXPECT_EQ(o.scene, SceneKind::kDem);
  EXPECT_EQ(o.matcher, "dem");
  EXPECT_EQ(o.adjustment.outliers.rounds, 1);
  EXPECT_DOUBLE_EQ(o.adjustment.outliers.max_reprojection_px, 2.0);
  EXPECT_EQ(o.adjustment.adjust.gps.loss.type, adjust::LossType::kCauchy);
  EXPECT_TRUE(o.adjustment.adjust.estimate_lever_arm);
  EXPECT_TRUE(o.block.estimate_focal);
  EXPECT_EQ(o.adjustment.adjust.reprojection.loss.type,
            RunOptions{}.adjustment.adjust.reprojection.loss.type);

  p.settings["adjustment"]["terms"]["ins"] = json::parse(R"({"enable":false})");
  try {
    RunOptionsFromProject(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/data/block/project.json"), std::string::npos) << m;
    EXPECT_NE(m.find("settings.adjustment.terms.ins.enable"), std::string::npos) << m;
  }
}

// ---- run storage --------------------------------------------------------------------------

void ExpectSameVector(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a[i], b[i]) << what << " axis " << i;
}

TEST(RunStore, RoundTripOnASyntheticBlock) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const adjust::Block& block = demo.result.state.block;
  Workspace ws(test::TempWorkspace("roundtrip"));
  EXPECT_TRUE(ListRuns(ws).empty());
  EXPECT_FALSE(LatestRunId(ws));
  const int64_t id = SaveRun(ws, demo.project, demo.options, demo.result, "first");
  const int64_t id2 = SaveRun(ws, demo.project, demo.options, demo.result, "second");
  EXPECT_GT(id2, id);
  EXPECT_EQ(LatestRunId(ws), id2);

  const auto runs = ListRuns(ws);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].id, id);
  EXPECT_EQ(runs[0].label, "first");
  EXPECT_FALSE(runs[0].created.empty());
  const AdjustmentSummary& a = demo.result.report.adjustment;
  EXPECT_EQ(runs[0].points, a.points);
  EXPECT_EQ(runs[0].observations, a.observations);
  EXPECT_DOUBLE_EQ(runs[0].reprojection_rms_px, a.reprojection.rms);
  EXPECT_DOUBLE_EQ(runs[0].cp_rmse_horizontal_m, a.check_points.rmse_horizontal);
  EXPECT_TRUE(runs[0].matching_from_truth);
  EXPECT_EQ(runs[0].scene, "plane");

  const StoredRun run = LoadRun(ws, id);
  EXPECT_EQ(run.info.id, id);
  // Report and settings as written.
  EXPECT_EQ(run.report.dump(), ReportToJson(demo.result.report).dump());
  EXPECT_EQ(RunOptionsToJson(run.Options()).dump(), RunOptionsToJson(demo.options).dump());
  EXPECT_EQ(run.crs, demo.project.crs);

  // Cameras: the adjusted block, bit for bit; sigmas where the precision was computed.
  ASSERT_EQ(run.cameras.size(), block.cameras.size());
  ASSERT_TRUE(a.precision.available);
  for (size_t c = 0; c < block.cameras.size(); ++c) {
    const StoredCamera& sc = run.cameras[c];
    EXPECT_EQ(sc.name, demo.project.images[c].name);
    EXPECT_TRUE(sc.adjusted);
    ExpectSameVector(sc.pose.C, block.cameras[c].C, "C");
    EXPECT_LT((sc.pose.R_cam_from_world - block.cameras[c].pose().R_cam_from_world).norm(), 1e-15);
    ASSERT_TRUE(sc.sigma_C_m && sc.cov_C) << sc.name;
    ExpectSameVector(*sc.sigma_C_m, a.precision.cameras[c]->sigma_C, "sigma_C");
    EXPECT_GT(sc.sigma_C_m->minCoeff(), 0);
  }
  ASSERT_EQ(run.sensors.size(), block.sensors.size());
  EXPECT_EQ(run.sensors[0].intrinsics.f, block.sensors[0].Current().f);

  // Points and residuals: every block point / observation, with the residual recomputed here
  // from the stored camera, sensor and point (pinhole + Brown of the stored intrinsics).
  ASSERT_EQ(run.points.size(), block.points.size());
  ASSERT_EQ(run.residuals.size(), block.observations.size());
  std::vector<int> inliers(run.points.size(), 0);
  int outliers = 0, ties = 0, cps = 0, gcps = 0;
  for (size_t k = 0; k < run.residuals.size(); ++k) {
    const StoredResidual& r = run.residuals[k];
    const adjust::Observation& o = block.observations[k];
    ASSERT_EQ(r.camera, o.camera);
    ASSERT_EQ(r.point, o.point);
    const StoredCamera& cam = run.cameras[r.camera];
    const auto px = run.sensors[cam.sensor].intrinsics.Project(
        cam.pose.R_cam_from_world * (run.points[r.point].X - cam.pose.C));
    ASSERT_TRUE(px);
    const Eigen::Vector2d expected = *px - o.pixel;
    EXPECT_NEAR(r.residual.x(), expected.x(), 1e-9);
    EXPECT_NEAR(r.residual.y(), expected.y(), 1e-9);
    EXPECT_EQ(r.inlier, o.active && block.points[o.point].active);
    if (r.inlier) ++inliers[r.point];
    outliers += !r.inlier;
    ties += r.kind == adjust::PointKind::kTie;
    cps += r.kind == adjust::PointKind::kCheck;
    gcps += r.kind == adjust::PointKind::kGcp;
  }
  EXPECT_GT(ties, 1000);
  EXPECT_GT(cps, 6);
  EXPECT_GT(gcps, 5);
  int active_ties = 0;
  for (size_t p = 0; p < run.points.size(); ++p) {
    ExpectSameVector(run.points[p].X, block.points[p].X, "X");
    EXPECT_EQ(run.points[p].kind, block.points[p].kind);
    EXPECT_EQ(run.points[p].id, block.points[p].id);
    EXPECT_EQ(run.points[p].track_length, inliers[p]) << p;
    if (run.points[p].track_length > 0) {
      EXPECT_GT(run.points[p].mean_error_px, 0);
    }
    active_ties += run.points[p].kind == adjust::PointKind::kTie && run.points[p].active;
  }
  EXPECT_EQ(active_ties, a.points);

  // Control errors: triangulated - known, and the stored point agrees with it.
  ASSERT_EQ(run.check_points.size(), a.check_points.points.size());
  ASSERT_EQ(run.gcps.size(), a.gcps.points.size());
  for (const StoredControlError& e : run.check_points) {
    ASSERT_GE(e.point, 0);
    EXPECT_EQ(run.points[e.point].id, e.id);
    EXPECT_EQ(run.points[e.point].kind, adjust::PointKind::kCheck);
    EXPECT_LT((run.points[e.point].X - e.known - e.error).norm(), 1e-9) << e.id;
    ASSERT_TRUE(e.sigma && e.covariance) << e.id;
    // The stored sigma is that of the error (triangulated - surveyed): the point's own
    // covariance combined with the survey sigma of the known coordinate.
    EXPECT_NEAR(std::hypot(std::sqrt((*e.covariance)(2, 2)), block.points[e.point].sigma.z()),
                e.sigma->z(), 1e-9)
        << e.id;
  }
  // The adjustment details.
  ASSERT_EQ(run.adjustment.rounds.size(), a.loop.rounds.size());
  EXPECT_EQ(run.adjustment.iterations, a.loop.final.iterations);
  EXPECT_EQ(run.adjustment.sigma0, a.loop.final.sigma0);
  EXPECT_EQ(run.adjustment.termination, a.loop.final.termination);
  EXPECT_TRUE(run.adjustment.precision_available);
  ASSERT_EQ(run.adjustment.sigma_gps_bias_m.size(), a.precision.sigma_gps_bias_m.size());

  // The evaluation functions on the stored block reproduce the report's numbers.
  const adjust::Block sb = BlockFromStoredRun(run);
  const ReprojectionEvaluation re = EvaluateReprojection(sb);
  EXPECT_EQ(re.count, a.reprojection.count);
  EXPECT_NEAR(re.rms, a.reprojection.rms, 1e-12);
  EXPECT_NEAR(re.x.mean, a.reprojection.x.mean, 1e-12);
  EXPECT_NEAR(re.y.max_abs, a.reprojection.y.max_abs, 1e-12);
  const ControlEvaluation ce = EvaluateControl(sb, adjust::PointKind::kCheck, nullptr);
  EXPECT_EQ(ce.count, a.check_points.count);
  EXPECT_NEAR(ce.rmse_horizontal, a.check_points.rmse_horizontal, 1e-12);
  EXPECT_NEAR(ce.rmse_vertical, a.check_points.rmse_vertical, 1e-12);
  const ControlEvaluation ge = EvaluateControl(sb, adjust::PointKind::kGcp, nullptr);
  EXPECT_EQ(ge.count, a.gcps.count);
  EXPECT_NEAR(ge.norm.rms, a.gcps.norm.rms, 1e-6);  // GCPs re-intersected iteratively

  // The second run is the same content under its own id.
  EXPECT_EQ(LoadRun(ws, id2).info.label, "second");
  DeleteRun(ws, id);
  ASSERT_EQ(ListRuns(ws).size(), 1u);
  EXPECT_THROW(LoadRun(ws, id), InputError);
}

TEST(RunStore, CompareRunsRecoversKnownPoseDifferencesAcrossFrames) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const StoredRun a = MakeStoredRun(demo.project, demo.options, demo.result);
  const RunComparison self = CompareRuns(a, a);
  ASSERT_EQ(self.cameras.size(), a.cameras.size());
  EXPECT_EQ(self.position_m.max, 0);
  EXPECT_LT(self.rotation_deg.max, 1e-9);
  ASSERT_EQ(self.check_points.size(), a.check_points.size());

  // b: one camera shifted, one rotated by 0.01 degrees, one missing, and everything expressed
  // in an ENU frame 2 km away (as after a change of the project's images).
  StoredRun b = a;
  b.origin.lat_deg += 0.01;
  b.origin.lon_deg -= 0.015;
  b.origin.h += 30;
  const geo::LocalFrame fa(a.origin), fb(b.origin);
  // R_b_from_a from ECEF, independently of the map grid the comparison goes through.
  Eigen::Matrix3d R_b_from_a;
  const Eigen::Vector3d zero = fb.EcefToEnu(fa.EnuToEcef(Eigen::Vector3d::Zero()));
  for (int k = 0; k < 3; ++k)  // long steps: the ECEF round trip is good to ~1e-6 m
    R_b_from_a.col(k) = (fb.EcefToEnu(fa.EnuToEcef(1e4 * Eigen::Vector3d::Unit(k))) - zero) / 1e4;
  const Eigen::Vector3d shift(0.1, -0.2, 0.3);
  const double angle = 0.01 * M_PI / 180;
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    Pose p = a.cameras[c].pose;
    if (c == 3) p.C += shift;
    if (c == 5) p.R_cam_from_world = Rx(angle) * p.R_cam_from_world;
    b.cameras[c].pose.C = fb.EcefToEnu(fa.EnuToEcef(p.C));
    b.cameras[c].pose.R_cam_from_world = p.R_cam_from_world * R_b_from_a.transpose();
  }
  b.cameras[7].adjusted = false;
  b.check_points.pop_back();
  const RunComparison d = CompareRuns(a, b);
  ASSERT_EQ(d.cameras.size(), a.cameras.size() - 1);
  EXPECT_EQ(d.check_points.size(), a.check_points.size() - 1);
  for (const CameraDifference& cd : d.cameras) {
    EXPECT_NE(cd.name, a.cameras[7].name);
    const Eigen::Vector3d expected = cd.camera_a == 3 ? shift : Eigen::Vector3d::Zero();
    EXPECT_LT((cd.dC - expected).norm(), 1e-5) << cd.name;
    EXPECT_NEAR(cd.rotation_deg, cd.camera_a == 5 ? 0.01 : 0.0, 1e-6) << cd.name;
  }
  EXPECT_NEAR(d.position_m.max, shift.norm(), 1e-5);
  b.crs = "EPSG:4326";
  EXPECT_THROW(CompareRuns(a, b), InputError);
}

TEST(RunStore, MissingRunIsAnInputErrorNamingIt) {
  Workspace ws(test::TempWorkspace("missing"));
  const std::function<void()> loads[] = {[&] { LoadRun(ws, 42); },
                                         [&] { LoadRunSettings(ws, 42); }};
  for (const auto& load : loads) {
    try {
      load();
      FAIL() << "no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("run 42"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("aerotri.db"), std::string::npos) << e.what();
    }
  }
}

// LoadRunSettings reads what LoadRun reads as the settings, for each run, without decoding the
// run's data: on a run of 200,000 observations it takes under a tenth of LoadRun's time (a
// missing run: MissingRunIsAnInputErrorNamingIt).
TEST(RunStore, LoadRunSettingsReadsOnlyTheSettings) {
  Workspace ws(test::TempWorkspace("settings_only"));
  StoredRun a = test::SyntheticStoredRun(200000, {"img0", "img1", "img2"});
  StoredRun b = a;
  b.settings["test_marker"] = "second";
  const int64_t id_a = SaveRun(ws, a);
  const int64_t id_b = SaveRun(ws, b);
  auto seconds = [](auto&& f) {
    const auto t = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  StoredRun full;
  const double load_s = seconds([&] { full = LoadRun(ws, id_a); });
  nlohmann::ordered_json settings;
  const double settings_s = seconds([&] { settings = LoadRunSettings(ws, id_a); });
  EXPECT_EQ(settings, full.settings);
  EXPECT_EQ(settings, a.settings);
  EXPECT_FALSE(settings.contains("test_marker"));
  EXPECT_EQ(LoadRunSettings(ws, id_b), LoadRun(ws, id_b).settings);
  EXPECT_EQ(LoadRunSettings(ws, id_b).at("test_marker"), "second");
  EXPECT_LT(settings_s, load_s / 10) << "LoadRun " << load_s << " s";
}

class CancelAt : public Progress {
 public:
  explicit CancelAt(std::string stage) : stage_(std::move(stage)) {}

 protected:
  void OnReport(const ProgressUpdate& u) override {
    if (u.message.find(stage_) != std::string::npos) RequestCancel();
  }

 private:
  std::string stage_;
};

TEST(RunStore, CancelledRunOrRolledBackSaveStoresNothing) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const auto db = test::TempWorkspace("cancel");
  Workspace ws(db);
  CancelAt cancel("adjust");
  EXPECT_THROW(
      {
        const RunResult r = RunPipeline(demo.project, ws, demo.options, cancel);
        SaveRun(ws, demo.project, demo.options, r);
      },
      Cancelled);
  EXPECT_TRUE(ListRuns(ws).empty());
  {
    // A save inside a stage transaction that is not committed leaves nothing either.
    Workspace::Transaction tx(ws);
    SaveRun(ws, demo.project, demo.options, demo.result);
    EXPECT_EQ(ListRuns(ws).size(), 1u);
  }
  EXPECT_TRUE(ListRuns(ws).empty());
  // Another connection on the same file sees the committed state only.
  SaveRun(ws, demo.project, demo.options, demo.result);
  Workspace other(db);
  EXPECT_EQ(ListRuns(other).size(), 1u);
}

TEST(RunStore, ViewSelectionIsStoredPerSceneWithProjectImageIndices) {
  const test::DemoRun& demo = test::SharedDemoRun();
  const auto opts = pipeline::ProjectSelectionOptions::FromProject(demo.project);
  const pipeline::ProjectSelection plane = pipeline::SelectViewsForProject(
      demo.project,
      BuildProjectScene(demo.project, selection::SceneKind::kPlane, Progress::Null())
          .ForSelection(),
      opts, Progress::Null());
  ASSERT_GT(plane.result.pairs.size(), 20u);
  const StoredSelection s = MakeStoredSelection(demo.project, plane, opts.selection);
  EXPECT_EQ(s.scene, "plane");
  ASSERT_EQ(s.image_names.size(), demo.project.images.size());
  ASSERT_EQ(s.pairs.size(), plane.result.pairs.size());
  // Each stored pair names the same two images as the selection's own camera indices.
  for (const selection::ViewPair& vp : plane.result.pairs) {
    const std::string a = plane.image_names[vp.i], b = plane.image_names[vp.j];
    bool found = false;
    for (const StoredViewPair& p : s.pairs)
      if ((s.image_names[p.i] == a && s.image_names[p.j] == b) ||
          (s.image_names[p.i] == b && s.image_names[p.j] == a)) {
        EXPECT_DOUBLE_EQ(p.overlap, vp.overlap);
        EXPECT_DOUBLE_EQ(p.angle_deg, vp.angle_deg);
        EXPECT_LT(p.i, p.j);
        found = true;
      }
    EXPECT_TRUE(found) << a << " " << b;
  }

  Workspace ws(test::TempWorkspace("selection"));
  EXPECT_FALSE(LoadSelection(ws, SceneKind::kPlane));
  SaveSelection(ws, s);
  EXPECT_FALSE(LoadSelection(ws, SceneKind::kDem));
  const auto back = LoadSelection(ws, SceneKind::kPlane);
  ASSERT_TRUE(back);
  EXPECT_FALSE(back->created.empty());
  EXPECT_EQ(back->image_names, s.image_names);
  EXPECT_EQ(back->has_camera, s.has_camera);
  EXPECT_DOUBLE_EQ(back->min_overlap, opts.selection.min_overlap);
  EXPECT_DOUBLE_EQ(back->plane_z, plane.plane_z);
  ASSERT_EQ(back->pairs.size(), s.pairs.size());
  for (size_t k = 0; k < s.pairs.size(); ++k) {
    EXPECT_EQ(back->pairs[k].i, s.pairs[k].i);
    EXPECT_EQ(back->pairs[k].j, s.pairs[k].j);
    EXPECT_EQ(back->pairs[k].overlap_ij, s.pairs[k].overlap_ij);
    EXPECT_EQ(back->pairs[k].overlap_ji, s.pairs[k].overlap_ji);
  }
  // Both scenes side by side: the DEM result is a separate entry.
  const pipeline::ProjectSelection dem = pipeline::SelectViewsForProject(
      demo.project,
      BuildProjectScene(demo.project, selection::SceneKind::kDem, Progress::Null()).ForSelection(),
      opts, Progress::Null());
  SaveSelection(ws, MakeStoredSelection(demo.project, dem, opts.selection));
  ASSERT_TRUE(LoadSelection(ws, SceneKind::kDem));
  EXPECT_EQ(LoadSelection(ws, SceneKind::kDem)->scene, "dem");
  EXPECT_EQ(LoadSelection(ws, SceneKind::kPlane)->pairs.size(), s.pairs.size());
}

TEST(RunStore, SelectionJsonRejectsBadIndices) {
  StoredSelection s;
  s.scene = "plane";
  s.image_names = {"a", "b"};
  s.has_camera = {1, 1};
  s.pairs.push_back({0, 1, 0.5, 0.5, 0.6, 3});
  auto j = json::parse(SelectionToStoredJson(s).dump());
  EXPECT_EQ(SelectionFromStoredJson(j, "x").pairs.size(), 1u);
  j["pairs"][0][1] = 2;
  try {
    SelectionFromStoredJson(j, "ws.db");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("selection.pairs[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aerotri::pipeline
