#pragma once
// Comparing stored runs (the GUI's run comparison, `aerotri-cli compare`) and the frame maths
// it needs.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/pipeline/evaluation.h"
#include "core/pipeline/run_types.h"

namespace aerotri::pipeline {

// Whether two ENU origins are the same (exactly: a stored run keeps the origin it used).
bool SameOrigin(const geo::Geodetic& a, const geo::Geodetic& b);
// A camera pose carried into another local frame (to_from_pose: LocalFrame::FromFrame).
Pose PoseInFrame(const Pose& pose, const geo::LocalFrame::Transform& to_from_pose);

// Two runs side by side (the GUI's run comparison). Cameras are matched by image name, control
// points by id. Differences are b - a in run a's ENU frame: when the runs have different
// origins (the project's images changed in between), b's poses are carried over exactly through
// ECEF. Control errors are compared as stored (each in its run's ENU axes; the axes of origins
// km apart differ by ~0.01 degrees). Throws InputError when the runs use different CRSs.
struct CameraDifference {
  std::string name;
  int camera_a = -1, camera_b = -1;              // indices into the runs' cameras
  Eigen::Vector3d dC = Eigen::Vector3d::Zero();  // metres, E N U
  double rotation_deg = 0;                       // angle of R_a R_b^T
};
struct ControlDifference {
  std::string id;
  adjust::PointKind kind = adjust::PointKind::kCheck;
  Eigen::Vector3d error_a = Eigen::Vector3d::Zero(), error_b = Eigen::Vector3d::Zero();
};
struct RunComparison {
  std::vector<CameraDifference> cameras;              // adjusted in both, in run a's order
  std::vector<ControlDifference> check_points, gcps;  // in both
  Stats position_m;                                   // of |dC|
  Stats rotation_deg;                                 // of rotation_deg
};
RunComparison CompareRuns(const StoredRun& a, const StoredRun& b);

}  // namespace aerotri::pipeline
