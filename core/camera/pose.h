#pragma once
// Exterior orientation in the computation frame (project ENU, metres).
//   x_cam = R_cam_from_world * (X_world - C)
// Camera frame: x right, y down, z forward (viewing direction).

#include <Eigen/Core>
#include <optional>

#include "core/camera/intrinsics.h"

namespace aerotri {

struct Pose {
  Eigen::Vector3d C = Eigen::Vector3d::Zero();                     // centre, ENU
  Eigen::Matrix3d R_cam_from_world = Eigen::Matrix3d::Identity();  // rotation

  Eigen::Vector3d WorldToCamera(const Eigen::Vector3d& X) const {
    return R_cam_from_world * (X - C);
  }
  Eigen::Vector3d CameraToWorld(const Eigen::Vector3d& x) const {
    return R_cam_from_world.transpose() * x + C;
  }
  // Unit viewing direction (camera +z) in the world frame.
  Eigen::Vector3d ViewDirection() const { return R_cam_from_world.row(2).transpose(); }
  // Angle-axis of R_cam_from_world (the BA parameterisation).
  Eigen::Vector3d AngleAxis() const;
  static Pose FromAngleAxis(const Eigen::Vector3d& C, const Eigen::Vector3d& angle_axis);
};

// A camera: pose plus interior orientation.
std::optional<Eigen::Vector2d> ProjectPoint(const Intrinsics& k, const Pose& pose,
                                            const Eigen::Vector3d& X_world);
// Unit ray direction in the world frame through a pixel.
Eigen::Vector3d PixelRay(const Intrinsics& k, const Pose& pose, const Eigen::Vector2d& px);

// Rotation angle between two rotations, degrees.
double RotationAngleDeg(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

}  // namespace aerotri
