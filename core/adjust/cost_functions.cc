// All cost functions of the bundle adjustment live in this one file: Ceres template
// instantiation is slow to compile, so it happens once here. The reprojection, evaluated for
// every observation in every iteration, has analytic Jacobians; the others use autodiff.

#include "core/adjust/cost_functions.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/rotation.h>
#include <ceres/sized_cost_function.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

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

// Reprojection with analytic Jacobians. The bundle adjustment spends most of its time here:
// autodiff carries 17-dimensional jets (8 intrinsics + C + rotation + X) through the whole
// projection, about 10x the work of the chain rule below, and Ceres asks for no Jacobian of a
// constant block (fixed intrinsics), which autodiff computes anyway. test_cost_functions checks
// every block against autodiff of NormalizedToPixel (core/camera/intrinsics.h).
//   d = X - C, x = R(aa) d, (xn, yn) = (x0 / x2, x1 / x2), (u, v) = NormalizedToPixel(p, xn, yn)
//   dx/dX = R, dx/dC = -R, dx/daa = -[x]_x J_l(aa) (J_l: left Jacobian of SO(3), since
//   R(aa + e) = Exp(J_l(aa) e) R(aa) to first order).
// R(aa) and J_l(aa) of the cameras, cached per thread. One evaluation of the problem visits
// each camera's angle-axis once per observation (137k times for 21 cameras on the demo), and
// both need a square root and a sine and cosine. The entries are keyed by the angle-axis values
// themselves, so a hit returns exactly what a recomputation would (results stay bit-identical);
// the block's address only picks the slot.
class RotationCache {
 public:
  struct Entry {
    double aa[3] = {NAN, NAN, NAN};
    Eigen::Matrix3d R, Jl;
    bool has_jl = false;
  };
  static const Entry& Get(const double* aa, bool need_jl) {
    thread_local Entry slots[kSlots];
    Entry& e = slots[(reinterpret_cast<std::uintptr_t>(aa) / sizeof(double)) % kSlots];
    if (!(e.aa[0] == aa[0] && e.aa[1] == aa[1] && e.aa[2] == aa[2])) {
      std::copy_n(aa, 3, e.aa);
      ceres::AngleAxisToRotationMatrix(aa, ceres::ColumnMajorAdapter3x3(e.R.data()));
      e.has_jl = false;
    }
    if (need_jl && !e.has_jl) {
      e.Jl = LeftJacobianSO3(Eigen::Map<const Eigen::Vector3d>(aa));
      e.has_jl = true;
    }
    return e;
  }

 private:
  static constexpr std::size_t kSlots = 251;  // prime: block addresses are 24 bytes apart

  // J_l(w) = I + (1 - cos t) / t^2 [w]_x + (t - sin t) / t^3 [w]_x^2, t = |w|; below t = 1e-3
  // the coefficients come from their Taylor series (the closed forms cancel there).
  static Eigen::Matrix3d LeftJacobianSO3(const Eigen::Vector3d& w) {
    const double t2 = w.squaredNorm();
    double a, b;
    if (t2 < 1e-6) {
      a = 0.5 - t2 / 24;
      b = 1.0 / 6 - t2 / 120;
    } else {
      const double t = std::sqrt(t2);
      a = (1 - std::cos(t)) / t2;
      b = (t - std::sin(t)) / (t2 * t);
    }
    Eigen::Matrix3d W;
    W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
    return Eigen::Matrix3d::Identity() + a * W + b * W * W;
  }
};

class ReprojectionCost : public ceres::SizedCostFunction<2, kIntrinsicsParams, 3, 3, 3> {
 public:
  ReprojectionCost(const Eigen::Vector2d& pixel, double sigma, double skew)
      : pixel_(pixel), inv_sigma_(1.0 / sigma), skew_(skew) {}

  bool Evaluate(double const* const* p, double* residuals, double** jacobians) const override {
    const double* k = p[0];
    const Eigen::Map<const Eigen::Vector3d> C(p[1]), X(p[3]);
    const RotationCache::Entry& rot = RotationCache::Get(p[2], jacobians && jacobians[2]);
    const Eigen::Matrix3d& R = rot.R;
    const Eigen::Vector3d x = R * (X - C);
    if (!(x.z() > 0)) {  // behind the camera: zero residual, zero Jacobian (STYLE E.21)
      residuals[0] = residuals[1] = 0;
      if (jacobians)
        for (int b = 0; b < 4; ++b)
          if (jacobians[b]) std::fill_n(jacobians[b], 2 * (b == 0 ? kIntrinsicsParams : 3), 0.0);
      return true;
    }
    const double iz = 1.0 / x.z(), xn = x.x() * iz, yn = x.y() * iz;
    double u, v;
    NormalizedToPixel(k, skew_, xn, yn, &u, &v);
    residuals[0] = (u - pixel_.x()) * inv_sigma_;
    residuals[1] = (v - pixel_.y()) * inv_sigma_;
    if (!jacobians) return true;

    const double r2 = xn * xn + yn * yn;
    const double s = 1 + r2 * (k[kK1] + r2 * (k[kK2] + r2 * k[kK3]));
    const double ds = k[kK1] + r2 * (2 * k[kK2] + 3 * r2 * k[kK3]);  // ds / d(r2)
    // Distorted coordinates and their derivatives w.r.t. (xn, yn).
    const double xd = xn * s + 2 * k[kP1] * xn * yn + k[kP2] * (r2 + 2 * xn * xn);
    const double yd = yn * s + k[kP1] * (r2 + 2 * yn * yn) + 2 * k[kP2] * xn * yn;
    Eigen::Matrix2d Dd;  // d(xd, yd) / d(xn, yn)
    Dd << s + 2 * xn * xn * ds + 2 * k[kP1] * yn + 6 * k[kP2] * xn,
        2 * xn * yn * ds + 2 * k[kP1] * xn + 2 * k[kP2] * yn,
        2 * xn * yn * ds + 2 * k[kP1] * xn + 2 * k[kP2] * yn,
        s + 2 * yn * yn * ds + 6 * k[kP1] * yn + 2 * k[kP2] * xn;
    Eigen::Matrix2d Dp;  // d(u, v) / d(xd, yd), whitened
    Dp << k[kF], skew_, 0, k[kF];
    Dp *= inv_sigma_;

    if (jacobians[0]) {
      Eigen::Map<Eigen::Matrix<double, 2, kIntrinsicsParams, Eigen::RowMajor>> J(jacobians[0]);
      Eigen::Matrix<double, 2, 5> Dk;  // d(xd, yd) / d(k1, k2, k3, p1, p2)
      const double r4 = r2 * r2;
      Dk << xn * r2, xn * r4, xn * r4 * r2, 2 * xn * yn, r2 + 2 * xn * xn,  //
          yn * r2, yn * r4, yn * r4 * r2, r2 + 2 * yn * yn, 2 * xn * yn;
      J.col(kF) = Eigen::Vector2d(xd, yd) * inv_sigma_;
      J.col(kCx) = Eigen::Vector2d(inv_sigma_, 0);
      J.col(kCy) = Eigen::Vector2d(0, inv_sigma_);
      J.middleCols<5>(kK1) = Dp * Dk;
      // The column order of IntrinsicsIndex is k1 k2 k3 p1 p2 from kK1 on.
      static_assert(kK2 == kK1 + 1 && kK3 == kK1 + 2 && kP1 == kK1 + 3 && kP2 == kK1 + 4);
    }
    Eigen::Matrix<double, 2, 3> Dx;  // d(xn, yn) / dx
    Dx << iz, 0, -xn * iz, 0, iz, -yn * iz;
    const Eigen::Matrix<double, 2, 3> A = Dp * Dd * Dx;  // d residual / dx
    const Eigen::Matrix<double, 2, 3> AR = A * R;        // d residual / dX
    using Block23 = Eigen::Map<Eigen::Matrix<double, 2, 3, Eigen::RowMajor>>;
    if (jacobians[1]) Block23{jacobians[1]} = -AR;
    if (jacobians[3]) Block23{jacobians[3]} = AR;
    if (jacobians[2]) {
      Eigen::Matrix3d xx;
      xx << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
      Block23{jacobians[2]} = -A * xx * rot.Jl;
    }
    return true;
  }

 private:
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
  return new ReprojectionCost(pixel, sigma_px, skew);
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
