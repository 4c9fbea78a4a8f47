#include "core/matching/refine.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>
#include <memory>

#include "core/adjust/cost_functions.h"
#include "core/adjust/scene.h"
#include "core/camera/intrinsics.h"

namespace aerotri::matching {
namespace {

// One camera in core/adjust's parameter layout: the intrinsics block [f, cx, cy, k1, k2, k3,
// p1, p2] holds the pinhole K with zero distortion (the matchers observe undistorted pixels,
// so distorting again would be wrong) and is held constant; the pose is C(3) and the
// angle-axis(3) of R_cam_from_world. adjust's model has one focal length, as
// CalibrationMatrix (K(0,0) = K(1,1)); the skew K(0,1) is a constant of the cost.
struct CameraBlocks {
  CameraBlocks(const Eigen::Matrix3d& K, const Pose& pose)
      : skew(K(0, 1)), C(pose.C), aa(pose.AngleAxis()) {
    intrinsics.fill(0.0);
    intrinsics[kF] = K(0, 0);
    intrinsics[kCx] = K(0, 2);
    intrinsics[kCy] = K(1, 2);
  }
  Pose ToPose() const { return Pose::FromAngleAxis(C, aa); }

  std::array<double, kIntrinsicsParams> intrinsics;
  double skew;
  Eigen::Vector3d C, aa;
};

void AddReprojection(ceres::Problem& problem, CameraBlocks& cam, const Eigen::Vector2d& x,
                     double* X, double sigma_px, ceres::LossFunction* loss) {
  problem.AddResidualBlock(adjust::CreateReprojectionCost(x, sigma_px, cam.skew), loss,
                           cam.intrinsics.data(), cam.C.data(), cam.aa.data(), X);
  problem.SetParameterBlockConstant(cam.intrinsics.data());
}

// The pose prior: the measured centre and rotation, isotropic sigmas.
void AddPosePrior(ceres::Problem& problem, CameraBlocks& cam, const Pose& measured,
                  const PairRefinementOptions& o) {
  problem.AddResidualBlock(
      adjust::CreateDeviationPrior(measured.C, Eigen::Vector3d::Constant(o.position_sigma_m)),
      nullptr, cam.C.data());
  problem.AddResidualBlock(
      adjust::CreateRotationPrior(measured.R_cam_from_world,
                                  Eigen::Vector3d::Constant(o.rotation_sigma_deg)),
      nullptr, cam.aa.data());
}

// The matcher's scene model as adjust's scene surface. The model only tells heights, so the
// distance is the one to the tangent plane of z = h(x, y) at (x, y):
//   d = (z - h) / sqrt(1 + |grad h|^2),  gradient (-h_x, -h_y, 1) / sqrt(1 + |grad h|^2),
// exact to first order near the surface and with the unit gradient SceneSurface promises (the
// second-order term of d's derivative, from the curvature of h, is dropped). grad h by central
// differences: the model is a black box (plane, TIN, raster). Outside the model the distance is
// NaN, so adjust's scene cost rejects the step; points get the term only if they start on it.
class SceneModelSurface final : public adjust::SceneSurface {
 public:
  explicit SceneModelSurface(const SceneModel& scene) : scene_(scene) {}
  double SignedDistance(const Eigen::Vector3d& X, Eigen::Vector3d* gradient) const override {
    const auto h = scene_.Height(X.x(), X.y());
    if (!h) return std::numeric_limits<double>::quiet_NaN();
    constexpr double kStep = 0.5;  // metres
    const auto hx0 = scene_.Height(X.x() - kStep, X.y()), hx1 = scene_.Height(X.x() + kStep, X.y());
    const auto hy0 = scene_.Height(X.x(), X.y() - kStep), hy1 = scene_.Height(X.x(), X.y() + kStep);
    const double gx = hx0 && hx1 ? (*hx1 - *hx0) / (2 * kStep) : 0.0;
    const double gy = hy0 && hy1 ? (*hy1 - *hy0) / (2 * kStep) : 0.0;
    const Eigen::Vector3d n(-gx, -gy, 1.0);
    const double norm = n.norm();
    if (gradient) *gradient = n / norm;
    return (X.z() - *h) / norm;
  }

 private:
  const SceneModel& scene_;
};

// Reprojection through a rigid correction of a camera group. Blocks d_rot(3) (angle-axis of
// R_d) and t(3) move the world about the centre c: camera k gets C' = R_d (C - c) + c + t and
// R' = R R_d^T, so x = K R R_d^T (X - C') = K R (R_d^T (X - c - t) - (C - c)).
// Kept local because core/adjust has no rigid-group term: its camera-group cost
// (CreateRelativePoseCost) ties the members' separate pose blocks softly, while here the whole
// group moves by one rigid correction, which also moves members without observations.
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
  bool operator()(const T* d_rot, const T* t, T* r) const {
    const T q[3] = {T(X_[0] - c_[0]) - t[0], T(X_[1] - c_[1]) - t[1], T(X_[2] - c_[2]) - t[2]};
    const T minus[3] = {-d_rot[0], -d_rot[1], -d_rot[2]};  // R_d^T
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

// One small refinement problem, solved quietly on one thread (pairs and images already run in
// parallel): DENSE_QR for pose-only problems, DENSE_SCHUR when points are free.
ceres::Solver::Summary SolveSmall(ceres::Problem& problem, ceres::LinearSolverType solver,
                                  int max_iterations) {
  ceres::Solver::Options so;
  so.linear_solver_type = solver;
  so.max_num_iterations = max_iterations;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  return summary;
}

}  // namespace

// The correction's prior is adjust's deviation prior on each of its two blocks (zero
// correction = the measured poses).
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
  Eigen::Vector3d d_rot = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(
      adjust::CreateDeviationPrior(Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Constant(o.rotation_sigma_deg * M_PI / 180.0)),
      nullptr, d_rot.data());
  problem.AddResidualBlock(
      adjust::CreateDeviationPrior(Eigen::Vector3d::Zero(),
                                   Eigen::Vector3d::Constant(o.position_sigma_m)),
      nullptr, t.data());
  for (const auto& m : members)
    for (size_t k = 0; k < m.x.size(); ++k)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<GroupReprojectionCost, 2, 3, 3>(
              new GroupReprojectionCost(m.K, m.pose, c, m.x[k], m.X[k], o.reprojection_sigma_px)),
          huber.get(), d_rot.data(), t.data());
  const ceres::Solver::Summary summary = SolveSmall(problem, ceres::DENSE_QR, o.max_iterations);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  if (!result.ok) return result;
  const double angle = d_rot.norm();
  const Eigen::Matrix3d Rd = angle > 0 ? Eigen::AngleAxisd(angle, d_rot / angle).toRotationMatrix()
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
  CameraBlocks cam1(K1, pose1), cam2(K2, pose2);
  std::vector<Eigen::Vector3d> X = X0;
  const SceneModelSurface surface(scene);
  // One shared loss for all reprojection residuals (STYLE E.25), owned here.
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  AddPosePrior(problem, cam1, pose1, o);
  AddPosePrior(problem, cam2, pose2, o);
  for (size_t k = 0; k < X.size(); ++k) {
    AddReprojection(problem, cam1, x1[k], X[k].data(), o.reprojection_sigma_px, huber.get());
    AddReprojection(problem, cam2, x2[k], X[k].data(), o.reprojection_sigma_px, huber.get());
    // A point starting off the scene model has no scene constraint (its distance is undefined).
    if (std::isfinite(surface.SignedDistance(X[k], nullptr)))
      problem.AddResidualBlock(adjust::CreateSceneCost(&surface, o.scene_sigma_m), nullptr,
                               X[k].data());
  }
  const ceres::Solver::Summary summary = SolveSmall(problem, ceres::DENSE_SCHUR, o.max_iterations);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  if (result.ok) {
    result.pose1 = cam1.ToPose();
    result.pose2 = cam2.ToPose();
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
  CameraBlocks cam(K, measured);
  std::vector<Eigen::Vector3d> pts = X;  // constant blocks, but Ceres needs mutable storage
  const auto huber = std::make_unique<ceres::HuberLoss>(o.huber_px);
  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  AddPosePrior(problem, cam, measured, o);
  for (size_t k = 0; k < pts.size(); ++k) {
    AddReprojection(problem, cam, x[k], pts[k].data(), o.reprojection_sigma_px, huber.get());
    problem.SetParameterBlockConstant(pts[k].data());
  }
  const ceres::Solver::Summary summary = SolveSmall(problem, ceres::DENSE_QR, o.max_iterations);
  result.ok = summary.IsSolutionUsable();
  result.iterations = static_cast<int>(summary.iterations.size());
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  if (result.ok) result.pose1 = cam.ToPose();
  return result;
}

}  // namespace aerotri::matching
