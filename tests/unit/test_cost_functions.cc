// The analytic reprojection Jacobian of the bundle adjustment (cost_functions.cc) against Ceres
// autodiff of the plain projection formula (core/camera/intrinsics.h's NormalizedToPixel after
// ceres::AngleAxisRotatePoint): every block, every parameter, at rotations from 0 to ~pi.

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <random>

#include "core/adjust/cost_functions.h"
#include "core/camera/intrinsics.h"

namespace aerotri::adjust {
namespace {

// The projection written once more, plainly, for autodiff: the independent reference.
struct ReferenceProjection {
  Eigen::Vector2d pixel;
  double sigma, skew;
  template <typename T>
  bool operator()(const T* k, const T* C, const T* aa, const T* X, T* r) const {
    const T d[3] = {X[0] - C[0], X[1] - C[1], X[2] - C[2]};
    T x[3];
    ceres::AngleAxisRotatePoint(aa, d, x);
    if (!(x[2] > T(0))) {
      r[0] = r[1] = T(0);
      return true;
    }
    T u, v;
    NormalizedToPixel(k, skew, x[0] / x[2], x[1] / x[2], &u, &v);
    r[0] = (u - pixel.x()) / sigma;
    r[1] = (v - pixel.y()) / sigma;
    return true;
  }
};

struct Case {
  double k[kIntrinsicsParams];
  double C[3], aa[3], X[3];
};

// Evaluates both cost functions and compares residuals and all four Jacobian blocks.
void ExpectSame(const Case& c, const Eigen::Vector2d& pixel, double sigma, double skew) {
  std::unique_ptr<ceres::CostFunction> analytic(CreateReprojectionCost(pixel, sigma, skew));
  ceres::AutoDiffCostFunction<ReferenceProjection, 2, kIntrinsicsParams, 3, 3, 3> reference(
      new ReferenceProjection{pixel, sigma, skew});
  const double* params[4] = {c.k, c.C, c.aa, c.X};
  const int sizes[4] = {kIntrinsicsParams, 3, 3, 3};
  double ra[2], rr[2];
  std::vector<double> ja[4], jr[4];
  double *pa[4], *pr[4];
  for (int b = 0; b < 4; ++b) {
    ja[b].assign(2 * sizes[b], -7.0);
    jr[b].assign(2 * sizes[b], -9.0);
    pa[b] = ja[b].data();
    pr[b] = jr[b].data();
  }
  ASSERT_TRUE(analytic->Evaluate(params, ra, pa));
  ASSERT_TRUE(reference.Evaluate(params, rr, pr));
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(ra[i], rr[i], 1e-9 * (1 + std::abs(rr[i])));
  for (int b = 0; b < 4; ++b) {
    double scale = 1e-300;
    for (double v : jr[b]) scale = std::max(scale, std::abs(v));
    for (size_t i = 0; i < jr[b].size(); ++i)
      EXPECT_NEAR(ja[b][i], jr[b][i], 1e-9 * std::max(1.0, scale))
          << "block " << b << " entry " << i << " (rotation angle "
          << Eigen::Map<const Eigen::Vector3d>(c.aa).norm() << ")";
  }
  // Residual only: the same values without Jacobians.
  double r0[2];
  ASSERT_TRUE(analytic->Evaluate(params, r0, nullptr));
  EXPECT_EQ(r0[0], ra[0]);
  EXPECT_EQ(r0[1], ra[1]);
}

TEST(ReprojectionCost, AnalyticJacobianMatchesAutodiffOverRandomPoses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int tested = 0;
  for (int i = 0; i < 400; ++i) {
    Case c{};
    c.k[kF] = 3000 + 2000 * unit(rng);
    c.k[kCx] = 1400 + 100 * unit(rng);
    c.k[kCy] = 900 + 100 * unit(rng);
    c.k[kK1] = 0.3 * unit(rng);
    c.k[kK2] = 0.1 * unit(rng);
    c.k[kK3] = 0.05 * unit(rng);
    c.k[kP1] = 0.01 * unit(rng);
    c.k[kP2] = 0.01 * unit(rng);
    // Rotation angles spread over 0 .. ~3 rad, including the small-angle branch.
    const double angle = i % 4 == 0 ? 1e-4 * std::abs(unit(rng)) : 3.0 * std::abs(unit(rng));
    Eigen::Vector3d axis(unit(rng), unit(rng), unit(rng));
    axis.normalize();
    Eigen::Map<Eigen::Vector3d>(c.aa) = axis * angle;
    Eigen::Map<Eigen::Vector3d>(c.C) = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 500;
    // A point in front of the camera: camera frame -> world through R^T.
    Eigen::Vector3d x_cam(0.6 * unit(rng), 0.4 * unit(rng), 1.0);
    x_cam *= 800 + 400 * unit(rng);
    double minus[3] = {-c.aa[0], -c.aa[1], -c.aa[2]}, w[3];
    ceres::AngleAxisRotatePoint(minus, x_cam.data(), w);
    for (int j = 0; j < 3; ++j) c.X[j] = c.C[j] + w[j];
    ExpectSame(c, Eigen::Vector2d(1400 + 900 * unit(rng), 900 + 600 * unit(rng)),
               0.2 + std::abs(unit(rng)), i % 2 ? 0.0 : 3.0 * unit(rng));
    ++tested;
  }
  EXPECT_EQ(tested, 400);
}

TEST(ReprojectionCost, PointBehindTheCameraGivesZeroResidualAndJacobian) {
  Case c{};
  c.k[kF] = 1000;
  c.aa[0] = 0.1;
  c.X[2] = -50;  // camera at the origin looks along +z (nearly): the point is behind it
  ExpectSame(c, Eigen::Vector2d(10, 20), 0.5, 0.0);
  std::unique_ptr<ceres::CostFunction> cost(CreateReprojectionCost({10, 20}, 0.5, 0.0));
  const double* params[4] = {c.k, c.C, c.aa, c.X};
  double r[2], j3[6];
  double* jac[4] = {nullptr, nullptr, nullptr, j3};
  ASSERT_TRUE(cost->Evaluate(params, r, jac));
  EXPECT_EQ(r[0], 0);
  EXPECT_EQ(r[1], 0);
  for (double v : j3) EXPECT_EQ(v, 0);
}

}  // namespace
}  // namespace aerotri::adjust
