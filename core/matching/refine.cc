#include "core/matching/refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

namespace aerotri::matching {
namespace {

// Pose block: [angle-axis(3) of R_cam_from_world, C(3)].
struct ReprojectionCost {
  ReprojectionCost(const Eigen::Matrix3d& K, const Eigen::Vector2d& obs, double sigma)
      : K_(K), obs_(obs), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* pose, const T* X, T* r) const {
    const T d[3] = {X[0] - pose[3], X[1] - pose[4], X[2] - pose[5]};
    T c[3];
    ceres::AngleAxisRotatePoint(pose, d, c);
    if (c[2] <= T(1e-6)) {  // behind the camera: no information (STYLE E.21)
      r[0] = r[1] = T(0);
      return true;
    }
    const T u = (T(K_(0, 0)) * c[0] + T(K_(0, 1)) * c[1]) / c[2] + T(K_(0, 2));
    const T v = T(K_(1, 1)) * c[1] / c[2] + T(K_(1, 2));
    r[0] = (u - T(obs_.x())) * T(inv_sigma_);
    r[1] = (v - T(obs_.y())) * T(inv_sigma_);
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Matrix3d& K, const Eigen::Vector2d& obs,
                                     double sigma) {
    return new ceres::AutoDiffCostFunction<ReprojectionCost, 2, 6, 3>(
        new ReprojectionCost(K, obs, sigma));
  }
  Eigen::Matrix3d K_;
  Eigen::Vector2d obs_;
  double inv_sigma_;
};

struct PosePriorCost {
  PosePriorCost(const Pose& measured, double sigma_pos, double sigma_rot_rad)
      : C0_(measured.C), inv_pos_(1.0 / sigma_pos), inv_rot_(1.0 / sigma_rot_rad) {
    const Eigen::Matrix3d Rt = measured.R_cam_from_world.transpose();
    ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(Rt.data()), aa0_inv_);
  }
  template <typename T>
  bool operator()(const T* pose, T* r) const {
    // Rotation residual: angle-axis of R * R0^T via quaternion composition.
    T q[4], q0[4], qd[4];
    ceres::AngleAxisToQuaternion(pose, q);
    const T a0[3] = {T(aa0_inv_[0]), T(aa0_inv_[1]), T(aa0_inv_[2])};
    ceres::AngleAxisToQuaternion(a0, q0);
    ceres::QuaternionProduct(q, q0, qd);
    T aa[3];
    ceres::QuaternionToAngleAxis(qd, aa);
    for (int i = 0; i < 3; ++i) {
      r[i] = aa[i] * T(inv_rot_);
      r[3 + i] = (pose[3 + i] - T(C0_[i])) * T(inv_pos_);
    }
    return true;
  }
  static ceres::CostFunction* Create(const Pose& measured, double sigma_pos, double sigma_rot) {
    return new ceres::AutoDiffCostFunction<PosePriorCost, 6, 6>(
        new PosePriorCost(measured, sigma_pos, sigma_rot));
  }
  Eigen::Vector3d C0_;
  double aa0_inv_[3];
  double inv_pos_, inv_rot_;
};

// (z - h(x, y)) / sigma with h from the scene model; the height gradient by central
// differences (the scene is a black box: plane, TIN, raster).
class SceneCost final : public ceres::SizedCostFunction<1, 3> {
 public:
  SceneCost(const SceneModel& scene, double sigma) : scene_(scene), inv_sigma_(1.0 / sigma) {}
  bool Evaluate(double const* const* params, double* r, double** J) const override {
    const double* X = params[0];
    const auto h = scene_.Height(X[0], X[1]);
    if (!h) {  // off the DEM: no constraint
      r[0] = 0;
      if (J && J[0]) J[0][0] = J[0][1] = J[0][2] = 0;
      return true;
    }
    r[0] = (X[2] - *h) * inv_sigma_;
    if (J && J[0]) {
      constexpr double kStep = 0.5;  // metres
      const auto hx0 = scene_.Height(X[0] - kStep, X[1]), hx1 = scene_.Height(X[0] + kStep, X[1]);
      const auto hy0 = scene_.Height(X[0], X[1] - kStep), hy1 = scene_.Height(X[0], X[1] + kStep);
      J[0][0] = hx0 && hx1 ? -(*hx1 - *hx0) / (2 * kStep) * inv_sigma_ : 0;
      J[0][1] = hy0 && hy1 ? -(*hy1 - *hy0) / (2 * kStep) * inv_sigma_ : 0;
      J[0][2] = inv_sigma_;
    }
    return true;
  }

 private:
  const SceneModel& scene_;
  double inv_sigma_;
};

// Reprojection through a rigid correction of a camera group. Block [aa(3), t(3)] moves the
// world about the centre c: camera k gets C' = R_d (C - c) + c + t and R' = R R_d^T, so
// x = K R R_d^T (X - C') = K R (R_d^T (X - c - t) - (C - c)).
struct GroupReprojectionCost {
  GroupReprojectionCost(const Eigen::Matrix3d& K, const Pose& pose, const Eigen::Vector3d& c,
                        const Eigen::Vector2d& obs, const Eigen::Vector3d& X, double sigma)
      : K_(K),
        R_(pose.R_cam_from_world),
        Cc_(pose.C - c),
        c_(c),
        X_(X),
        obs_(obs),
        inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* d, T* r) const {
    const T q[3] = {T(X_[0] - c_[0]) - d[3], T(X_[1] - c_[1]) - d[4], T(X_[2] - c_[2]) - d[5]};
    const T minus[3] = {-d[0], -d[1], -d[2]};  // R_d^T
    T p[3];
    ceres::AngleAxisRotatePoint(minus, q, p);
    T v[3];
    for (int i = 0; i < 3; ++i) v[i] = p[i] - T(Cc_[i]);
    T c[3];
    for (int i = 0; i < 3; ++i) c[i] = T(R_(i, 0)) * v[0] + T(R_(i, 1)) * v[1] + T(R_(i, 2)) * v[2];
    if (c[2] <= T(1e-6)) {
      r[0] = r[1] = T(0);
      return true;
    }
    const T u = (T(K_(0, 0)) * c[0] + T(K_(0, 1)) * c[1]) / c[2] + T(K_(0, 2));
    const T w = T(K_(1, 1)) * c[1] / c[2] + T(K_(1, 2));
    r[0] = (u - T(obs_.x())) * T(inv_sigma_);
    r[1] = (w - T(obs_.y())) * T(inv_sigma_);
    return true;
  }
  Eigen::Matrix3d K_, R_;
  Eigen::Vector3d Cc_, c_, X_;
  Eigen::Vector2d obs_;
  double inv_sigma_;
};

// The pose prior on a group correction: the correction itself is the deviation from the
// measured poses.
struct CorrectionPriorCost {
  CorrectionPriorCost(double sigma_pos, double sigma_rot_rad)
      : inv_pos_(1.0 / sigma_pos), inv_rot_(1.0 / sigma_rot_rad) {}
  template <typename T>
  bool operator()(const T* d, T* r) const {
    for (int i = 0; i < 3; ++i) {
      r[i] = d[i] * T(inv_rot_);
      r[3 + i] = d[3 + i] * T(inv_pos_);
    }
    return true;
  }
  double inv_pos_, inv_rot_;
};

}  // namespace

GroupRefinementResult RefineGroupPoses(const std::vector<GroupMember>& members,
                                       const PairRefinementOptions& o) {
  GroupRefinementResult result;
  for (const auto& m : members) result.poses.push_back(m.pose);
  size_t n = 0;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& m : members) {
    if (m.x.size() != m.X.size()) return result;
    n += m.x.size();
    c += m.pose.C;
  }
  if (n < 3 || members.empty()) return result;
  c /= static_cast<double>(members.size());
  double d[6] = {0, 0, 0, 0, 0, 0};
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(
      new ceres::AutoDiffCostFunction<CorrectionPriorCost, 6, 6>(
          new CorrectionPriorCost(o.position_sigma_m, o.rotation_sigma_deg * M_PI / 180.0)),
      nullptr, d);
  for (const auto& m : members)
    for (size_t k = 0; k < m.x.size(); ++k)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<GroupReprojectionCost, 2, 6>(
              new GroupReprojectionCost(m.K, m.pose, c, m.x[k], m.X[k], o.reprojection_sigma_px)),
          huber.get(), d);
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  if (!result.ok) return result;
  const Eigen::Vector3d aa(d[0], d[1], d[2]), t(d[3], d[4], d[5]);
  const double angle = aa.norm();
  const Eigen::Matrix3d Rd = angle > 0 ? Eigen::AngleAxisd(angle, aa / angle).toRotationMatrix()
                                       : Eigen::Matrix3d::Identity();
  for (size_t k = 0; k < members.size(); ++k) {
    const Pose& p = members[k].pose;
    result.poses[k].C = Rd * (p.C - c) + c + t;
    result.poses[k].R_cam_from_world = p.R_cam_from_world * Rd.transpose();
  }
  return result;
}

PairRefinementResult RefinePairPoses(const Eigen::Matrix3d& K1, const Pose& pose1,
                                     const Eigen::Matrix3d& K2, const Pose& pose2,
                                     const std::vector<Eigen::Vector2d>& x1,
                                     const std::vector<Eigen::Vector2d>& x2,
                                     const std::vector<Eigen::Vector3d>& X0,
                                     const SceneModel& scene, const PairRefinementOptions& o) {
  PairRefinementResult result;
  result.pose1 = pose1;
  result.pose2 = pose2;
  if (x1.size() < 3 || x1.size() != x2.size() || x1.size() != X0.size()) return result;
  double p1[6], p2[6];
  const Eigen::Vector3d a1 = pose1.AngleAxis(), a2 = pose2.AngleAxis();
  for (int i = 0; i < 3; ++i) {
    p1[i] = a1[i];
    p2[i] = a2[i];
    p1[3 + i] = pose1.C[i];
    p2[3 + i] = pose2.C[i];
  }
  std::vector<Eigen::Vector3d> X = X0;
  // One shared loss for all reprojection residuals (STYLE E.25), owned here.
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  const double rot_sigma = o.rotation_sigma_deg * M_PI / 180.0;
  problem.AddResidualBlock(PosePriorCost::Create(pose1, o.position_sigma_m, rot_sigma), nullptr,
                           p1);
  problem.AddResidualBlock(PosePriorCost::Create(pose2, o.position_sigma_m, rot_sigma), nullptr,
                           p2);
  for (size_t k = 0; k < X.size(); ++k) {
    problem.AddResidualBlock(ReprojectionCost::Create(K1, x1[k], o.reprojection_sigma_px),
                             huber.get(), p1, X[k].data());
    problem.AddResidualBlock(ReprojectionCost::Create(K2, x2[k], o.reprojection_sigma_px),
                             huber.get(), p2, X[k].data());
    problem.AddResidualBlock(new SceneCost(scene, o.scene_sigma_m), nullptr, X[k].data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_SCHUR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;  // pairs run in parallel already
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  if (result.ok) {
    result.pose1 = Pose::FromAngleAxis(Eigen::Vector3d(p1[3], p1[4], p1[5]),
                                       Eigen::Vector3d(p1[0], p1[1], p1[2]));
    result.pose2 = Pose::FromAngleAxis(Eigen::Vector3d(p2[3], p2[4], p2[5]),
                                       Eigen::Vector3d(p2[0], p2[1], p2[2]));
  }
  return result;
}

PairRefinementResult RefineSinglePose(const Eigen::Matrix3d& K, const Pose& measured,
                                      const std::vector<Eigen::Vector2d>& x,
                                      const std::vector<Eigen::Vector3d>& X,
                                      const PairRefinementOptions& o) {
  PairRefinementResult result;
  result.pose1 = measured;
  if (x.size() < 3 || x.size() != X.size()) return result;
  double p[6];
  const Eigen::Vector3d a = measured.AngleAxis();
  for (int i = 0; i < 3; ++i) {
    p[i] = a[i];
    p[3 + i] = measured.C[i];
  }
  std::vector<Eigen::Vector3d> pts = X;  // constant blocks, but Ceres needs mutable storage
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(
      PosePriorCost::Create(measured, o.position_sigma_m, o.rotation_sigma_deg * M_PI / 180.0),
      nullptr, p);
  for (size_t k = 0; k < pts.size(); ++k) {
    problem.AddResidualBlock(ReprojectionCost::Create(K, x[k], o.reprojection_sigma_px),
                             huber.get(), p, pts[k].data());
    problem.SetParameterBlockConstant(pts[k].data());
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  if (result.ok)
    result.pose1 =
        Pose::FromAngleAxis(Eigen::Vector3d(p[3], p[4], p[5]), Eigen::Vector3d(p[0], p[1], p[2]));
  return result;
}

}  // namespace aerotri::matching
