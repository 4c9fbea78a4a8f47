#include "core/camera/pose.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace aerotri {

Eigen::Vector3d Pose::AngleAxis() const {
  const Eigen::AngleAxisd aa(R_cam_from_world);
  return aa.angle() * aa.axis();
}

Pose Pose::FromAngleAxis(const Eigen::Vector3d& C, const Eigen::Vector3d& angle_axis) {
  Pose p;
  p.C = C;
  const double angle = angle_axis.norm();
  p.R_cam_from_world = angle < 1e-15 ? Eigen::Matrix3d::Identity()
                                     : Eigen::AngleAxisd(angle, angle_axis / angle).matrix();
  return p;
}

std::optional<Eigen::Vector2d> ProjectPoint(const Intrinsics& k, const Pose& pose,
                                            const Eigen::Vector3d& X_world) {
  return k.Project(pose.WorldToCamera(X_world));
}

Eigen::Vector3d PixelRay(const Intrinsics& k, const Pose& pose, const Eigen::Vector2d& px) {
  return pose.R_cam_from_world.transpose() * k.Unproject(px);
}

double RotationAngleDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const double c = std::clamp(0.5 * ((A.transpose() * B).trace() - 1.0), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

}  // namespace aerotri
