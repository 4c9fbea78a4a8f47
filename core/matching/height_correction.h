#pragma once
// Local height correction of the scene model from the primary matches (DEM matcher).
//
// Why: a user DEM (SRTM-like, 30-90 m posts, metres of correlated error, no buildings) is the
// dominant error of a prediction once the poses are refined; refining the poses alone cannot
// remove it. The primary matches, triangulated with the refined poses, measure the true surface
// height at a few hundred places per pair. Their height residual dz = z_triangulated -
// scene height(x, y) is smooth where the DEM error is (bias, long-wavelength error) and
// erratic where objects stand on the terrain (buildings, trees). So the correction takes, at
// each node of a grid over image 1, the MEDIAN dz of the nearest samples (robust against the
// samples on objects), and interpolates the nodes bilinearly. The corrected scene is the DEM
// shifted vertically by the local dz: a ray hits it where it hits the DEM after moving the ray
// origin down by dz.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/camera/pose.h"
#include "core/matching/geometry.h"

namespace aerotri::matching {

class HeightCorrection {
 public:
  HeightCorrection() = default;  // no samples: zero everywhere
  // region: image-1 pixel box covered by the grid; positions: image-1 pixel positions of the
  // samples; dz: their height residuals, metres. neighbours: samples per grid node (median).
  HeightCorrection(const Eigen::AlignedBox2d& region, const std::vector<Eigen::Vector2d>& positions,
                   const std::vector<double>& dz, int cols, int rows, int neighbours);

  bool empty() const { return values_.empty(); }
  // Bilinear interpolation of the node medians (clamped to the grid), metres; 0 when empty.
  double At(const Eigen::Vector2d& x) const;

 private:
  Eigen::AlignedBox2d region_;
  int cols_ = 0, rows_ = 0;     // cells; nodes are (cols_ + 1) x (rows_ + 1)
  std::vector<double> values_;  // node values, row major
};

// Midpoint of the shortest segment between two rays C + s d (s > 0 on both); nullopt when the
// rays are (nearly) parallel (intersection angle below min_angle_rad) or meet behind a camera.
std::optional<Eigen::Vector3d> TriangulateMidpoint(const Eigen::Vector3d& C1,
                                                   const Eigen::Vector3d& d1,
                                                   const Eigen::Vector3d& C2,
                                                   const Eigen::Vector3d& d2, double min_angle_rad);

// The first intersection of a ray with the scene shifted up by dz (see the header comment).
// hint: a nearby point on the unshifted scene (IntersectNear's start), may be null.
std::optional<Eigen::Vector3d> IntersectShifted(const SceneModel& scene, const Eigen::Vector3d& C,
                                                const Eigen::Vector3d& ray, double dz,
                                                const Eigen::Vector3d* hint);

}  // namespace aerotri::matching
