#pragma once
// Triangulation of scene points from calibrated views.
//
// Frames: world = project ENU (metres); x_cam = R_cam_from_world (X - C) (core/camera/pose.h).
// Observations are pixels; they are undistorted to normalised image coordinates (x/z, y/z)
// with the sensor's intrinsics before the linear solve.
//
// Linear step: the homogeneous DLT over all observations, A X = 0 with two rows per view
// (x P3 - P1, y P3 - P2), solved by SVD. It is normalised (Hartley): world coordinates are
// shifted to the centroid of the camera centres and scaled by their mean distance, the image
// side is already normalised, and each row pair is scaled to unit norm so that no view
// dominates the algebraic error.
// Nonlinear step (optional): Gauss-Newton on the pixel reprojection error (Levenberg damping),
// a few iterations from the DLT solution.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"

namespace aerotri::sfm {

// One view of a point. Pointers are not owned and must outlive the call.
struct ViewObservation {
  const Intrinsics* intrinsics = nullptr;
  const Pose* pose = nullptr;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
};

struct TriangulationOptions {
  double min_angle_deg = 2.0;        // minimum of the largest ray intersection angle, degrees
  bool refine = true;                // Gauss-Newton refinement after the DLT
  int max_refine_iterations = 10;    // Gauss-Newton iterations
  double max_reprojection_px = 1e9;  // reject if any view's reprojection error exceeds this

  std::vector<std::string> Check() const;
};

enum class TriangulationStatus {
  kOk,
  kTooFewViews,       // fewer than two observations
  kDegenerate,        // DLT solution at infinity / SVD rank deficient
  kBehindCamera,      // negative depth in some view
  kSmallAngle,        // largest intersection angle below min_angle_deg
  kLargeReprojection  // some reprojection error above max_reprojection_px
};
const char* ToString(TriangulationStatus s);

struct TriangulatedPoint {
  TriangulationStatus status = TriangulationStatus::kTooFewViews;
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // world, metres
  double max_angle_deg = 0.0;                   // largest angle between two viewing rays
  double max_reprojection_px = 0.0;             // largest reprojection error, pixels
  bool ok() const { return status == TriangulationStatus::kOk; }
};

// Normalised linear DLT on normalised image coordinates (no distortion). nullopt if degenerate.
std::optional<Eigen::Vector3d> TriangulateDlt(const std::vector<Pose>& poses,
                                              const std::vector<Eigen::Vector2d>& normalized);

// Largest angle (degrees) between the rays from the camera centres to X.
double MaxIntersectionAngleDeg(const std::vector<Eigen::Vector3d>& centres,
                               const Eigen::Vector3d& X);

// DLT + optional refinement + checks.
TriangulatedPoint TriangulatePoint(const std::vector<ViewObservation>& views,
                                   const TriangulationOptions& options);

}  // namespace aerotri::sfm
