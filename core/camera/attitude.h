#pragma once
// Attitude conventions (DESIGN.md §3). Angles are degrees at the API.
//
// INS roll/pitch/heading (aerospace z-y-x): the INS body frame b (x forward, y right, z down)
// against the local NED frame n at the exposure position:
//   R_ned_from_body = Rz(heading) * Ry(pitch) * Rx(roll)
// with the active elementary rotations Rx, Ry, Rz (counter-clockwise about the axis).
//
// Photogrammetric omega/phi/kappa against the map CRS grid axes g (grid east, grid north, up):
//   R_grid_from_photo = Rx(omega) * Ry(phi) * Rz(kappa)
// where the photo frame p has x right, y up (towards the top of the image), z backwards (out of
// the lens towards the sky for a nadir view). This is the convention of Pix4D and of most AT
// exchange formats. The Aerotri camera frame (x right, y down, z forward) is
//   R_cam_from_photo = diag(1, -1, -1).
// So omega = phi = kappa = 0 is a nadir camera with the image top pointing to grid north.
//
// Camera yaw/pitch/roll (drone gimbals, as DJI, OpenSfM and OpenDroneMap give them): the
// attitude of the camera head frame h against local NED at the exposure, where h has
//   x towards the top of the image, y towards the image right, z the viewing direction,
//   R_ned_from_head = Rz(yaw) * Ry(pitch) * Rx(roll)            (the INS formula, on h)
//   R_cam_from_head: cam_x = h_y, cam_y = -h_x, cam_z = h_z      (Mounting::DefaultNominal)
// which is OpenDroneMap's opendm/photo.py compute_opk (cnb, then "swap X/Y, flip Z"). So:
//   yaw:   heading of the top of the image, and of the viewing direction when tilted, from
//          TRUE north, clockwise (DJI GimbalYawDegree);
//   pitch: tilt of the viewing direction from nadir towards the image top: 0 = nadir,
//          +90 = the horizon straight ahead (DJI GimbalPitchDegree + 90, as ODM writes it);
//   roll:  about the image-top axis; positive turns the view towards the image left (the
//          aerospace sign: right wing down), DJI GimbalRollDegree as it is.
// yaw 92.9, pitch 30, roll 0 is a camera tilted 30 degrees from nadir looking east (tested
// against OpenDroneMap's adjusted omega/phi/kappa and OpenSfM's rotations of a real DJI block).
// A nadir camera (pitch 0) has omega = phi = 0 and kappa = -yaw - grid convergence.

#include <Eigen/Core>

namespace aerotri {

Eigen::Matrix3d Rx(double angle_rad);
Eigen::Matrix3d Ry(double angle_rad);
Eigen::Matrix3d Rz(double angle_rad);

struct RollPitchHeading {
  double roll_deg = 0.0, pitch_deg = 0.0, heading_deg = 0.0;
};
struct OmegaPhiKappa {
  double omega_deg = 0.0, phi_deg = 0.0, kappa_deg = 0.0;
};

Eigen::Matrix3d R_ned_from_body(const RollPitchHeading& a);
// Inverse; pitch in [-90, 90], roll and heading in (-180, 180]. At pitch = +-90 the split between
// roll and heading is arbitrary (gimbal lock); roll is then set to 0.
RollPitchHeading RollPitchHeadingFrom(const Eigen::Matrix3d& R_ned_from_body);

Eigen::Matrix3d R_grid_from_photo(const OmegaPhiKappa& a);
// Inverse; phi in [-90, 90]; at phi = +-90 omega is set to 0.
OmegaPhiKappa OmegaPhiKappaFrom(const Eigen::Matrix3d& R_grid_from_photo);

// diag(1, -1, -1): photo frame (y up, z back) <-> Aerotri camera frame (y down, z forward).
Eigen::Matrix3d R_cam_from_photo();

// Camera rotation from omega/phi/kappa, given the rotation of the grid axes at the camera
// into the computation frame (Georeference::R_enu_from_grid).
Eigen::Matrix3d CameraRotationFromOpk(const OmegaPhiKappa& opk,
                                      const Eigen::Matrix3d& R_enu_from_grid);
OmegaPhiKappa OpkFromCameraRotation(const Eigen::Matrix3d& R_cam_from_world,
                                    const Eigen::Matrix3d& R_enu_from_grid);

struct CameraYawPitchRoll {
  double yaw_deg = 0.0, pitch_deg = 0.0, roll_deg = 0.0;
};
// R_cam_from_head (see above): the designed nadir mount, image top = head x.
Eigen::Matrix3d R_cam_from_camera_head();
Eigen::Matrix3d R_ned_from_camera_head(const CameraYawPitchRoll& a);
// Camera rotation R_cam_from_world from yaw/pitch/roll, given the local NED at the camera in
// the computation frame (Georeference::R_enu_from_local_ned at the camera), and back. The
// inverse has pitch in [-90, 90] (at +-90, looking at the horizon, roll is set to 0).
Eigen::Matrix3d CameraRotationFromYpr(const CameraYawPitchRoll& ypr,
                                      const Eigen::Matrix3d& R_enu_from_ned);
CameraYawPitchRoll YprFromCameraRotation(const Eigen::Matrix3d& R_cam_from_world,
                                         const Eigen::Matrix3d& R_enu_from_ned);

}  // namespace aerotri
