#pragma once
// Two-view pose refinement of the DEM matcher: a small Ceres bundle adjustment over the
// primary matches, built from core/adjust's cost terms (cost_functions.h).
//
// Unknowns: both poses (centre C and angle-axis of R_cam_from_world, ENU, as separate blocks
// like core/adjust) and one 3D point per match (initialised by intersecting image 1's ray with
// the scene). Residuals:
//   reprojection   adjust::CreateReprojectionCost, in both images, / reprojection_sigma_px,
//                  Huber loss; the intrinsics block is the pinhole K (no distortion: the
//                  observations are undistorted pixels), held constant;
//   pose prior     adjust::CreateDeviationPrior on C (/ position_sigma_m) and
//                  adjust::CreateRotationPrior, the rotation vector of R R_measured^T
//                  (/ rotation_sigma_deg), per camera;
//   scene error    adjust::CreateSceneCost on the scene model (distance to the surface's local
//                  tangent plane) / scene_sigma_m per point.
// The priors fix the gauge (datum) of the two-view problem; the scene term ties the scale of
// the baseline to the terrain.

#include <Eigen/Core>
#include <vector>

#include "core/camera/pose.h"
#include "core/matching/geometry.h"
#include "core/matching/matcher.h"

namespace aerotri::matching {

struct PairRefinementResult {
  bool ok = false;
  Pose pose1, pose2;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
};

PairRefinementResult RefinePairPoses(const Eigen::Matrix3d& K1, const Pose& pose1,
                                     const Eigen::Matrix3d& K2, const Pose& pose2,
                                     const std::vector<Eigen::Vector2d>& x1,
                                     const std::vector<Eigen::Vector2d>& x2,
                                     const std::vector<Eigen::Vector3d>& X0,
                                     const SceneModel& scene, const PairRefinementOptions& options);

// One camera against fixed 3D points (the reconstructing matcher's "bundle adjustment of the
// current camera"): reprojection (Huber) + the same pose prior. ok = false with < 3 points.
PairRefinementResult RefineSinglePose(const Eigen::Matrix3d& K, const Pose& measured,
                                      const std::vector<Eigen::Vector2d>& x,
                                      const std::vector<Eigen::Vector3d>& X,
                                      const PairRefinementOptions& options);

// A camera group (rig, sweep camera: Image::group) against fixed 3D points, as one rigid
// body: the members' relative poses are known from the measured poses, so the group moves by one
// correction (rotation about the members' mean centre + translation), estimated from the
// observations of all members, with the pose prior on the correction. A member without
// observations is still moved with its group. ok = false with < 3 observations in total.
struct GroupMember {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  Pose pose;                       // current pose (the group's poses must be mutually rigid)
  std::vector<Eigen::Vector2d> x;  // undistorted pixels
  std::vector<Eigen::Vector3d> X;  // fixed points
};
struct GroupRefinementResult {
  bool ok = false;
  std::vector<Pose> poses;  // per member (the input poses when not ok)
  int iterations = 0;
};
GroupRefinementResult RefineGroupPoses(const std::vector<GroupMember>& members,
                                       const PairRefinementOptions& options);

}  // namespace aerotri::matching
