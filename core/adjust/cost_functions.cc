// All autodiff cost functors of the bundle adjustment live in this one file: Ceres template
// instantiation is slow to compile, so it happens once here.

#include "core/adjust/cost_functions.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <cmath>

#include "core/camera/intrinsics.h"

namespace aerotri::adjust {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

template <typename T>
Mat3<T> RotationFromAngleAxis(const T* aa) {
  Mat3<T> R;
  ceres::AngleAxisToRotationMatrix(aa, ceres::ColumnMajorAdapter3x3(R.data()));
  return R;
}

template <typename T>
void AngleAxisFromRotation(const Mat3<T>& R, T* aa) {
  ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()), aa);
}

// R_cam_from_ins = R(boresight_deg) * R_nominal (core/camera/mounting.h).
template <typename T>
Mat3<T> CamFromIns(const T* boresight_deg, const Eigen::Matrix3d& R_nominal) {
  const T bs[3] = {boresight_deg[0] * kDegToRad, boresight_deg[1] * kDegToRad,
                   boresight_deg[2] * kDegToRad};
  return RotationFromAngleAxis(bs) * R_nominal.cast<T>();
}

// residual[i] = (rotation vector of dR)[i] * inv_sigma_rad[i]: the attitude priors' residual.
template <typename T>
void WhitenedRotationVector(const Mat3<T>& dR, const Eigen::Vector3d& inv_sigma_rad, T* residual) {
  T d[3];
  AngleAxisFromRotation(dR, d);
  for (int i = 0; i < 3; ++i) residual[i] = d[i] * inv_sigma_rad[i];
}

struct ReprojectionFunctor {
  ReprojectionFunctor(const Eigen::Vector2d& pixel, double sigma, double skew)
      : pixel_(pixel), inv_sigma_(1.0 / sigma), skew_(skew) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* C, const T* aa, const T* X, T* residual) const {
    const T d[3] = {X[0] - C[0], X[1] - C[1], X[2] - C[2]};
    T x_cam[3];
    ceres::AngleAxisRotatePoint(aa, d, x_cam);
    if (!(x_cam[2] > T(0))) {
      residual[0] = residual[1] = T(0);
      return true;
    }
    const T xn = x_cam[0] / x_cam[2], yn = x_cam[1] / x_cam[2];
    T u, v;
    NormalizedToPixel(intrinsics, skew_, xn, yn, &u, &v);
    residual[0] = (u - pixel_.x()) * inv_sigma_;
    residual[1] = (v - pixel_.y()) * inv_sigma_;
    return true;
  }

  Eigen::Vector2d pixel_;
  double inv_sigma_, skew_;
};

struct GpsFunctor {
  GpsFunctor(const Eigen::Vector3d& antenna, const Eigen::Vector3d& sigma,
             const Eigen::Vector3d& lever_arm_ins_cam, const Eigen::Matrix3d& R_nominal, double dt)
      : antenna_(antenna),
        inv_sigma_(sigma.cwiseInverse()),
        lever_ins_cam_(lever_arm_ins_cam),
        R_nominal_(R_nominal),
        dt_(dt) {}

  template <typename T>
  bool operator()(const T* C, const T* aa, const T* lever_gps_ins, const T* boresight_deg,
                  const T* bias, const T* drift, T* residual) const {
    // Offset antenna - camera centre in the INS frame, then INS -> camera -> world.
    Eigen::Matrix<T, 3, 1> v;
    for (int i = 0; i < 3; ++i) v[i] = lever_gps_ins[i] - T(lever_ins_cam_[i]);
    const Eigen::Matrix<T, 3, 1> in_cam = CamFromIns(boresight_deg, R_nominal_) * v;
    const T minus_aa[3] = {-aa[0], -aa[1], -aa[2]};
    T in_world[3];
    ceres::AngleAxisRotatePoint(minus_aa, in_cam.data(), in_world);
    for (int i = 0; i < 3; ++i) {
      const T predicted = C[i] + in_world[i] + bias[i] + drift[i] * dt_;
      residual[i] = (predicted - antenna_[i]) * inv_sigma_[i];
    }
    return true;
  }

  Eigen::Vector3d antenna_, inv_sigma_, lever_ins_cam_;
  Eigen::Matrix3d R_nominal_;
  double dt_;
};

struct InsFunctor {
  InsFunctor(const Eigen::Matrix3d& R_world_from_ins, const Eigen::Vector3d& sigma_deg,
             const Eigen::Matrix3d& R_nominal)
      : R_meas_T_(R_world_from_ins.transpose()),
        inv_sigma_((sigma_deg * kDegToRad).cwiseInverse()),
        R_nominal_(R_nominal) {}

  template <typename T>
  bool operator()(const T* aa, const T* boresight_deg, T* residual) const {
    const Mat3<T> R_cam_from_world = RotationFromAngleAxis(aa);
    const Mat3<T> R_pred = R_cam_from_world.transpose() * CamFromIns(boresight_deg, R_nominal_);
    const Mat3<T> dR = R_meas_T_.cast<T>() * R_pred;
    WhitenedRotationVector(dR, inv_sigma_, residual);
    return true;
  }

  Eigen::Matrix3d R_meas_T_;
  Eigen::Vector3d inv_sigma_;
  Eigen::Matrix3d R_nominal_;
};

// The rigid part of a camera group is the INS (virtual INS, for sweep frames) side of the
// mounting: the mechanism fixes how the frames' INS frames lie to each other, the boresight maps
// each of them into its camera. Comparing camera rotations directly would conjugate the known
// relative rotation by the boresight error (0.1 deg over a 50 deg sweep: 0.08 deg, forty times
// a typical group sigma).
// The relative position is compared in the measured INS frame of camera j (a constant), not
// the estimated one. The members' measured centres share the GNSS/INS error, so their world
// difference is exact however far apart they are - a sweep's frames lie up to tens of metres
// apart along track - while the measured frame carries the INS attitude error: rotating the
// difference with the estimated frame (which the images correct) turned 0.03 deg of heading
// error into 16 mm over a 31 m sweep, three times the group sigma (issue 14). What the measured
// frame gets wrong instead is the attitude error times the body-fixed offset of a rig's heads
// (0.15 mm for 0.3 m at 0.03 deg).
struct RelativePoseFunctor {
  RelativePoseFunctor(const Eigen::Matrix3d& R_ij, const Eigen::Vector3d& t_ij,
                      const Eigen::Matrix3d& W_j, const Eigen::Matrix3d& R_nominal, double sigma_m,
                      double sigma_deg)
      : R_ij_T_(R_ij.transpose()),
        t_ij_(t_ij),
        W_j_T_(W_j.transpose()),
        R_nominal_(R_nominal),
        inv_sigma_m_(1.0 / sigma_m),
        inv_sigma_rad_(1.0 / (sigma_deg * kDegToRad)) {}

  template <typename T>
  bool operator()(const T* C_i, const T* aa_i, const T* C_j, const T* aa_j, const T* boresight_deg,
                  T* residual) const {
    const Mat3<T> S = CamFromIns(boresight_deg, R_nominal_);  // cam from INS
    const Mat3<T> Q_i = RotationFromAngleAxis(aa_i), Q_j = RotationFromAngleAxis(aa_j);
    // INS_i from INS_j = W_i^T W_j with W = R_world_from_ins = Q^T S.
    const Mat3<T> E = S.transpose() * Q_i * Q_j.transpose() * S;
    const Mat3<T> dR = E * R_ij_T_.cast<T>();
    T d[3];
    AngleAxisFromRotation(dR, d);
    Eigen::Matrix<T, 3, 1> b;
    for (int k = 0; k < 3; ++k) b[k] = C_i[k] - C_j[k];
    const Eigen::Matrix<T, 3, 1> t = W_j_T_.cast<T>() * b;  // in the measured INS frame j
    for (int k = 0; k < 3; ++k) {
      residual[k] = d[k] * inv_sigma_rad_;
      residual[3 + k] = (t[k] - t_ij_[k]) * inv_sigma_m_;
    }
    return true;
  }

  Eigen::Matrix3d R_ij_T_;
  Eigen::Vector3d t_ij_;
  Eigen::Matrix3d W_j_T_;
  Eigen::Matrix3d R_nominal_;
  double inv_sigma_m_, inv_sigma_rad_;
};

struct RotationPriorFunctor {
  RotationPriorFunctor(const Eigen::Matrix3d& R_measured, const Eigen::Vector3d& sigma_deg)
      : R_meas_T_(R_measured.transpose()), inv_sigma_((sigma_deg * kDegToRad).cwiseInverse()) {}

  template <typename T>
  bool operator()(const T* aa, T* residual) const {
    const Mat3<T> dR = RotationFromAngleAxis(aa) * R_meas_T_.cast<T>();
    WhitenedRotationVector(dR, inv_sigma_, residual);
    return true;
  }

  Eigen::Matrix3d R_meas_T_;
  Eigen::Vector3d inv_sigma_;
};

class DeviationPrior : public ceres::SizedCostFunction<3, 3> {
 public:
  DeviationPrior(const Eigen::Vector3d& prior, const Eigen::Vector3d& sigma)
      : prior_(prior), inv_sigma_(sigma.cwiseInverse()) {}
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    for (int i = 0; i < 3; ++i) residuals[i] = (p[0][i] - prior_[i]) * inv_sigma_[i];
    if (jacobians && jacobians[0]) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) jacobians[0][3 * r + c] = r == c ? inv_sigma_[r] : 0.0;
    }
    return true;
  }

 private:
  Eigen::Vector3d prior_, inv_sigma_;
};

class SceneCost : public ceres::SizedCostFunction<1, 3> {
 public:
  SceneCost(const SceneSurface* surface, double sigma) : surface_(surface), inv_sigma_(1 / sigma) {}
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const Eigen::Vector3d X(p[0][0], p[0][1], p[0][2]);
    Eigen::Vector3d g;
    const double d = surface_->SignedDistance(X, &g);
    if (!std::isfinite(d)) return false;  // outside the DEM: Ceres rejects the step
    residuals[0] = d * inv_sigma_;
    if (jacobians && jacobians[0])
      for (int i = 0; i < 3; ++i) jacobians[0][i] = g[i] * inv_sigma_;
    return true;
  }

 private:
  const SceneSurface* surface_;
  double inv_sigma_;
};

// The offset is the distance the cell's points have in common. For a DEM that is wrong by a
// vertical shift v the normal distance of a point changes by v * n_z, which is v for gentle
// terrain; the cell's offset absorbs the shift either way, so it is modelled along the
// distance itself and reported as a vertical offset.
class SceneOffsetCost : public ceres::SizedCostFunction<1, 3, 1> {
 public:
  SceneOffsetCost(const SceneSurface* surface, double sigma)
      : surface_(surface), inv_sigma_(1 / sigma) {}
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const Eigen::Vector3d X(p[0][0], p[0][1], p[0][2]);
    Eigen::Vector3d g;
    const double d = surface_->SignedDistance(X, &g);
    if (!std::isfinite(d)) return false;  // outside the DEM: Ceres rejects the step
    residuals[0] = (d - p[1][0]) * inv_sigma_;
    if (jacobians && jacobians[0])
      for (int i = 0; i < 3; ++i) jacobians[0][i] = g[i] * inv_sigma_;
    if (jacobians && jacobians[1]) jacobians[1][0] = -inv_sigma_;
    return true;
  }

 private:
  const SceneSurface* surface_;
  double inv_sigma_;
};

class ScalarPrior : public ceres::SizedCostFunction<1, 1> {
 public:
  explicit ScalarPrior(double sigma) : inv_sigma_(1 / sigma) {}
  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    residuals[0] = p[0][0] * inv_sigma_;
    if (jacobians && jacobians[0]) jacobians[0][0] = inv_sigma_;
    return true;
  }

 private:
  double inv_sigma_;
};

}  // namespace

ceres::CostFunction* CreateReprojectionCost(const Eigen::Vector2d& pixel, double sigma_px,
                                            double skew) {
  return new ceres::AutoDiffCostFunction<ReprojectionFunctor, 2, kIntrinsicsParams, 3, 3, 3>(
      new ReprojectionFunctor(pixel, sigma_px, skew));
}

ceres::CostFunction* CreateGpsCost(const Eigen::Vector3d& antenna, const Eigen::Vector3d& sigma,
                                   const Eigen::Vector3d& lever_arm_ins_cam,
                                   const Eigen::Matrix3d& R_cam_from_ins_nominal, double dt) {
  return new ceres::AutoDiffCostFunction<GpsFunctor, 3, 3, 3, 3, 3, 3, 3>(
      new GpsFunctor(antenna, sigma, lever_arm_ins_cam, R_cam_from_ins_nominal, dt));
}

ceres::CostFunction* CreateInsCost(const Eigen::Matrix3d& R_world_from_ins,
                                   const Eigen::Vector3d& sigma_deg,
                                   const Eigen::Matrix3d& R_cam_from_ins_nominal) {
  return new ceres::AutoDiffCostFunction<InsFunctor, 3, 3, 3>(
      new InsFunctor(R_world_from_ins, sigma_deg, R_cam_from_ins_nominal));
}

ceres::CostFunction* CreateRelativePoseCost(const Eigen::Matrix3d& R_ij_measured,
                                            const Eigen::Vector3d& t_ij_measured,
                                            const Eigen::Matrix3d& R_world_from_ins_j_measured,
                                            const Eigen::Matrix3d& R_cam_from_ins_nominal,
                                            double sigma_m, double sigma_deg) {
  return new ceres::AutoDiffCostFunction<RelativePoseFunctor, 6, 3, 3, 3, 3, 3>(
      new RelativePoseFunctor(R_ij_measured, t_ij_measured, R_world_from_ins_j_measured,
                              R_cam_from_ins_nominal, sigma_m, sigma_deg));
}

ceres::CostFunction* CreateRotationPrior(const Eigen::Matrix3d& R_cam_from_world_measured,
                                         const Eigen::Vector3d& sigma_deg) {
  return new ceres::AutoDiffCostFunction<RotationPriorFunctor, 3, 3>(
      new RotationPriorFunctor(R_cam_from_world_measured, sigma_deg));
}

ceres::CostFunction* CreateDeviationPrior(const Eigen::Vector3d& prior,
                                          const Eigen::Vector3d& sigma) {
  return new DeviationPrior(prior, sigma);
}

ceres::CostFunction* CreateSceneCost(const SceneSurface* surface, double sigma_m) {
  return new SceneCost(surface, sigma_m);
}

ceres::CostFunction* CreateSceneOffsetCost(const SceneSurface* surface, double sigma_m) {
  return new SceneOffsetCost(surface, sigma_m);
}

ceres::CostFunction* CreateScalarPrior(double sigma) {
  return new ScalarPrior(sigma);
}

}  // namespace aerotri::adjust
