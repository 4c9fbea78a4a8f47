// The covariance of the reduced camera system (core/adjust/schur_covariance.h) against
// ceres::Covariance (sparse QR of the whole Jacobian, and dense SVD) on small adjusted blocks:
// every block pair of poses, self-calibrated intrinsics (a SubsetManifold), lever arm,
// boresight and GPS bias agrees to 1e-6 relative. A block without datum is refused.

#include <ceres/covariance.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "core/adjust/bundle_adjuster.h"
#include "core/adjust/problem_builder.h"
#include "core/adjust/schur_covariance.h"
#include "core/util/progress.h"
#include "tests/unit/test_adjust_synthetic.h"

namespace aerotri::adjust {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Blocks {
  std::vector<double*> points, kept;
};

Blocks Split(Block& block, internal::ProblemBuilder& builder) {
  ceres::Problem& problem = builder.problem();
  Blocks out;
  for (size_t p = 0; p < block.points.size(); ++p) {
    double* x = block.points[p].X.data();
    if (builder.point_in_problem(int(p)) && !problem.IsParameterBlockConstant(x))
      out.points.push_back(x);
  }
  const std::set<const double*> points(out.points.begin(), out.points.end());
  std::vector<double*> all;
  problem.GetParameterBlocks(&all);
  for (double* b : all) {
    if (!problem.IsParameterBlockConstant(b) && !points.count(b)) out.kept.push_back(b);
  }
  return out;
}

// Max over all kept block pairs of |ours - ceres| / sqrt(max diag(a) * max diag(b)).
double MaxRelativeDifference(ceres::Problem& problem, const internal::SchurCovariance& ours,
                             const std::vector<double*>& kept, ceres::CovarianceAlgorithmType alg,
                             int* compared) {
  std::vector<std::pair<const double*, const double*>> pairs;
  for (size_t i = 0; i < kept.size(); ++i)
    for (size_t j = i; j < kept.size(); ++j) pairs.emplace_back(kept[i], kept[j]);
  ceres::Covariance::Options co;
  co.algorithm_type = alg;
  co.apply_loss_function = true;
  ceres::Covariance reference(co);
  EXPECT_TRUE(reference.Compute(pairs, &problem));
  auto block = [&](const double* a, const double* b, bool mine) {
    RowMajor m(problem.ParameterBlockSize(a), problem.ParameterBlockSize(b));
    const bool ok = mine ? ours.GetCovarianceBlock(a, b, m.data())
                         : reference.GetCovarianceBlock(a, b, m.data());
    EXPECT_TRUE(ok);
    return Eigen::MatrixXd(m);
  };
  auto scale = [&](const double* a) { return block(a, a, false).diagonal().cwiseAbs().maxCoeff(); };
  double worst = 0;
  *compared = 0;
  for (const auto& [a, b] : pairs) {
    const Eigen::MatrixXd mine = block(a, b, true), theirs = block(a, b, false);
    const double s = std::sqrt(scale(a) * scale(b));
    worst = std::max(worst, (mine - theirs).cwiseAbs().maxCoeff() / s);
    ++*compared;
  }
  return worst;
}

test::Synth AdjustedBlock(AdjustOptions& o, bool self_calibrate) {
  test::SynthOptions so;
  so.strips = 2;
  so.per_strip = 4;
  so.tie_points = 150;
  so.cps = 0;
  so.gcps = 4;
  so.gcp_sigma = 0.03;
  so.noise_px = 0.4;
  so.gps_bias = {0.3, -0.2, 0.4};
  so.seed = 3;
  test::Synth s = test::MakeSynth(so);
  test::InitialiseFromPriors(s.block);
  o.gps_bias = GpsBiasMode::kBlock;
  o.estimate_lever_arm = true;
  o.estimate_boresight = true;
  if (self_calibrate)
    for (int k : {kF, kCx, kCy, kK1, kK2}) s.block.sensors[0].fixed[k] = false;
  const AdjustSummary sum = Adjust(s.block, o, Progress::Null());
  EXPECT_TRUE(sum.usable) << sum.termination;
  return s;
}

TEST(SchurCovariance, AgreesWithCeresCovarianceOnEveryBlockPair) {
  for (bool self_calibrate : {false, true}) {
    AdjustOptions o;
    test::Synth s = AdjustedBlock(o, self_calibrate);
    internal::ProblemBuilder builder(s.block, o);
    ceres::Problem& problem = builder.problem();
    const Blocks blocks = Split(s.block, builder);
    // 8 cameras x 2 blocks + lever arm + boresight + bias (+ the sensor).
    ASSERT_EQ(blocks.kept.size(), self_calibrate ? 20u : 19u);
    internal::SchurCovariance ours;
    std::string why;
    ASSERT_TRUE(ours.Compute(problem, blocks.points, blocks.kept, 1, &why)) << why;
    int compared = 0;
    const double qr =
        MaxRelativeDifference(problem, ours, blocks.kept, ceres::SPARSE_QR, &compared);
    std::printf("self-calibration %d: %d block pairs, max relative difference to sparse QR %.2e\n",
                int(self_calibrate), compared, qr);
    EXPECT_LT(qr, 1e-6) << "self-calibration " << self_calibrate;
    EXPECT_EQ(compared, int(blocks.kept.size() * (blocks.kept.size() + 1) / 2));
    EXPECT_LT(MaxRelativeDifference(problem, ours, blocks.kept, ceres::DENSE_SVD, &compared), 1e-6)
        << "self-calibration " << self_calibrate;
    // A fixed intrinsic has zero variance in the lifted (ambient) block, as in Ceres.
    if (self_calibrate) {
      RowMajor k(kIntrinsicsParams, kIntrinsicsParams);
      ASSERT_TRUE(ours.GetCovarianceBlock(s.block.sensors[0].params.data(),
                                          s.block.sensors[0].params.data(), k.data()));
      EXPECT_EQ(k(kK3, kK3), 0.0);
      EXPECT_GT(k(kF, kF), 0.0);
    }
  }
}

TEST(SchurCovariance, SameResultForAnyThreadCount) {
  AdjustOptions o;
  test::Synth s = AdjustedBlock(o, true);
  internal::ProblemBuilder builder(s.block, o);
  const Blocks blocks = Split(s.block, builder);
  internal::SchurCovariance one, two;
  std::string why;
  ASSERT_TRUE(one.Compute(builder.problem(), blocks.points, blocks.kept, 1, &why)) << why;
  ASSERT_TRUE(two.Compute(builder.problem(), blocks.points, blocks.kept, 2, &why)) << why;
  for (double* a : blocks.kept) {
    const int n = builder.problem().ParameterBlockSize(a);
    RowMajor x(n, n), y(n, n);
    ASSERT_TRUE(one.GetCovarianceBlock(a, a, x.data()));
    ASSERT_TRUE(two.GetCovarianceBlock(a, a, y.data()));
    EXPECT_EQ(Eigen::MatrixXd(x), Eigen::MatrixXd(y));
  }
}

TEST(SchurCovariance, BlockWithoutDatumIsRankDeficient) {
  // No GPS, no GCPs: the similarity transform of the whole block is free.
  test::SynthOptions so;
  so.strips = 2;
  so.per_strip = 3;
  so.tie_points = 100;
  so.gcps = 0;
  so.cps = 0;
  test::Synth s = test::MakeSynth(so);
  AdjustOptions o;
  o.gps.enabled = false;
  o.ins.enabled = false;
  internal::ProblemBuilder builder(s.block, o);
  const Blocks blocks = Split(s.block, builder);
  ASSERT_FALSE(blocks.kept.empty());
  internal::SchurCovariance cov;
  std::string why;
  EXPECT_FALSE(cov.Compute(builder.problem(), blocks.points, blocks.kept, 1, &why));
  EXPECT_NE(why.find("rank-deficient"), std::string::npos) << why;
  double m[9];
  EXPECT_FALSE(cov.GetCovarianceBlock(blocks.kept[0], blocks.kept[0], m));
}

}  // namespace
}  // namespace aerotri::adjust
