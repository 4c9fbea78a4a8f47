#include "core/matching/geometry.h"

#include <Eigen/Dense>
#include <cmath>

namespace aerotri::matching {

std::optional<Eigen::Vector3d> PlaneScene::Intersect(const Eigen::Vector3d& origin,
                                                     const Eigen::Vector3d& direction) const {
  if (std::abs(direction.z()) < 1e-12) return std::nullopt;
  const double s = (height_ - origin.z()) / direction.z();
  if (!(s > 0)) return std::nullopt;
  return origin + s * direction;
}

Eigen::Matrix3d CalibrationMatrix(const Intrinsics& k) {
  Eigen::Matrix3d K;
  K << k.f, k.skew, k.cx, 0, k.f, k.cy, 0, 0, 1;
  return K;
}

Eigen::Matrix3d PlaneHomography(const Intrinsics& k1, const Pose& p1, const Intrinsics& k2,
                                const Pose& p2, double height) {
  const Eigen::Vector3d n(0, 0, 1);
  const double denom = height - n.dot(p1.C);
  const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() + (p1.C - p2.C) * n.transpose() / denom;
  return CalibrationMatrix(k2) * p2.R_cam_from_world * M * p1.R_cam_from_world.transpose() *
         CalibrationMatrix(k1).inverse();
}

Eigen::Matrix3d FundamentalFromPoses(const Intrinsics& k1, const Pose& p1, const Intrinsics& k2,
                                     const Pose& p2) {
  const Eigen::Matrix3d R = p2.R_cam_from_world * p1.R_cam_from_world.transpose();
  const Eigen::Vector3d t = p2.R_cam_from_world * (p1.C - p2.C);
  Eigen::Matrix3d tx;
  tx << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return CalibrationMatrix(k2).inverse().transpose() * tx * R * CalibrationMatrix(k1).inverse();
}

Eigen::Vector3d UndistortedPixelRay(const Eigen::Matrix3d& K_inv, const Pose& pose,
                                    const Eigen::Vector2d& px) {
  return (pose.R_cam_from_world.transpose() * (K_inv * px.homogeneous())).normalized();
}

std::optional<Eigen::Vector2d> ProjectUndistorted(const Eigen::Matrix3d& K, const Pose& pose,
                                                  const Eigen::Vector3d& X) {
  const Eigen::Vector3d x = pose.R_cam_from_world * (X - pose.C);
  if (!(x.z() > 1e-9)) return std::nullopt;
  return (K * x).hnormalized();
}

}  // namespace aerotri::matching
