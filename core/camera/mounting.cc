#include "core/camera/mounting.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aerotri {

Eigen::Matrix3d Mounting::DefaultNominal() {
  Eigen::Matrix3d R;
  // Rows: camera axes expressed in body axes.
  R << 0, 1, 0,  // cam x = body y (right)
      -1, 0, 0,  // cam y = -body x (image down = backwards)
      0, 0, 1;   // cam z = body z (down)
  return R;
}

Eigen::Matrix3d Mounting::R_cam_from_ins() const {
  return RotationFromVectorDeg(boresight_deg) * R_cam_from_ins_nominal;
}

Eigen::Matrix3d RotationFromVectorDeg(const Eigen::Vector3d& v_deg) {
  const Eigen::Vector3d v = v_deg * (M_PI / 180.0);
  const double angle = v.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).matrix();
}

Eigen::Vector3d RotationVectorDeg(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle() * (180.0 / M_PI);
}

NavMeasurement PredictNavMeasurement(const Pose& pose, const Mounting& mounting,
                                     const GpsErrorModel& gps, double time,
                                     const Eigen::Matrix3d& R_world_from_ned) {
  const Eigen::Matrix3d R_world_from_ins =
      pose.R_cam_from_world.transpose() * mounting.R_cam_from_ins();
  NavMeasurement m;
  m.time = time;
  m.antenna = pose.C +
              R_world_from_ins * (mounting.lever_arm_gps_ins - mounting.lever_arm_ins_cam) +
              gps.At(time);
  m.R_ned_from_body = R_world_from_ned.transpose() * R_world_from_ins;
  return m;
}

Pose PoseFromNavMeasurement(const NavMeasurement& m, const Mounting& mounting,
                            const GpsErrorModel& gps, const Eigen::Matrix3d& R_world_from_ned) {
  const Eigen::Matrix3d R_world_from_ins = R_world_from_ned * m.R_ned_from_body;
  Pose pose;
  pose.R_cam_from_world = mounting.R_cam_from_ins() * R_world_from_ins.transpose();
  pose.C = m.antenna - gps.At(m.time) -
           R_world_from_ins * (mounting.lever_arm_gps_ins - mounting.lever_arm_ins_cam);
  return pose;
}

}  // namespace aerotri
