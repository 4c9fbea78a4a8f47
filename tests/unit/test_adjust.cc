// core/adjust: losses, cost functions against core/camera, and the behaviour of every term on
// synthetic blocks with known truth.

#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>

#include "core/adjust/bundle_adjuster.h"
#include "core/adjust/cost_functions.h"
#include "core/adjust/losses.h"
#include "core/util/error.h"
#include "test_adjust_synthetic.h"

using namespace aerotri;
using namespace aerotri::adjust;

namespace {

double MaxCentreError(const Block& b, const std::vector<Pose>& truth) {
  double worst = 0;
  for (size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, (b.cameras[i].C - truth[i].C).norm());
  return worst;
}
double MaxRotationErrorDeg(const Block& b, const std::vector<Pose>& truth) {
  double worst = 0;
  for (size_t i = 0; i < truth.size(); ++i)
    worst = std::max(worst, RotationVectorDeg(b.cameras[i].pose().R_cam_from_world.transpose() *
                                              truth[i].R_cam_from_world)
                                .norm());
  return worst;
}

}  // namespace

// ---- cost functions -------------------------------------------------------------------------

// The rotation prior against an independent evaluation: the rotation vector of R R_meas^T from
// core/camera (Eigen, no Ceres), whitened per axis; its Jacobian against central differences
// of that evaluation.
TEST(CostFunctions, RotationPriorMatchesNumericEvaluation) {
  const Eigen::Vector3d aa_meas(0.3, -1.1, 2.4);
  const Eigen::Matrix3d R_meas =
      Pose::FromAngleAxis(Eigen::Vector3d::Zero(), aa_meas).R_cam_from_world;
  const Eigen::Vector3d sigma_deg(0.5, 1.0, 2.0);
  std::unique_ptr<ceres::CostFunction> cost(CreateRotationPrior(R_meas, sigma_deg));
  ASSERT_EQ(cost->num_residuals(), 3);
  ASSERT_EQ(cost->parameter_block_sizes(), std::vector<int32_t>{3});
  const auto expected = [&](const Eigen::Vector3d& aa) -> Eigen::Vector3d {
    const Eigen::Matrix3d R = Pose::FromAngleAxis(Eigen::Vector3d::Zero(), aa).R_cam_from_world;
    return RotationVectorDeg(R * R_meas.transpose()).cwiseQuotient(sigma_deg);
  };
  // At the measurement the residual vanishes; off it, it equals the independent evaluation.
  for (const Eigen::Vector3d& aa :
       {aa_meas, Eigen::Vector3d(aa_meas + Eigen::Vector3d(0.01, -0.02, 0.015)),
        Eigen::Vector3d(aa_meas + Eigen::Vector3d(-0.2, 0.1, 0.05))}) {
    const double* params[] = {aa.data()};
    double r[3], J[9];
    double* jacobians[] = {J};
    ASSERT_TRUE(cost->Evaluate(params, r, jacobians));
    const Eigen::Vector3d want = expected(aa);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r[i], want[i], 1e-9) << "residual " << i;
    constexpr double kStep = 1e-6;
    for (int c = 0; c < 3; ++c) {
      Eigen::Vector3d lo = aa, hi = aa;
      lo[c] -= kStep;
      hi[c] += kStep;
      const Eigen::Vector3d d = (expected(hi) - expected(lo)) / (2 * kStep);
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(J[3 * i + c], d[i], 1e-5 * std::max(1.0, std::abs(d[i])))
            << "d r" << i << " / d aa" << c;
    }
  }
  // A one-degree rotation about the camera's x axis is one sigma on that axis's 1-degree prior.
  std::unique_ptr<ceres::CostFunction> unit(CreateRotationPrior(R_meas, Eigen::Vector3d::Ones()));
  const Eigen::Matrix3d R_off = Eigen::AngleAxisd(M_PI / 180.0, Eigen::Vector3d::UnitX()) * R_meas;
  const Eigen::Vector3d aa_off = Pose{Eigen::Vector3d::Zero(), R_off}.AngleAxis();
  const double* params[] = {aa_off.data()};
  double r[3];
  ASSERT_TRUE(unit->Evaluate(params, r, nullptr));
  EXPECT_NEAR(r[0], 1.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_NEAR(r[2], 0.0, 1e-9);
}

// ---- losses ---------------------------------------------------------------------------------

TEST(Losses, DerivativesMatchNumericDifferencesAndNormalisation) {
  LossOptions o;
  o.scale = 1.7;
  o.outlier_ratio = 0.03;
  o.outlier_width = 8.0;
  for (LossType t : {LossType::kHuber, LossType::kPseudoHuber, LossType::kCauchy,
                     LossType::kBlakeZisserman, LossType::kCorruptedGaussian}) {
    o.type = t;
    std::unique_ptr<ceres::LossFunction> loss(MakeLoss(o));
    ASSERT_TRUE(loss);
    double r0[3];
    loss->Evaluate(0.0, r0);
    EXPECT_NEAR(r0[0], 0.0, 1e-12) << ToString(t);
    EXPECT_NEAR(r0[1], 1.0, 1e-12) << ToString(t);
    for (double s : {0.01, 0.5, 2.0, 2.9, 3.1, 9.0, 40.0, 300.0}) {
      const double h = 1e-6 * std::max(1.0, s);
      double a[3], b[3], c[3];
      loss->Evaluate(s, a);
      loss->Evaluate(s + h, b);
      loss->Evaluate(s - h, c);
      EXPECT_NEAR(a[1], (b[0] - c[0]) / (2 * h), 1e-6 * std::max(1.0, std::abs(a[1])))
          << ToString(t) << " s=" << s;
      if (t != LossType::kHuber || std::abs(s - o.scale * o.scale) > 0.1) {
        EXPECT_NEAR(a[2], (b[1] - c[1]) / (2 * h), 1e-5) << ToString(t) << " s=" << s;
      }
      EXPECT_GE(a[1], 0.0);
      EXPECT_LE(a[1], 1.0 + 1e-12);  // robust: never heavier than least squares
    }
  }
}

TEST(Losses, PseudoHuberIsTheTextbookFunctionAndEqualsSoftLOne) {
  const double a = 2.5;
  PseudoHuberLoss ph(a);
  ceres::SoftLOneLoss soft(a);
  for (double r : {0.0, 0.3, 1.0, 4.0, 25.0}) {
    double p[3], q[3];
    ph.Evaluate(r * r, p);
    soft.Evaluate(r * r, q);
    // Ceres cost 1/2 rho(r^2) = a^2 (sqrt(1 + (r/a)^2) - 1).
    EXPECT_NEAR(0.5 * p[0], a * a * (std::sqrt(1 + (r / a) * (r / a)) - 1), 1e-12);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], q[i], 1e-12);
  }
}

TEST(Losses, RedescendingLossesAreBounded) {
  BlakeZissermanLoss bz(1.0, 0.01);
  double r[3];
  bz.Evaluate(1e6, r);
  EXPECT_NEAR(r[0], 1.01 * std::log(1.01 / 0.01), 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  CorruptedGaussianLoss cg(1.0, 0.05, 10.0);
  double small[3], big[3];
  cg.Evaluate(1.0, small);
  cg.Evaluate(1e4, big);
  // Far outliers are weighted like the wide component: weight ratio ~ 1/w^2 of the inlier.
  EXPECT_LT(big[1], 0.05);
  EXPECT_GT(small[1], 0.5);
  EXPECT_TRUE(std::isfinite(big[0]) && std::isfinite(big[2]));
  EXPECT_EQ(LossTypeFromString("blake-zisserman"), LossType::kBlakeZisserman);
  EXPECT_FALSE(LossTypeFromString("l1"));
}

// ---- whole adjustments ---------------------------------------------------------------------

TEST(Adjust, ExactObservationsAndPerturbedPosesRecoverTruthToMicrometres) {
  test::SynthOptions so;
  so.noisy_priors = false;
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  b.mounting.boresight_deg.setZero();  // truth has none either
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0, 1);
  for (Camera& c : b.cameras) {
    c.C += test::Draw3(n, rng);
    c.angle_axis += 0.001 * test::Draw3(n, rng);
  }
  for (Point& p : b.points) p.X += 0.5 * test::Draw3(n, rng);
  AdjustOptions o;
  o.reprojection.loss.type = LossType::kSquared;
  o.gps.enabled = false;  // datum from the fixed GCPs alone
  o.ins.enabled = false;
  const AdjustSummary sum = Adjust(b, o, Progress::Null());
  ASSERT_TRUE(sum.usable) << sum.termination;
  EXPECT_LT(MaxCentreError(b, s.true_poses), 1e-6);
  EXPECT_LT(MaxRotationErrorDeg(b, s.true_poses), 1e-7);
  EXPECT_EQ(sum.cameras, so.strips * so.per_strip);
  EXPECT_GT(sum.observations, 1000);
}

TEST(Adjust, GpsBiasIsRecoveredWithinThreeSigmaFromGcps) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.gps_bias = {0.8, -0.5, 1.2};
  so.gcps = 6;
  so.gcp_sigma = 0.02;
  so.seed = 11;
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  b.mounting.boresight_deg.setZero();
  s.true_mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(b);
  AdjustOptions o;
  o.gps_bias = GpsBiasMode::kBlock;
  const AdjustSummary sum = Adjust(b, o, Progress::Null());
  ASSERT_TRUE(sum.usable);
  const Precision prec = ComputePrecision(b, o, {}, sum.sigma0, Progress::Null());
  ASSERT_TRUE(prec.available) << prec.message;
  ASSERT_EQ(prec.sigma_gps_bias_m.size(), 1u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(b.gps_bias[0][i] - so.gps_bias[i]), 3 * prec.sigma_gps_bias_m[0][i])
        << "axis " << i << ": " << b.gps_bias[0][i] << " sigma " << prec.sigma_gps_bias_m[0][i];
    EXPECT_LT(prec.sigma_gps_bias_m[0][i], 0.1);
  }
  // Without the bias parameter the cameras absorb it: worse centres.
  EXPECT_LT(MaxCentreError(b, s.true_poses), 0.15);
  EXPECT_NEAR(sum.sigma0, 1.0, 0.15);
}

TEST(Adjust, BoresightMisalignmentIsRecovered) {
  test::SynthOptions so;
  so.noise_px = 0.3;
  so.boresight_deg = {0.1, -0.1, 0.1};  // 0.17 deg total, 0.1 deg per axis
  so.ins_sigma_deg = 0.003;
  so.seed = 21;
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  test::InitialiseFromPriors(b);  // prior boresight is zero
  AdjustOptions o;
  o.estimate_boresight = true;
  const AdjustSummary sum = Adjust(b, o, Progress::Null());
  ASSERT_TRUE(sum.usable);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(b.mounting.boresight_deg[i], so.boresight_deg[i], 0.005) << "axis " << i;
  const Precision prec = ComputePrecision(b, o, {}, sum.sigma0, Progress::Null());
  ASSERT_TRUE(prec.available);
  ASSERT_TRUE(prec.sigma_boresight_deg);
  EXPECT_LT(prec.sigma_boresight_deg->maxCoeff(), 0.003);
}

TEST(Adjust, LeverArmAndGpsTermsAreConsistentWithTheMountingModel) {
  // Exact priors: the truth has zero residual in the GPS and INS terms, so the solution must
  // stay at the truth even with every mounting parameter free.
  test::SynthOptions so;
  so.noisy_priors = false;
  so.boresight_deg = {0.05, 0.02, -0.03};
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  b.mounting = s.true_mounting;
  b.mounting_prior = s.true_mounting;
  AdjustOptions o;
  o.estimate_lever_arm = true;
  o.estimate_boresight = true;
  o.gps_bias = GpsBiasMode::kBlock;
  const AdjustSummary sum = Adjust(b, o, Progress::Null());
  ASSERT_TRUE(sum.usable);
  EXPECT_LT(sum.final_cost, 1e-12);
  EXPECT_LT(MaxCentreError(b, s.true_poses), 1e-6);
  EXPECT_LT((b.mounting.lever_arm_gps_ins - so.lever_arm_gps_ins).norm(), 1e-6);
}

TEST(Adjust, OutlierLoopRemovesGrossErrorsAndMatchesTheCleanSolution) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.seed = 31;
  test::Synth clean = test::MakeSynth(so);
  so.outlier_fraction = 0.05;
  // Outlier draws change the random stream, so both solutions are compared with the truth.
  test::Synth dirty = test::MakeSynth(so);
  test::InitialiseFromPriors(clean.block);
  test::InitialiseFromPriors(dirty.block);
  AdjustOptions o;
  OutlierOptions oo;
  oo.max_reprojection_px = 4 * so.noise_px;
  const auto rc = AdjustWithOutlierRemoval(clean.block, o, oo, Progress::Null());
  const auto rd = AdjustWithOutlierRemoval(dirty.block, o, oo, Progress::Null());
  ASSERT_TRUE(rd.final.usable);
  // Every point holding an outlier observation is gone.
  int outliers = 0, missed = 0;
  for (size_t i = 0; i < dirty.block.observations.size(); ++i)
    if (dirty.outlier_obs[i]) {
      ++outliers;
      missed += dirty.block.points[dirty.block.observations[i].point].active;
    }
  EXPECT_GT(outliers, 50);
  EXPECT_EQ(missed, 0);
  EXPECT_GE(rd.rounds.size(), 2u);
  EXPECT_GT(rd.rounds[0].removed_reprojection, 0);
  EXPECT_LT(rc.removed_total, 5);  // 4 sigma: almost nothing removed from clean data
  // Within noise: camera errors against truth comparable to the outlier-free solution.
  const Precision prec = ComputePrecision(clean.block, o, {}, rc.final.sigma0, Progress::Null());
  ASSERT_TRUE(prec.available);
  double mean_sigma = 0, rms_clean = 0, rms_dirty = 0;
  for (size_t i = 0; i < clean.true_poses.size(); ++i) {
    mean_sigma += prec.cameras[i]->sigma_C.squaredNorm();
    rms_clean += (clean.block.cameras[i].C - clean.true_poses[i].C).squaredNorm();
    rms_dirty += (dirty.block.cameras[i].C - dirty.true_poses[i].C).squaredNorm();
  }
  const double n = double(clean.true_poses.size());
  mean_sigma = std::sqrt(mean_sigma / n);
  rms_clean = std::sqrt(rms_clean / n);
  rms_dirty = std::sqrt(rms_dirty / n);
  EXPECT_LT(rms_dirty, 2.0 * mean_sigma) << "clean " << rms_clean << " dirty " << rms_dirty;
  EXPECT_LT(rms_dirty, 1.5 * rms_clean + 0.2 * mean_sigma);
  EXPECT_NEAR(rd.final.sigma0, 1.0, 0.2);
}

// The pipeline's path (FinalAdjustment::kAfterRemoval, then the variance components) skips the
// loop's final solve, but must end at the same solution as the loop with its final solve: the
// stopping rules the last solve ran with are the full ones either way.
TEST(Adjust, SkippedFinalSolveIsConvergedByTheVarianceComponents) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.seed = 31;
  so.outlier_fraction = 0.05;
  test::Synth a = test::MakeSynth(so);
  test::InitialiseFromPriors(a.block);
  test::Synth b = a;
  AdjustOptions o;
  OutlierOptions oo;
  oo.max_reprojection_px = 4 * so.noise_px;
  const auto full = AdjustWithOutlierRemoval(a.block, o, oo, Progress::Null());
  auto skipped =
      AdjustWithOutlierRemoval(b.block, o, oo, Progress::Null(), FinalAdjustment::kAfterRemoval);
  ASSERT_EQ(skipped.rounds.size() + 1, full.rounds.size());
  EXPECT_EQ(skipped.removed_total, full.removed_total);
  EXPECT_EQ(full.final.step_tolerance_px, o.step_tolerance_px);
  EXPECT_EQ(skipped.final.step_tolerance_px, oo.removal_step_tolerance_px);
  // No tie sigma to estimate: the variance components only converge the loose final solve.
  VarianceComponentOptions vc;
  vc.tie_points = false;
  EstimateTieVariance(b.block, o, vc, &skipped.final, Progress::Null());
  EXPECT_EQ(skipped.final.step_tolerance_px, o.step_tolerance_px);
  EXPECT_EQ(skipped.final.function_tolerance, o.function_tolerance);
  // The convergence is the loop's own final solve, from the same state with the same rules:
  // the same cameras bit for bit (the solver runs on one thread).
  ASSERT_EQ(a.block.cameras.size(), b.block.cameras.size());
  double worst = 0, error = 0;
  for (size_t c = 0; c < a.block.cameras.size(); ++c) {
    worst = std::max(worst, (a.block.cameras[c].C - b.block.cameras[c].C).norm());
    error = std::max(error, (a.block.cameras[c].C - a.true_poses[c].C).norm());
  }
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(error, 0.01) << "noisy data: the solves have something to converge";
  EXPECT_NEAR(skipped.final.sigma0, full.final.sigma0, 1e-3 * full.final.sigma0);
}

TEST(Adjust, CheckPointErrorsAgreeWithPropagatedCovariance) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.cps = 40;
  so.gcps = 6;
  so.seed = 41;
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  b.mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(b);
  AdjustOptions o;
  const AdjustSummary sum = Adjust(b, o, Progress::Null());
  ASSERT_TRUE(sum.usable);
  const std::vector<Point> before = b.points;
  EXPECT_EQ(TriangulateCheckPoints(b), so.cps);
  const Precision prec = ComputePrecision(b, o, {}, sum.sigma0, Progress::Null());
  ASSERT_TRUE(prec.available) << prec.message;
  ASSERT_EQ(int(prec.check_points.size()), so.cps);
  double chi2 = 0;
  for (const PointPrecision& pp : prec.check_points) {
    const Eigen::Vector3d e = b.points[pp.point].X - s.true_points[pp.point];
    chi2 += e.dot(pp.cov.inverse() * e);
    EXPECT_NEAR(pp.ellipsoid.semi_axes.squaredNorm(), pp.cov.trace(), 1e-12);
  }
  // Mean Mahalanobis^2 per coordinate ~ 1 (120 dof: 0.7 .. 1.35 at ~99 %).
  const double ratio = chi2 / (3.0 * so.cps);
  EXPECT_GT(ratio, 0.6);
  EXPECT_LT(ratio, 1.45);
  // Check points never steer: adjusting again after triangulating them changes nothing.
  Block again = b;
  Adjust(again, o, Progress::Null());
  for (size_t c = 0; c < b.cameras.size(); ++c)
    EXPECT_LT((again.cameras[c].C - b.cameras[c].C).norm(), 1e-6);
}

TEST(Adjust, NoDatumMeansNoPrecision) {
  test::SynthOptions so;
  so.gcps = 0;
  so.noise_px = 0.5;
  test::Synth s = test::MakeSynth(so);
  test::InitialiseFromPriors(s.block);
  AdjustOptions o;
  o.gps.enabled = false;
  o.ins.enabled = false;
  const AdjustSummary sum = Adjust(s.block, o, Progress::Null());
  const Precision prec = ComputePrecision(s.block, o, {}, sum.sigma0, Progress::Null());
  EXPECT_FALSE(prec.available);
  EXPECT_NE(prec.message.find("datum"), std::string::npos);
}

// The synthetic block over flat ground: the terrain replaced by the plane z = 0, observations
// re-projected exactly, the initial state from the priors.
namespace {
test::Synth FlatGroundSynth(const test::SynthOptions& so) {
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  // Flat ground: replace the terrain by the plane z = 0 and re-project.
  for (size_t p = 0; p < b.points.size(); ++p) s.true_points[p].z() = 0;
  for (Observation& ob : b.observations)
    ob.pixel =
        *ProjectPoint(b.sensors[0].Current(), s.true_poses[ob.camera], s.true_points[ob.point]);
  for (Point& p : b.points) {
    p.known.z() = 0;
    p.X.z() = 0;
  }
  b.mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(b);
  return s;
}
}  // namespace

TEST(Adjust, SceneTermPullsPointsOntoTheSurface) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  test::Synth s = FlatGroundSynth(so);
  Block& b = s.block;
  PlaneSurface plane(0.0);
  AdjustOptions o;
  o.scene.enabled = true;
  o.scene.loss.type = LossType::kSquared;
  o.scene_sigma_m = 0.001;
  o.scene_cell_m = 0;  // the surface is exact: no DEM offsets
  o.scene_surface = &plane;
  Adjust(b, o, Progress::Null());
  double worst = 0;
  for (const Point& p : b.points)
    if (p.kind == PointKind::kTie && p.active) worst = std::max(worst, std::abs(p.X.z()));
  EXPECT_LT(worst, 0.005);
  o.scene.enabled = true;
  o.scene_surface = nullptr;
  EXPECT_FALSE(o.Check().empty());
}

// A DEM that is 3 m too low everywhere (the bias SRTM typically has) on a GCP-controlled block
// over flat ground. With DEM offsets the scene term measures the bias and leaves the block where
// the GCPs put it; weighting every point independently lets hundreds of points "know" the
// height to centimetres and drags the block towards the wrong DEM.
TEST(Adjust, SceneTermEstimatesADemBiasInsteadOfFollowingIt) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.gps_sigma = 1.0;  // DGPS class: the height comes from the GCPs
  so.gcp_sigma = 0.02;
  so.seed = 7;
  auto mean_cp_dz = [](const test::Synth& s, Block b) {
    TriangulateCheckPoints(b);
    double sum = 0;
    int n = 0;
    for (size_t p = 0; p < b.points.size(); ++p)
      if (b.points[p].kind == PointKind::kCheck && b.points[p].active) {
        sum += b.points[p].X.z() - s.true_points[p].z();
        ++n;
      }
    EXPECT_GT(n, 5);
    return sum / std::max(1, n);
  };
  const double bias = 3.0;
  PlaneSurface dem(-bias);
  AdjustOptions o;
  o.scene.enabled = true;
  o.scene_surface = &dem;
  o.scene_sigma_m = 0.5;
  o.scene_cell_m = 200;
  o.scene_cell_sigma_m = 5.0;

  test::Synth with_offsets = FlatGroundSynth(so);
  const AdjustSummary sum = Adjust(with_offsets.block, o, Progress::Null());
  ASSERT_TRUE(sum.usable);
  ASSERT_GE(sum.scene_offsets.offset_m.size(), 4u);
  for (const auto& [cell, offset] : sum.scene_offsets.offset_m) EXPECT_NEAR(offset, bias, 0.1);
  const double dz_offsets = mean_cp_dz(with_offsets, with_offsets.block);
  EXPECT_LT(std::abs(dz_offsets), 0.05);

  test::Synth independent = FlatGroundSynth(so);
  o.scene_cell_m = 0;
  Adjust(independent.block, o, Progress::Null());
  const double dz_independent = mean_cp_dz(independent, independent.block);
  EXPECT_LT(dz_independent, -0.3) << "an exact-DEM model should be dragged towards the bias";
}

// tau_m is a test of its own: it removes points far from the scene with the scene term off.
TEST(Adjust, SceneDistanceRemovalWorksWithoutTheSceneTerm) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  test::Synth s = test::MakeSynth(so);  // undulating ground around z = 0
  Block& b = s.block;
  b.mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(b);
  PlaneSurface plane(0.0);
  AdjustOptions o;
  ASSERT_FALSE(o.scene.enabled);
  OutlierOptions out;
  out.max_scene_distance_m = 1.0;
  EXPECT_THROW(AdjustWithOutlierRemoval(b, o, out, Progress::Null()), InputError);
  o.scene_surface = &plane;
  const OutlierLoopResult r = AdjustWithOutlierRemoval(b, o, out, Progress::Null());
  int beyond_truth = 0;
  for (size_t p = 0; p < b.points.size(); ++p)
    if (b.points[p].kind == PointKind::kTie) beyond_truth += std::abs(s.true_points[p].z()) > 1.2;
  ASSERT_GT(beyond_truth, 10) << "the test needs ground more than tau_m off the plane";
  EXPECT_GE(r.rounds.front().removed_scene, beyond_truth / 2);
  for (const Point& p : b.points) {
    if (p.kind == PointKind::kTie && p.active) {
      EXPECT_LE(std::abs(p.X.z()), 1.0 + 0.05);
    }
  }
}

TEST(Adjust, CameraGroupTermKeepsRelativePoses) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.gps_sigma = 2.0;  // weak GPS: the group term has to carry the relative geometry
  test::Synth s = test::MakeSynth(so);
  Block& b = s.block;
  b.mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(b);
  for (size_t c = 0; c < b.cameras.size(); ++c) {
    b.cameras[c].group = int(c) / 2;  // pairs
    // The group's relative pose is known exactly (rig calibration): measured = truth.
    b.cameras[c].measured = s.true_poses[c];
  }
  AdjustOptions o;
  o.camera_groups.enabled = true;
  o.group_sigma_m = 1e-4;
  o.group_sigma_deg = 1e-5;
  Adjust(b, o, Progress::Null());
  // What the term holds: the members' relative rotation and the difference of their centres
  // (compared in the measured INS frame, a constant rotation of the world difference).
  for (size_t c = 1; c < b.cameras.size(); c += 2) {
    const Pose pi = b.cameras[c].pose(), pj = b.cameras[c - 1].pose();
    const Pose& ti = s.true_poses[c];
    const Pose& tj = s.true_poses[c - 1];
    EXPECT_LT(((pi.C - pj.C) - (ti.C - tj.C)).norm(), 1e-3);
    const Eigen::Matrix3d dR = pi.R_cam_from_world * pj.R_cam_from_world.transpose() *
                               (ti.R_cam_from_world * tj.R_cam_from_world.transpose()).transpose();
    EXPECT_LT(RotationVectorDeg(dR).norm(), 1e-3);
  }
}

TEST(Adjust, CancelLeavesTheBlockUnchanged) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  test::Synth s = test::MakeSynth(so);
  test::InitialiseFromPriors(s.block);
  const Block before = s.block;
  CallbackProgress progress([](double, const std::string&) {});
  progress.RequestCancel();
  EXPECT_THROW(Adjust(s.block, {}, progress), Cancelled);
  for (size_t c = 0; c < before.cameras.size(); ++c)
    EXPECT_EQ(before.cameras[c].C, s.block.cameras[c].C);
  AdjustOptions bad;
  bad.reprojection.loss.scale = -1;
  EXPECT_THROW(Adjust(s.block, bad, Progress::Null()), InputError);
}

TEST(Adjust, SparseAndIterativeSchurAgreeWithDenseSchur) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.seed = 51;
  test::Synth s = test::MakeSynth(so);
  s.block.mounting.boresight_deg.setZero();
  test::InitialiseFromPriors(s.block);
  Block dense = s.block, sparse = s.block, iterative = s.block;
  AdjustOptions o;
  o.solver = SolverChoice::kDenseSchur;
  const AdjustSummary a = Adjust(dense, o, Progress::Null());
  o.solver = SolverChoice::kSparseSchur;
  const AdjustSummary b = Adjust(sparse, o, Progress::Null());
  o.solver = SolverChoice::kIterativeSchur;
  const AdjustSummary c = Adjust(iterative, o, Progress::Null());
  EXPECT_NE(a.solver, b.solver);
  EXPECT_NE(b.solver, c.solver);
  EXPECT_NEAR(a.final_cost, b.final_cost, 1e-6 * a.final_cost);
  EXPECT_NEAR(a.final_cost, c.final_cost, 1e-4 * a.final_cost);
  for (size_t i = 0; i < dense.cameras.size(); ++i) {
    EXPECT_LT((dense.cameras[i].C - sparse.cameras[i].C).norm(), 1e-5);
    EXPECT_LT((dense.cameras[i].C - iterative.cameras[i].C).norm(), 1e-3);
  }
}

// The camera-step stopping rule (AdjustOptions::step_tolerance_px): with gross outliers under
// the Huber loss the cost creeps on after the cameras have settled. Stopping at a 1e-3 px image
// step leaves every camera within 5e-3 px (as an image displacement; 1/100 of the 0.5 px noise)
// of the solution converged to a 1e-14 cost change without the rule, in fewer iterations. The
// creep converges linearly, so the distance left exceeds the last step (1.6e-3 px measured).
TEST(Adjust, CameraStepRuleStopsWhereTheCamerasHaveSettled) {
  test::SynthOptions so;
  so.noise_px = 0.5;
  so.outlier_fraction = 0.05;
  so.seed = 61;
  test::Synth s = test::MakeSynth(so);
  test::InitialiseFromPriors(s.block);
  Block ruled = s.block, converged = s.block;
  AdjustOptions o;
  const AdjustSummary a = Adjust(ruled, o, Progress::Null());
  o.step_tolerance_px = 0;
  o.function_tolerance = 1e-14;
  o.parameter_tolerance = 1e-16;
  o.max_iterations = 1000;
  const AdjustSummary b = Adjust(converged, o, Progress::Null());
  ASSERT_TRUE(a.usable);
  ASSERT_TRUE(b.usable);
  EXPECT_NE(a.termination.find("cameras settled"), std::string::npos) << a.termination;
  EXPECT_LT(a.iterations, b.iterations);
  std::printf("camera-step rule: %d iterations (%s), converged: %d iterations\n", a.iterations,
              a.termination.c_str(), b.iterations);
  const double f = s.block.sensors[0].params[kF];
  for (size_t c = 0; c < ruled.cameras.size(); ++c) {
    const double depth = so.height;  // nadir block over ground at ~so.height below
    const double image_px =
        f * (ruled.cameras[c].angle_axis - converged.cameras[c].angle_axis).norm() +
        f * (ruled.cameras[c].C - converged.cameras[c].C).norm() / depth;
    EXPECT_LT(image_px, 5e-3) << "camera " << c;
  }
  AdjustOptions bad;
  bad.step_tolerance_px = -1;
  EXPECT_THROW(Adjust(ruled, bad, Progress::Null()), InputError);
}
