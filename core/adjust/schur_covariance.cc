#include "core/adjust/schur_covariance.h"

#include <ceres/crs_matrix.h>
#include <ceres/manifold.h>

#include <Eigen/Dense>
#include <algorithm>
#include <utility>

namespace aerotri::adjust::internal {
namespace {

// A pivot of the Jacobi-scaled reduced system below this fraction of the largest marks the
// system as rank deficient: a condition number of 1e14 of the normal matrix, 1e7 of the
// Jacobian, where double precision leaves no significant digit in the covariance.
constexpr double kMinReciprocalCondition = 1e-14;

}  // namespace

bool SchurCovariance::Compute(ceres::Problem& problem, const std::vector<double*>& eliminated,
                              const std::vector<double*>& kept, int num_threads, std::string* why) {
  columns_.clear();
  cov_.resize(0, 0);
  std::map<const double*, Column> columns;  // columns_ once the covariance exists
  int n = 0;
  for (double* b : kept) {
    Column c;
    c.offset = n;
    c.tangent = problem.ParameterBlockTangentSize(b);
    const int size = problem.ParameterBlockSize(b);
    c.lift = Eigen::MatrixXd::Identity(size, c.tangent);
    if (const ceres::Manifold* m = problem.GetManifold(b)) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> plus(size, c.tangent);
      if (!m->PlusJacobian(b, plus.data())) {
        *why = "a manifold's Plus Jacobian could not be evaluated";
        return false;
      }
      c.lift = plus;
    }
    n += c.tangent;
    columns.emplace(b, std::move(c));
  }

  // The Jacobian with the robust loss applied, points' columns first (3 each), then theta.
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = eliminated;
  eo.parameter_blocks.insert(eo.parameter_blocks.end(), kept.begin(), kept.end());
  eo.apply_loss_function = true;
  eo.num_threads = num_threads;  // every Jacobian entry has its own slot: thread-independent
  ceres::CRSMatrix J;
  if (!problem.Evaluate(eo, nullptr, nullptr, nullptr, &J)) {
    *why = "the Jacobian could not be evaluated";
    return false;
  }
  const int num_points = int(eliminated.size());
  const int point_cols = 3 * num_points;

  // H_tt (into S), H_pp and H_pt, row by row in the problem's residual order.
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(n, n);
  std::vector<Eigen::Matrix3d> hpp(num_points, Eigen::Matrix3d::Zero());
  std::vector<std::vector<std::pair<int, Eigen::Vector3d>>> hpt(num_points);
  {
    // Sized once: growing 41k vectors entry by entry was a quarter of the covariance's time.
    std::vector<int> entries(num_points, 0);
    for (int r = 0; r < J.num_rows; ++r) {
      int point = -1, count = 0;
      for (int k = J.rows[r]; k < J.rows[r + 1]; ++k) {
        if (J.cols[k] >= point_cols)
          ++count;
        else
          point = J.cols[k] / 3;
      }
      if (point >= 0) entries[point] += count;
    }
    for (int p = 0; p < num_points; ++p) hpt[p].reserve(entries[p]);
  }
  std::vector<std::pair<int, double>> theta;
  for (int r = 0; r < J.num_rows; ++r) {
    int point = -1;
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    theta.clear();
    for (int k = J.rows[r]; k < J.rows[r + 1]; ++k) {
      const int c = J.cols[k];
      if (c >= point_cols) {
        theta.emplace_back(c - point_cols, J.values[k]);
        continue;
      }
      if (point >= 0 && point != c / 3) {
        *why = "a residual couples two points";
        return false;
      }
      point = c / 3;
      a[c % 3] = J.values[k];
    }
    for (const auto& [ci, vi] : theta)
      for (const auto& [cj, vj] : theta) S(ci, cj) += vi * vj;
    if (point < 0) continue;
    hpp[point] += a * a.transpose();
    for (const auto& [c, v] : theta) hpt[point].emplace_back(c, a * v);
  }

  // S = H_tt - sum_p H_tp H_pp^-1 H_pt.
  std::vector<Eigen::Vector3d> w, hw;
  std::vector<int> cols;
  for (int p = 0; p < num_points; ++p) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(hpp[p]);
    const Eigen::Vector3d ev = es.eigenvalues();  // ascending
    if (!(ev[0] > kMinReciprocalCondition * ev[2])) {
      *why = "a point is not determined by its observations (rank-deficient normal matrix)";
      return false;
    }
    const Eigen::Matrix3d hinv = hpp[p].inverse();
    auto& entries = hpt[p];
    std::stable_sort(entries.begin(), entries.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    cols.clear();
    w.clear();
    for (const auto& [c, v] : entries) {
      if (!cols.empty() && cols.back() == c) {
        w.back() += v;
      } else {
        cols.push_back(c);
        w.push_back(v);
      }
    }
    hw.resize(w.size());
    for (size_t i = 0; i < w.size(); ++i) hw[i] = hinv * w[i];
    for (size_t i = 0; i < w.size(); ++i)
      for (size_t j = 0; j < w.size(); ++j) S(cols[i], cols[j]) -= w[i].dot(hw[j]);
  }

  // Inverse of the Jacobi-scaled S (pivoted LDL^T), checked for rank.
  const Eigen::VectorXd diag = S.diagonal();
  if (n > 0 && !(diag.minCoeff() > 0)) {
    *why = "a parameter is not determined by any observation (rank-deficient normal matrix)";
    return false;
  }
  const Eigen::VectorXd scale = diag.cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd scaled = scale.asDiagonal() * S * scale.asDiagonal();
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(scaled);
  if (n > 0) {
    const Eigen::VectorXd pivots = ldlt.vectorD();
    if (ldlt.info() != Eigen::Success ||
        !(pivots.minCoeff() > kMinReciprocalCondition * pivots.cwiseAbs().maxCoeff())) {
      *why = "the reduced camera system is rank-deficient";
      return false;
    }
  }
  cov_ = scale.asDiagonal() * ldlt.solve(Eigen::MatrixXd::Identity(n, n)) * scale.asDiagonal();
  cov_ = 0.5 * (cov_ + cov_.transpose()).eval();
  columns_ = std::move(columns);
  return true;
}

bool SchurCovariance::GetCovarianceBlock(const double* a, const double* b, double* out) const {
  const auto ia = columns_.find(a), ib = columns_.find(b);
  if (ia == columns_.end() || ib == columns_.end()) return false;
  const Column &ca = ia->second, &cb = ib->second;
  const Eigen::MatrixXd m =
      ca.lift * cov_.block(ca.offset, cb.offset, ca.tangent, cb.tangent) * cb.lift.transpose();
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out, m.rows(),
                                                                                     m.cols()) = m;
  return true;
}

}  // namespace aerotri::adjust::internal
