#pragma once
// GPS/INS mounting: how the measured antenna position and INS attitude relate to the camera.
//
// Frames: INS body frame b (x forward, y right, z down); camera frame c (x right, y down,
// z forward); world = project ENU.
//
//   R_cam_from_ins = R(boresight) * R_cam_from_ins_nominal
//     R_cam_from_ins_nominal: the designed axis mapping. The default is the usual aerial mount:
//       image x (long side) across track to the right, image top towards flight direction,
//       camera looking down: cam_x = body_y, cam_y = -body_x, cam_z = body_z.
//     R(boresight): the small misalignment, rotation vector boresight_deg in the camera frame.
//   lever_arm_gps_ins: the GPS antenna phase centre relative to the INS centre, INS frame.
//   lever_arm_ins_cam: the camera projection centre relative to the INS centre, INS frame.
//
// Forward model (camera pose -> predicted measurement):
//   R_world_from_ins = R_cam_from_world^T * R_cam_from_ins
//   antenna = C + R_world_from_ins * (lever_arm_gps_ins - lever_arm_ins_cam)
//             + gps_bias + gps_drift * (t - t0)
//   INS attitude: R_ned_from_body = R_enu_from_ned^T(at C) * R_world_from_ins
// The inverse (measurement -> pose) applies the same relations backwards; both directions are
// exact inverses of each other (tested).

#include <Eigen/Core>

#include "core/camera/attitude.h"
#include "core/camera/pose.h"

namespace aerotri {

struct Mounting {
  Eigen::Vector3d lever_arm_gps_ins = Eigen::Vector3d::Zero();  // metres, INS frame
  Eigen::Vector3d lever_arm_ins_cam = Eigen::Vector3d::Zero();  // metres, INS frame
  Eigen::Vector3d boresight_deg = Eigen::Vector3d::Zero();      // rotation vector, camera frame
  Eigen::Matrix3d R_cam_from_ins_nominal = DefaultNominal();

  static Eigen::Matrix3d DefaultNominal();
  Eigen::Matrix3d R_cam_from_ins() const;
};

// Systematic GPS errors: constant bias plus linear drift from a reference time.
struct GpsErrorModel {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();   // metres, world
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();  // metres per second, world
  double t0 = 0.0;                                  // reference time, seconds
  Eigen::Vector3d At(double t) const { return bias + drift * (t - t0); }
};

// A GPS/INS measurement in the computation frame.
struct NavMeasurement {
  Eigen::Vector3d antenna = Eigen::Vector3d::Zero();              // ENU metres
  Eigen::Matrix3d R_ned_from_body = Eigen::Matrix3d::Identity();  // INS attitude
  double time = 0.0;
};

// R_world_from_ned: rotation of the local NED at the camera into world ENU
// (Georeference::R_enu_from_local_ned at the camera centre).
NavMeasurement PredictNavMeasurement(const Pose& pose, const Mounting& mounting,
                                     const GpsErrorModel& gps, double time,
                                     const Eigen::Matrix3d& R_world_from_ned);

// The camera pose implied by a measurement. R_world_from_ned must be evaluated at the camera
// (the difference to evaluating it at the antenna, metres apart, is below 1e-6 degrees).
Pose PoseFromNavMeasurement(const NavMeasurement& m, const Mounting& mounting,
                            const GpsErrorModel& gps, const Eigen::Matrix3d& R_world_from_ned);

// Rotation matrix of a rotation vector given in degrees, and back.
Eigen::Matrix3d RotationFromVectorDeg(const Eigen::Vector3d& v_deg);
Eigen::Vector3d RotationVectorDeg(const Eigen::Matrix3d& R);

}  // namespace aerotri
