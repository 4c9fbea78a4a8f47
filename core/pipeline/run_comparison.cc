#include "core/pipeline/run_comparison.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>

#include "core/util/error.h"

namespace aerotri::pipeline {

bool SameOrigin(const geo::Geodetic& a, const geo::Geodetic& b) {
  return a.lat_deg == b.lat_deg && a.lon_deg == b.lon_deg && a.h == b.h;
}

Pose PoseInFrame(const Pose& pose, const geo::LocalFrame::Transform& to_from_pose) {
  Pose out;
  out.C = to_from_pose.Apply(pose.C);
  // x_cam = R (X_from - C_from) = R T^T (X_to - C_to).
  out.R_cam_from_world = pose.R_cam_from_world * to_from_pose.R.transpose();
  return out;
}

RunComparison CompareRuns(const StoredRun& a, const StoredRun& b) {
  if (a.crs != b.crs)
    throw InputError(
        Location{"", 0, "runs " + std::to_string(a.info.id) + " and " + std::to_string(b.info.id)},
        "cannot compare runs in different CRSs (" + a.crs + ", " + b.crs + ")");
  // b's ENU -> a's ENU: an offset plus a rotation (both frames are Cartesian).
  geo::LocalFrame::Transform a_from_b;
  if (!SameOrigin(a.origin, b.origin))
    a_from_b = geo::LocalFrame(a.origin).FromFrame(geo::LocalFrame(b.origin));
  RunComparison out;
  std::map<std::string, int> index_b;
  for (size_t c = 0; c < b.cameras.size(); ++c)
    if (b.cameras[c].adjusted) index_b[b.cameras[c].name] = int(c);
  std::vector<double> dpos, drot;
  for (size_t c = 0; c < a.cameras.size(); ++c) {
    const StoredCamera& ca = a.cameras[c];
    const auto it = index_b.find(ca.name);
    if (!ca.adjusted || it == index_b.end()) continue;
    const Pose pb = PoseInFrame(b.cameras[it->second].pose, a_from_b);
    const Eigen::Vector3d& Cb = pb.C;
    const Eigen::Matrix3d& Rb = pb.R_cam_from_world;
    CameraDifference d;
    d.name = ca.name;
    d.camera_a = int(c);
    d.camera_b = it->second;
    d.dC = Cb - ca.pose.C;
    // Angle through the quaternion (atan2): acos of the trace loses precision near zero.
    d.rotation_deg =
        Eigen::AngleAxisd(Eigen::Quaterniond(ca.pose.R_cam_from_world * Rb.transpose())).angle() *
        180.0 / M_PI;
    dpos.push_back(d.dC.norm());
    drot.push_back(d.rotation_deg);
    out.cameras.push_back(d);
  }
  out.position_m = ComputeStats(dpos);
  out.rotation_deg = ComputeStats(drot);
  auto control = [](const std::vector<StoredControlError>& la,
                    const std::vector<StoredControlError>& lb) {
    std::map<std::string, const StoredControlError*> by_id;
    for (const auto& e : lb) by_id[e.id] = &e;
    std::vector<ControlDifference> diffs;
    for (const auto& e : la)
      if (const auto it = by_id.find(e.id); it != by_id.end())
        diffs.push_back({e.id, e.kind, e.error, it->second->error});
    return diffs;
  };
  out.check_points = control(a.check_points, b.check_points);
  out.gcps = control(a.gcps, b.gcps);
  return out;
}

}  // namespace aerotri::pipeline
