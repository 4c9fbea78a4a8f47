#pragma once
// Scene models and two-view geometry from poses, for predicting where a feature of image 1
// must appear in image 2.
//
// Frames (DESIGN.md §3): world = project ENU metres (z up); x_cam = R (X - C), camera x right,
// y down, z forward. Image-space quantities here (K, H, F) act on UNDISTORTED pixels: the
// pixel an ideal pinhole camera with the same f, cx, cy, skew would see
// (Intrinsics::UndistortPixel). Keypoints are undistorted once per image before matching.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"

namespace aerotri::matching {

// Bounds of a height-field surface over an XY region: every surface point (x, y, h) there has
// min_z <= h <= max_z, and |h(p) - h(q)| <= max_slope |p - q| along any XY segment in it.
struct SurfaceBound {
  double min_z = 0.0, max_z = 0.0;
  double max_slope = 0.0;  // metres per metre
};

// The scene approximation used for prediction: ground plane or DEM.
// Implementations must be thread-safe for concurrent const calls.
class SceneModel {
 public:
  virtual ~SceneModel() = default;
  // First intersection of the ray origin + s * direction (s > 0) with the surface.
  virtual std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& origin,
                                                   const Eigen::Vector3d& direction) const = 0;
  // Surface height (ENU z) at (x, y), nullopt outside the model.
  virtual std::optional<double> Height(double x, double y) const = 0;
  // Bounds of the surface over the XY box (the part of it inside the model); nullopt: none
  // known. IntersectHeightField (matcher.h) needs them; without, rays take Intersect.
  virtual std::optional<SurfaceBound> Bound(const Eigen::AlignedBox2d& /*box*/) const {
    return std::nullopt;
  }
  virtual std::string Name() const = 0;
};

// Horizontal plane z = height (ENU).
class PlaneScene final : public SceneModel {
 public:
  explicit PlaneScene(double height) : height_(height) {}
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction) const override;
  std::optional<double> Height(double, double) const override { return height_; }
  std::optional<SurfaceBound> Bound(const Eigen::AlignedBox2d&) const override {
    return SurfaceBound{height_, height_, 0.0};
  }
  std::string Name() const override { return "plane"; }
  double height() const { return height_; }

 private:
  double height_;
};

// Calibration matrix of the undistorted pinhole: [f skew cx; 0 f cy; 0 0 1].
Eigen::Matrix3d CalibrationMatrix(const Intrinsics& k);

// Homography induced by the plane z = height, undistorted pixels of image 1 -> image 2:
//   H = K2 R2 (I + (C1 - C2) n^T / (h - n^T C1)) R1^T K1^-1,   n = (0, 0, 1).
Eigen::Matrix3d PlaneHomography(const Intrinsics& k1, const Pose& p1, const Intrinsics& k2,
                                const Pose& p2, double height);

// Fundamental matrix from poses (x2^T F x1 = 0, undistorted pixels):
//   F = K2^-T [t]x R K1^-1 with R = R2 R1^T, t = R2 (C1 - C2).
Eigen::Matrix3d FundamentalFromPoses(const Intrinsics& k1, const Pose& p1, const Intrinsics& k2,
                                     const Pose& p2);

// Applies a homography to a 2D point.
inline Eigen::Vector2d ApplyHomography(const Eigen::Matrix3d& H, const Eigen::Vector2d& x) {
  const Eigen::Vector3d y = H * x.homogeneous();
  return y.hnormalized();
}

// World ray through an undistorted pixel: direction (unit) from the camera centre.
Eigen::Vector3d UndistortedPixelRay(const Eigen::Matrix3d& K_inv, const Pose& pose,
                                    const Eigen::Vector2d& undistorted_px);
// Projects a world point to undistorted pixels; nullopt behind the camera.
std::optional<Eigen::Vector2d> ProjectUndistorted(const Eigen::Matrix3d& K, const Pose& pose,
                                                  const Eigen::Vector3d& X);

}  // namespace aerotri::matching
