#pragma once
// Internal to core/adjust: the covariance of the camera-side parameters of an adjusted problem
// through the reduced camera system, the way a bundle adjustment is solved.
//
// With the points x_p eliminated, the covariance of the other parameters theta (poses,
// intrinsics, mounting, biases, ...) is exactly the inverse of the Schur complement
//   S = H_tt - sum_p H_tp H_pp^-1 H_pt,   H = J^T J  (robust loss applied, as in the solve),
// a dense matrix of the size of theta (6 per camera plus the few systematic parameters), so its
// inverse costs O(theta^3) however many points the block has. ceres::Covariance instead
// factors the whole Jacobian (sparse QR over points and cameras); on the demo block that is
// 5 s against ~0.1 s here. The precision of check points and GCPs is propagated from this
// covariance (precision.cc), never from the points' own blocks.
//
// Sums run in a fixed order (the problem's residual order, theta in the caller's order), so the
// result does not depend on where the allocator put the parameter blocks.

#include <ceres/problem.h>

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

namespace aerotri::adjust::internal {

class SchurCovariance {
 public:
  // eliminated: point blocks (3 values, no manifold); kept: every other non-constant parameter
  // block of the problem, in the order the covariance uses. Constant blocks are in neither.
  // Returns false with *why set when a point or the reduced system is singular (no datum, a
  // parameter no observation determines) or a residual couples two eliminated points.
  bool Compute(ceres::Problem& problem, const std::vector<double*>& eliminated,
               const std::vector<double*>& kept, int num_threads, std::string* why);

  // The covariance block of two kept blocks in their ambient coordinates (manifolds lifted
  // with their Plus Jacobians, as ceres::Covariance::GetCovarianceBlock), row-major
  // size(a) x size(b). False when a or b was not kept.
  bool GetCovarianceBlock(const double* a, const double* b, double* out) const;

 private:
  struct Column {
    int offset = 0;        // tangent offset in cov_
    int tangent = 0;       // tangent size
    Eigen::MatrixXd lift;  // ambient x tangent Plus Jacobian
  };
  std::map<const double*, Column> columns_;
  Eigen::MatrixXd cov_;  // tangent covariance of the kept blocks
};

}  // namespace aerotri::adjust::internal
