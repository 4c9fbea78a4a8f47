#pragma once
// Flight planning of a synthetic survey and the true camera poses it produces.
//
// A block of parallel strips (alternating direction), optionally two cross strips at its ends.
// Flying height from the GSD: H = gsd * f_px (full-resolution pixels) above the mean terrain.
// Exposure spacing (base) and strip spacing from the forward overlap and side lap on flat
// ground at that height. The aircraft does not fly the plan perfectly: the track wanders
// laterally and vertically, roll and pitch oscillate and the heading has a crab angle against
// the wind - so the true poses are close to, but not exactly, the nominal ones.
//
// Frames (DESIGN.md §3, core/camera/mounting.h): the INS body frame b (x forward, y right,
// z down) has roll/pitch/heading against local NED at the exposure. The camera follows from the
// true mounting: R_cam_from_world = R_cam_from_ins * R_world_from_ins^T, with
// R_world_from_ins = R_enu_from_ned(C) * R_ned_from_body. With the nominal mount the image x
// axis (long side) points across track to the right and the image top forward.
//
// Sweep (oblique) cameras: each sweep is a group of frames taken while a mirror/gimbal turns the
// camera about the flight axis (body x) in steps across track. Each frame's attitude is that of
// a virtual INS frame rotated by the sweep angle about body x - what a sweep system records per
// frame - so one mounting serves every frame. (Lever arms along body x are unchanged by that
// rotation; the oblique preset uses such lever arms.)

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/georeference.h"

namespace aerotri::synth {

// A physical camera; Scaled() renders it with fewer pixels at the same field of view.
struct SensorSpec {
  std::string id = "frame";
  int width = 14430, height = 9420;  // full-resolution pixels (width across track)
  double f_mm = 100.0;               // focal length, mm
  double pixel_um = 7.2;             // pixel pitch at full resolution, micrometres
  // Brown distortion of normalised coordinates (core/camera/intrinsics.h); scale-invariant.
  double k1 = 0, k2 = 0, k3 = 0, p1 = 0, p2 = 0;

  double f_px() const { return f_mm * 1000.0 / pixel_um; }
  // width and height rounded to scale * full size, f scaled by the same factor, principal point
  // at the image centre.
  Intrinsics Scaled(double scale) const;
  std::vector<std::string> Check() const;
};
// 14430 x 9420 px, f = 100 mm, 7.2 um (large-format frame camera).
SensorSpec LargeFormatFrameCamera();
// 11664 x 8750 px, f = 300 mm, 3.76 um: the narrow frame of a sweep (oblique) system.
SensorSpec SweepFrameCamera();
// A realistic calibrated-lens distortion for the large-format camera.
void ApplyTypicalDistortion(SensorSpec* s);

struct FlightPlanOptions {
  int strips = 3;                    // parallel strips
  int images_per_strip = 7;          // exposures (sweeps for sweep cameras) per strip
  double forward_overlap = 0.8;      // along-track overlap of neighbouring exposures, fraction
  double side_overlap = 0.6;         // across-track overlap of neighbouring strips, fraction
  double gsd_m = 0.05;               // full-resolution nadir GSD over the mean terrain, metres
  double heading_deg = 90.0;         // flight direction of the first strip, clockwise from north
  bool cross_strips = false;         // add two perpendicular strips at the block ends
  double speed_mps = 65.0;           // ground speed, metres per second
  double turn_time_s = 100.0;        // time between strips, seconds
  double start_time_s = 36000.0;     // time of the first exposure, seconds (GPS time of day)
  double track_wander_m = 3.0;       // amplitude of the lateral deviation from the plan, metres
  double height_wander_m = 2.0;      // amplitude of the vertical deviation, metres
  double attitude_wander_deg = 1.2;  // amplitude of roll and pitch, degrees
  double crab_deg = 2.5;             // typical crab angle (per strip, random sign), degrees
  int sweep_frames = 0;              // > 0: sweep camera with this many frames per sweep
  double sweep_step_deg = 0.0;       // angle between sweep frames; 0 = 80 % of the frame's FOV
  double sweep_frame_interval_s = 0.12;  // time between frames of one sweep, seconds

  std::vector<std::string> Check() const;
};

struct Exposure {
  std::string name;   // image name (file stem)
  std::string group;  // strip or sweep id
  int strip = 0;      // 0-based strip index (cross strips follow the parallel ones)
  double time = 0.0;  // seconds
  Pose pose;          // true camera pose, ENU
  Eigen::Matrix3d R_world_from_ins = Eigen::Matrix3d::Identity();  // true (virtual) INS frame
  double sweep_deg = 0.0;  // sweep angle about body x, degrees (0 for frame cameras)
};

struct FlightPlan {
  std::vector<Exposure> exposures;
  double flying_height_m = 0;                    // above the mean terrain, metres
  double base_m = 0;                             // exposure (sweep) spacing, metres
  double strip_spacing_m = 0;                    // metres
  double block_length_m = 0, block_width_m = 0;  // extent of the exposure centres, metres
};

// centre: block centre (ENU xy); mean_ground_z: mean terrain height (ENU z) of the block.
// `mounting` is the true mounting (with boresight); the true poses include it.
FlightPlan PlanFlight(const FlightPlanOptions& options, const SensorSpec& sensor,
                      const Mounting& mounting, const geo::Georeference& georef,
                      const Eigen::Vector2d& centre, double mean_ground_z, uint64_t seed);

}  // namespace aerotri::synth
