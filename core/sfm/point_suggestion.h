#pragma once
// Control-point suggestions: where a point lies, and where it should appear in every image,
// with a precision.
//
// Frames: world = project ENU (metres), x_cam = R_cam_from_world (X - C) (core/camera/pose.h);
// pixels as DESIGN.md §3 (x right, y down, (0,0) = centre of the top-left pixel).
//
// Position of the point (LocatePoint), the first that applies:
//  1. kTriangulated: >= 2 usable observations intersect (TriangulatePoint, min. angle 0.5°);
//  2. kSingleRay: one observation (the first usable one), its ray cut with PointInput::surface
//     (the project's DEM, or a plane at the surveyed height), else with PointInput::fallback
//     when the ray misses the surface; PointPosition::note names the surface used;
//  3. kSurveyed: the surveyed coordinates.
//
// Precision model (first order, cameras taken as exact: the pose and calibration errors are NOT
// propagated, so before an adjustment the real error is usually larger):
//  - kTriangulated: Sigma_X = (sum_i J_i^T J_i / sigma_px_i^2)^-1, J_i the 2x3 derivative of
//    observation i's projection at X (IntersectionCovariance);
//  - kSingleRay: X solves project(X) = u (the pixel, sigma_px per axis) and n.X = n.X0 + n_z h
//    (the surface's tangent plane at the cut, normal n, raised by the height error h, sigma_z):
//    with A = [J; n^T] (3x3), Sigma_X = A^-1 diag(sigma_px^2, sigma_px^2, n_z^2 sigma_z^2) A^-T;
//  - kSurveyed: Sigma_X = diag(surveyed_sigma^2).
// In each image the predicted pixel's covariance is J Sigma_X J^T (J: that image's projection
// derivative at X); sigma_px is the semi-major axis of its 1-sigma ellipse, sqrt(largest
// eigenvalue). Projection derivatives are exact (Ceres jets through the full camera model).
//
// Ranking: images where the prediction falls inside first, then by distance from the image
// centre (rank 0 = best).

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/sfm/triangulation.h"

namespace aerotri::sfm {

struct SuggestionCamera {
  std::string image;
  Pose pose;
  Intrinsics intrinsics;
};

// One measured pixel of the point; camera indexes the cameras passed alongside.
struct PixelObservation {
  int camera = -1;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double sigma_px = 1.0;  // per pixel axis, > 0
};

// Where a ray meets a surface, and the surface's unit upward normal there.
struct SurfaceHit {
  Eigen::Vector3d X = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

// The surface a single ray is cut with, vertical sigma sigma_z. Either an exact intersection
// (a plane, a DEM's TIN) or a height field z = height(x, y) (ENU) cut by iteration.
struct CutSurface {
  // The nearest hit in front of C along d; nullopt: the ray misses the surface.
  std::function<std::optional<SurfaceHit>(const Eigen::Vector3d& C, const Eigen::Vector3d& d)>
      intersect;
  std::function<std::optional<double>(double x, double y)> height;  // used without intersect
  double sigma_z = 0.0;                                             // metres
  std::string name;  // for PointPosition::note, e.g. "the DEM"

  bool empty() const { return !intersect && !height; }
  static CutSurface Plane(double z, double sigma_z, std::string name = "a plane");
};

// Where a ray from C along the unit direction d meets the surface: surface.intersect, else a
// fixed-point iteration on the height under the current point (exact in one step for a plane;
// the normal from the height's slope there). nullopt when the ray runs parallel to it, meets it
// behind C, or leaves the surface.
std::optional<SurfaceHit> IntersectSurface(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                           const CutSurface& surface);
// The point of IntersectSurface.
std::optional<Eigen::Vector3d> CutRay(const Eigen::Vector3d& C, const Eigen::Vector3d& d,
                                      const CutSurface& surface);

struct PointInput {
  std::vector<PixelObservation> observations;
  std::optional<Eigen::Vector3d> surveyed;  // ENU
  Eigen::Vector3d surveyed_sigma{0.02, 0.02, 0.03};
  CutSurface surface;   // for the single-ray cut
  CutSurface fallback;  // when the ray misses `surface` (may be empty)
};

enum class PointSource {
  kNone,          // no usable position
  kSurveyed,      // the control point's coordinates
  kSingleRay,     // one observation, cut with the surface
  kTriangulated,  // >= 2 observations (TriangulatePoint)
};

struct PointPosition {
  PointSource source = PointSource::kNone;
  Eigen::Vector3d enu = Eigen::Vector3d::Zero();
  double max_reprojection_px = 0;             // for kTriangulated
  std::optional<Eigen::Matrix3d> covariance;  // of enu, m^2; nullopt: not computable
  // kSingleRay: which surface the ray was cut with, and why ("its ray cut with the DEM", "... with
  // the plane at the surveyed height (the ray misses the DEM)").
  std::string note;
};

// Where a suggestion for a point falls in one image.
struct Suggestion {
  std::string image;
  int camera = -1;                               // index into the cameras
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // pixels (DESIGN.md §3)
  double centre_distance = 0;                    // pixels from the image centre
  bool inside = false;                           // within the image
  bool observed = false;                         // the point has an observation in this image
  int rank = 0;                                  // 0 = best (see the header comment)
  // Semi-major axis of the prediction's 1-sigma ellipse, pixels; NaN: unknown.
  double sigma_px = std::numeric_limits<double>::quiet_NaN();
  std::optional<Eigen::Matrix2d> covariance_px;
};

// The derivative of the projection at X (automatic differentiation through the full camera
// model); nullopt when X is behind the camera.
std::optional<Eigen::Matrix<double, 2, 3>> ProjectionJacobian(const Intrinsics& k, const Pose& pose,
                                                              const Eigen::Vector3d& X);

// (sum J^T J / sigma_px^2)^-1 over the views (see the header comment); nullopt when a view
// cannot be differentiated or the normal matrix is (near) singular.
std::optional<Eigen::Matrix3d> IntersectionCovariance(const std::vector<ViewObservation>& views,
                                                      const std::vector<double>& sigma_px,
                                                      const Eigen::Vector3d& X);

PointPosition LocatePoint(const std::vector<SuggestionCamera>& cameras, const PointInput& point);

// The point's projection into every camera it lies in front of, ranked (sorted by rank).
// Observed: the observations' cameras.
std::vector<Suggestion> SuggestInImages(const std::vector<SuggestionCamera>& cameras,
                                        const PointPosition& position,
                                        const std::vector<PixelObservation>& observations);

}  // namespace aerotri::sfm
