#include "core/camera/attitude.h"

#include <algorithm>
#include <cmath>

namespace aerotri {
namespace {
constexpr double kDeg = M_PI / 180.0;
}

Eigen::Matrix3d Rx(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, c, -s, 0, s, c;
  return R;
}

Eigen::Matrix3d Ry(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, 0, s, 0, 1, 0, -s, 0, c;
  return R;
}

Eigen::Matrix3d Rz(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d R_ned_from_body(const RollPitchHeading& a) {
  return Rz(a.heading_deg * kDeg) * Ry(a.pitch_deg * kDeg) * Rx(a.roll_deg * kDeg);
}

RollPitchHeading RollPitchHeadingFrom(const Eigen::Matrix3d& R) {
  // R = Rz(h) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin h cos p, R(0,0) = cos h cos p.
  RollPitchHeading a;
  const double sp = std::clamp(-R(2, 0), -1.0, 1.0);
  a.pitch_deg = std::asin(sp) / kDeg;
  if (std::abs(sp) < 1.0 - 1e-12) {
    a.roll_deg = std::atan2(R(2, 1), R(2, 2)) / kDeg;
    a.heading_deg = std::atan2(R(1, 0), R(0, 0)) / kDeg;
  } else {
    a.roll_deg = 0.0;
    a.heading_deg = std::atan2(-R(0, 1), R(1, 1)) / kDeg;
  }
  return a;
}

Eigen::Matrix3d R_grid_from_photo(const OmegaPhiKappa& a) {
  return Rx(a.omega_deg * kDeg) * Ry(a.phi_deg * kDeg) * Rz(a.kappa_deg * kDeg);
}

OmegaPhiKappa OmegaPhiKappaFrom(const Eigen::Matrix3d& R) {
  // R = Rx(w) Ry(p) Rz(k): R(0,2) = sin p, R(1,2) = -sin w cos p, R(2,2) = cos w cos p,
  // R(0,1) = -cos p sin k, R(0,0) = cos p cos k.
  OmegaPhiKappa a;
  const double sp = std::clamp(R(0, 2), -1.0, 1.0);
  a.phi_deg = std::asin(sp) / kDeg;
  if (std::abs(sp) < 1.0 - 1e-12) {
    a.omega_deg = std::atan2(-R(1, 2), R(2, 2)) / kDeg;
    a.kappa_deg = std::atan2(-R(0, 1), R(0, 0)) / kDeg;
  } else {
    a.omega_deg = 0.0;
    a.kappa_deg = std::atan2(R(1, 0), R(1, 1)) / kDeg;
  }
  return a;
}

Eigen::Matrix3d R_cam_from_photo() {
  return Eigen::Vector3d(1, -1, -1).asDiagonal();
}

Eigen::Matrix3d CameraRotationFromOpk(const OmegaPhiKappa& opk,
                                      const Eigen::Matrix3d& R_enu_from_grid) {
  const Eigen::Matrix3d R_world_from_photo = R_enu_from_grid * R_grid_from_photo(opk);
  return R_cam_from_photo() * R_world_from_photo.transpose();
}

OmegaPhiKappa OpkFromCameraRotation(const Eigen::Matrix3d& R_cam_from_world,
                                    const Eigen::Matrix3d& R_enu_from_grid) {
  const Eigen::Matrix3d R_world_from_photo = R_cam_from_world.transpose() * R_cam_from_photo();
  return OmegaPhiKappaFrom(R_enu_from_grid.transpose() * R_world_from_photo);
}

Eigen::Matrix3d R_cam_from_camera_head() {
  Eigen::Matrix3d R;
  R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d R_ned_from_camera_head(const CameraYawPitchRoll& a) {
  return R_ned_from_body(RollPitchHeading{a.roll_deg, a.pitch_deg, a.yaw_deg});
}

Eigen::Matrix3d CameraRotationFromYpr(const CameraYawPitchRoll& ypr,
                                      const Eigen::Matrix3d& R_enu_from_ned) {
  const Eigen::Matrix3d R_world_from_head = R_enu_from_ned * R_ned_from_camera_head(ypr);
  return R_cam_from_camera_head() * R_world_from_head.transpose();
}

CameraYawPitchRoll YprFromCameraRotation(const Eigen::Matrix3d& R_cam_from_world,
                                         const Eigen::Matrix3d& R_enu_from_ned) {
  const Eigen::Matrix3d R_ned_from_head =
      R_enu_from_ned.transpose() * R_cam_from_world.transpose() * R_cam_from_camera_head();
  const RollPitchHeading a = RollPitchHeadingFrom(R_ned_from_head);
  return CameraYawPitchRoll{a.heading_deg, a.pitch_deg, a.roll_deg};
}

}  // namespace aerotri
