// A-posteriori precision of an adjusted block (the reduced camera system, schur_covariance.h)
// and its propagation to the check points, which are not part of the adjusted problem.

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/adjust/bundle_adjuster.h"
#include "core/adjust/cost_functions.h"
#include "core/adjust/problem_builder.h"
#include "core/adjust/schur_covariance.h"
#include "core/util/log.h"

namespace aerotri::adjust {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

Eigen::Vector3d SqrtDiag(const Eigen::Matrix3d& m) {
  return m.diagonal().cwiseMax(0.0).cwiseSqrt();
}

// Does the problem have an external datum? (GCP coordinates or GPS priors.)
std::string DatumDescription(const Block& block, const AdjustOptions& options) {
  int gcps = 0, gps = 0;
  for (const Point& p : block.points) gcps += p.kind == PointKind::kGcp && p.active;
  for (const Camera& c : block.cameras) gps += c.gps.has_value();
  std::string d;
  if (options.gcp.enabled && gcps > 0) d += std::to_string(gcps) + " GCPs";
  if (options.gps.enabled && gps > 0)
    d += (d.empty() ? "" : " + ") + std::to_string(gps) + " GPS priors";
  return d;
}

}  // namespace

Ellipsoid ErrorEllipsoid(const Eigen::Matrix3d& covariance) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(0.5 * (covariance + covariance.transpose()));
  Ellipsoid e;
  // Eigen sorts ascending; report descending.
  for (int i = 0; i < 3; ++i) {
    e.semi_axes[i] = std::sqrt(std::max(0.0, es.eigenvalues()[2 - i]));
    e.axes.col(i) = es.eigenvectors().col(2 - i);
  }
  return e;
}

Precision ComputePrecision(const Block& block_in, const AdjustOptions& options,
                           const PrecisionOptions& popt, double sigma0, Progress& progress) {
  Precision out;
  out.sigma0 = popt.scale_by_sigma0 && sigma0 > 0 ? sigma0 : 1.0;
  const double var = out.sigma0 * out.sigma0;
  const std::string datum = DatumDescription(block_in, options);
  if (datum.empty()) {
    out.message = "no datum (neither GCPs nor GPS priors): precision is not defined";
    return out;
  }
  progress.Report(0.0, "covariance");
  Block block = block_in;  // the builder needs mutable storage; values are not changed
  // Nothing below depends on where the block's arrays lie in memory: the covariance takes its
  // parameter order explicitly (eliminated, kept) and sums in the problem's residual order.
  internal::ProblemBuilder builder(block, options);
  ceres::Problem& problem = builder.problem();

  // Sums, block lists and the orientation of off-diagonal covariance blocks follow this fixed
  // order (sensors, cameras, mounting, GPS biases and drifts), never the address order: where
  // the allocator put the block's arrays depends on the run's history, and Ceres lifts a
  // block (a, b) of a manifold parameter (the sensors' SubsetManifold) to the ambient space
  // with products that are not bitwise symmetric to those of (b, a).
  std::map<const double*, int> rank;
  std::vector<double*> in_rank_order;  // the blocks of `rank`, each once, by rank
  const auto add_rank = [&](double* x) {
    if (rank.emplace(x, int(rank.size())).second) in_rank_order.push_back(x);
  };
  for (Sensor& s : block.sensors) add_rank(s.params.data());
  for (Camera& cam : block.cameras) {
    add_rank(cam.C.data());
    add_rank(cam.angle_axis.data());
  }
  add_rank(block.mounting.lever_arm_gps_ins.data());
  add_rank(block.mounting.boresight_deg.data());
  for (Eigen::Vector3d& b : block.gps_bias) add_rank(b.data());
  for (Eigen::Vector3d& d : block.gps_drift) add_rank(d.data());
  const auto by_rank = [&rank](const double* a, const double* b) {
    return rank.at(a) < rank.at(b);
  };

  // Check points: parameters of every observing camera (and its sensor).
  struct CpInfo {
    int point;
    std::vector<int> obs;
    std::vector<const double*> params;  // distinct, in order
  };
  std::vector<CpInfo> cps;
  if (popt.check_points) {
    const auto by_point = block.ObservationsByPoint();
    for (size_t p = 0; p < block.points.size(); ++p) {
      const Point& pt = block.points[p];
      if (pt.kind != PointKind::kCheck || !pt.active) continue;
      CpInfo info{int(p), {}, {}};
      std::set<const double*> have;
      for (int o : by_point[p]) {
        const Observation& ob = block.observations[o];
        if (!ob.active || !builder.camera_in_problem(ob.camera)) continue;
        info.obs.push_back(o);
        const Camera& cam = block.cameras[ob.camera];
        for (const double* q : {static_cast<const double*>(block.sensors[cam.sensor].params.data()),
                                cam.C.data(), cam.angle_axis.data()})
          if (problem.HasParameterBlock(q) && !problem.IsParameterBlockConstant(q) &&
              have.insert(q).second)
            info.params.push_back(q);
      }
      if (info.obs.size() < 2) continue;
      cps.push_back(std::move(info));
    }
  }
  // The mean error needs the covariance between the parameters of different check points too
  // (every pair of blocks behind any CP): n^2 / 2 small blocks, bounded.
  constexpr size_t kMaxMeanBlocks = 600;
  std::vector<const double*> cp_blocks;
  {
    std::set<const double*, decltype(by_rank)> all(by_rank);
    for (const CpInfo& info : cps) all.insert(info.params.begin(), info.params.end());
    cp_blocks.assign(all.begin(), all.end());
  }
  const bool mean_wanted = cps.size() >= 2 && cp_blocks.size() <= kMaxMeanBlocks;

  // The points are eliminated; everything else is kept, in the fixed order above and then in
  // the problem's order (DEM offsets and whatever has no rank).
  std::vector<double*> eliminated, kept;
  std::set<const double*> is_point;
  for (size_t p = 0; p < block.points.size(); ++p) {
    double* x = block.points[p].X.data();
    if (builder.point_in_problem(int(p)) && problem.HasParameterBlock(x) &&
        !problem.IsParameterBlockConstant(x) && is_point.insert(x).second)
      eliminated.push_back(x);
  }
  {
    std::set<const double*> have;
    for (double* x : in_rank_order)
      if (problem.HasParameterBlock(x) && !problem.IsParameterBlockConstant(x) &&
          have.insert(x).second)
        kept.push_back(x);
    std::vector<double*> all;
    problem.GetParameterBlocks(&all);
    for (double* x : all)
      if (!problem.IsParameterBlockConstant(x) && !is_point.count(x) && have.insert(x).second)
        kept.push_back(x);
  }
  internal::SchurCovariance covariance;
  std::string why;
  if (!covariance.Compute(problem, eliminated, kept, options.num_threads, &why)) {
    out.message = "covariance computation failed (" + why + ": the datum " + datum +
                  " does not fix all parameters)";
    LogWarning("precision: " + out.message);
    return out;
  }
  progress.Report(0.7, "covariance blocks");

  auto get = [&](const double* a, const double* b, int na, int nb) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(na, nb);
    const bool a_const = problem.IsParameterBlockConstant(a);
    const bool b_const = problem.IsParameterBlockConstant(b);
    if (a_const || b_const) return Eigen::MatrixXd(Eigen::MatrixXd::Zero(na, nb));
    if (!covariance.GetCovarianceBlock(a, b, m.data()))
      return Eigen::MatrixXd(Eigen::MatrixXd::Zero(na, nb));
    return Eigen::MatrixXd(m * var);
  };
  auto size_of = [&](const double* a) { return problem.ParameterBlockSize(a); };

  out.cameras.resize(block.cameras.size());
  if (popt.cameras)
    for (size_t c = 0; c < block.cameras.size(); ++c) {
      if (!builder.camera_in_problem(int(c)) || block.cameras[c].fixed) continue;
      const Camera& cam = block.cameras[c];
      CameraPrecision cp;
      cp.cov_C = get(cam.C.data(), cam.C.data(), 3, 3);
      cp.cov_rotation = get(cam.angle_axis.data(), cam.angle_axis.data(), 3, 3);
      cp.sigma_C = SqrtDiag(cp.cov_C);
      cp.sigma_rotation_deg = SqrtDiag(cp.cov_rotation) * kRadToDeg;
      out.cameras[c] = cp;
    }
  if (options.estimate_lever_arm && builder.lever_arm_used())
    out.sigma_lever_arm_m = SqrtDiag(get(block.mounting.lever_arm_gps_ins.data(),
                                         block.mounting.lever_arm_gps_ins.data(), 3, 3));
  if (options.estimate_boresight && builder.boresight_used())
    out.sigma_boresight_deg = SqrtDiag(
        get(block.mounting.boresight_deg.data(), block.mounting.boresight_deg.data(), 3, 3));
  for (double* b : builder.estimated_bias_blocks())
    out.sigma_gps_bias_m.push_back(SqrtDiag(get(b, b, 3, 3)));

  // Check points: X = f(observations, theta). Linearised at the triangulated X:
  //   H = sum J_X^T J_X,  A = -H^-1 sum J_X^T J_theta,  Sigma_X = H^-1 + A Sigma_theta A^T.
  // Two check points correlate through the parameters they share: Cov(X_i, X_j) =
  // A_i Sigma_theta_ij A_j^T (their image measurements are independent).
  auto cov_between = [&](const double* a, const double* b) {
    return by_rank(b, a) ? Eigen::MatrixXd(get(b, a, size_of(b), size_of(a)).transpose())
                         : get(a, b, size_of(a), size_of(b));
  };
  // The mean error is (1/n) sum_i X_i, so its propagation matrix is the sum of the points' A_i
  // per parameter block: Var(mean) = (sum_i H_i^-1 + sum_ab Abar_a Sigma_ab Abar_b^T) / n^2.
  // per block: sum_i A_i's columns, 3 x size
  std::map<const double*, Eigen::MatrixXd, decltype(by_rank)> a_sum(by_rank);
  Eigen::Matrix3d own_sum = Eigen::Matrix3d::Zero();  // sum_i H_i^-1
  for (const CpInfo& info : cps) {
    const Point& pt = block.points[info.point];
    std::map<const double*, int> offset;
    int n_theta = 0;
    for (const double* q : info.params) {
      offset[q] = n_theta;
      n_theta += size_of(q);
    }
    Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, n_theta);  // sum J_X^T J_theta
    bool ok = true;
    for (int o : info.obs) {
      const Observation& ob = block.observations[o];
      const Camera& cam = block.cameras[ob.camera];
      const Sensor& s = block.sensors[cam.sensor];
      std::unique_ptr<ceres::CostFunction> cost(
          CreateReprojectionCost(ob.pixel, ob.sigma_px, s.intrinsics.skew));
      const double* params[4] = {s.params.data(), cam.C.data(), cam.angle_axis.data(), pt.X.data()};
      double r[2];
      Eigen::Matrix<double, 2, kIntrinsicsParams, Eigen::RowMajor> Jk;
      Eigen::Matrix<double, 2, 3, Eigen::RowMajor> JC, Ja, JX;
      double* jac[4] = {Jk.data(), JC.data(), Ja.data(), JX.data()};
      if (!cost->Evaluate(params, r, jac)) {
        ok = false;
        break;
      }
      H += JX.transpose() * JX;
      auto add = [&](const double* q, const Eigen::MatrixXd& J) {
        auto it = offset.find(q);
        if (it != offset.end()) B.middleCols(it->second, J.cols()) += JX.transpose() * J;
      };
      add(s.params.data(), Jk);
      add(cam.C.data(), JC);
      add(cam.angle_axis.data(), Ja);
    }
    if (!ok) continue;
    Eigen::MatrixXd S(n_theta, n_theta);  // Sigma_theta (already scaled by var)
    for (size_t i = 0; i < info.params.size(); ++i)
      for (size_t j = i; j < info.params.size(); ++j) {
        const double* a = info.params[i];
        const double* b = info.params[j];
        const Eigen::MatrixXd blk = cov_between(a, b);
        S.block(offset[a], offset[b], size_of(a), size_of(b)) = blk;
        S.block(offset[b], offset[a], size_of(b), size_of(a)) = blk.transpose();
      }
    const Eigen::Matrix3d Hinv = H.inverse();
    const Eigen::MatrixXd A = -Hinv * B;
    PointPrecision pp;
    pp.point = info.point;
    // The CP's own image measurements are not in the adjustment, so the variance factor of the
    // adjustment says nothing about them: their part uses the stated sigma_px (a priori); the
    // propagated camera part carries the a-posteriori scaling (already in S).
    pp.cov = Hinv + A * S * A.transpose();
    pp.sigma = SqrtDiag(pp.cov);
    pp.ellipsoid = ErrorEllipsoid(pp.cov);
    out.check_points.push_back(pp);
    if (mean_wanted) {
      own_sum += Hinv;
      for (const auto& [q, o] : offset) {
        a_sum.try_emplace(q, Eigen::MatrixXd::Zero(3, size_of(q))).first->second +=
            A.middleCols(o, size_of(q));
      }
    }
  }
  if (mean_wanted && out.check_points.size() >= 2) {
    Eigen::Matrix3d sum = own_sum;
    for (const auto& [a, Aa] : a_sum)
      for (const auto& [b, Ab] : a_sum) sum += Aa * cov_between(a, b) * Ab.transpose();
    const double n = double(out.check_points.size());
    out.cov_check_point_mean = sum / (n * n);
  }
  out.available = true;
  out.message = "datum: " + datum;
  progress.Report(1.0, "covariance done");
  return out;
}

}  // namespace aerotri::adjust
