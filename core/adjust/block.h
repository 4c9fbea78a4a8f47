#pragma once
// The state and observations of one bundle adjustment (no Ceres types here).
//
// Frames and units (DESIGN.md §3): world = project ENU, metres. Camera pose as in
// core/camera/pose.h: x_cam = R_cam_from_world (X - C), stored as centre C and the angle-axis
// vector of R_cam_from_world (radians), which are the Ceres parameter blocks themselves
// (STYLE E.22). Intrinsics per sensor in the layout of core/camera/intrinsics.h
// (kIntrinsicsParams). The GPS/INS mounting follows core/camera/mounting.h exactly:
//   R_cam_from_ins = R(boresight_deg) * R_cam_from_ins_nominal
//   antenna = C + R_cam_from_world^T R_cam_from_ins (lever_arm_gps_ins - lever_arm_ins_cam)
//             + gps_bias[flight] + gps_drift[strip] * (t - strip_t0[strip])
//   R_world_from_ins = R_cam_from_world^T R_cam_from_ins  (measured: R_world_from_ned *
//   R_ned_from_body)

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"

namespace aerotri::adjust {

struct Sensor {
  std::string id;
  Intrinsics intrinsics;  // width, height and skew are constants of the adjustment
  std::array<double, kIntrinsicsParams> params{};  // Ceres block; FromIntrinsics fills it
  // Per parameter: true = held at its value (SubsetManifold), false = estimated.
  std::array<bool, kIntrinsicsParams> fixed{true, true, true, true, true, true, true, true};

  static Sensor FromIntrinsics(std::string id, const Intrinsics& k);
  Intrinsics Current() const;  // intrinsics with the current params
};

// GPS antenna observation of one exposure.
struct GpsObservation {
  Eigen::Vector3d antenna = Eigen::Vector3d::Zero();  // world, metres
  Eigen::Vector3d sigma = Eigen::Vector3d::Ones();    // per axis (E, N, U), metres, > 0
  int flight = 0;                                     // index into Block::gps_bias
  int strip = -1;                                     // index into Block::gps_drift, -1 = none
};

// INS attitude observation: the measured R_world_from_ins (= R_world_from_ned * R_ned_from_body).
// The prior residual is the rotation vector of R_meas^T R_pred in the INS body frame, so sigma
// is (about body x, y, z) = (roll, pitch, heading) for a level flight.
struct InsObservation {
  Eigen::Matrix3d R_world_from_ins = Eigen::Matrix3d::Identity();
  Eigen::Vector3d sigma_deg = Eigen::Vector3d::Constant(0.01);  // degrees, > 0
};

struct Camera {
  std::string name;
  int sensor = 0;
  Eigen::Vector3d C = Eigen::Vector3d::Zero();           // centre, world (Ceres block)
  Eigen::Vector3d angle_axis = Eigen::Vector3d::Zero();  // R_cam_from_world, rad (Ceres block)
  double time = 0.0;                                     // exposure time, seconds
  std::optional<GpsObservation> gps;
  std::optional<InsObservation> ins;
  int group = -1;  // camera group (rig/exposure); -1 = none
  // The measured pose (from GPS/INS); used by the group term for the known relative poses.
  std::optional<Pose> measured;
  bool fixed = false;  // hold the pose constant

  Pose pose() const { return Pose::FromAngleAxis(C, angle_axis); }
  void SetPose(const Pose& p);
};

enum class PointKind { kTie, kGcp, kCheck };

struct Point {
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // world, metres (Ceres block)
  PointKind kind = PointKind::kTie;
  std::string id;  // control point id (empty for tie points)
  // Control points: surveyed coordinates and their sigma per axis (metres). A GCP with sigma
  // zero on all axes is fixed; check points never use these in the adjustment.
  Eigen::Vector3d known = Eigen::Vector3d::Zero();
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  bool active = true;  // false: removed as outlier / not triangulated
};

struct Observation {
  int camera = -1;
  int point = -1;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // x right, y down, pixel-centre origin
  double sigma_px = 1.0;                            // > 0
  bool active = true;
};

struct Block {
  std::vector<Sensor> sensors;
  std::vector<Camera> cameras;
  std::vector<Point> points;
  std::vector<Observation> observations;

  Mounting mounting;        // current estimate (lever arms, boresight_deg are Ceres blocks)
  Mounting mounting_prior;  // a-priori values for the deviation priors
  std::vector<Eigen::Vector3d> gps_bias;        // per flight, world metres (Ceres blocks)
  std::vector<Eigen::Vector3d> gps_bias_prior;  // a-priori bias per flight
  std::vector<Eigen::Vector3d> gps_drift;       // per strip, metres per second (Ceres blocks)
  std::vector<double> strip_t0;                 // per strip reference time, seconds

  // Throws InternalError naming the element when indices or sigmas are invalid.
  void Validate() const;
  // Largest strip index + 1 used by the cameras' GPS observations.
  int NumStrips() const;
  // Observations of each point (indices into observations), active or not.
  std::vector<std::vector<int>> ObservationsByPoint() const;
};

// Reprojection residual in pixels of one observation with the current state (nullopt if the
// point is behind the camera).
std::optional<Eigen::Vector2d> ReprojectionResidual(const Block& block, const Observation& obs);

}  // namespace aerotri::adjust
