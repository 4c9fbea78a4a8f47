#pragma once
// Attitude priors from the data when the pose files hold none (the common UAV case: a DJI
// block has EXIF GPS and XMP gimbal angles, no INS file).
//
// Every prior is a CAMERA attitude (core/camera/attitude.h CameraYawPitchRoll), stored as the
// camera's omega/phi/kappa in the project CRS with AttitudeFix::source naming where it came from.
// Why omega/phi/kappa and not roll/pitch/heading: a gimbal (and a heading guessed from the flight
// path) describes the camera itself, not an INS rigidly bolted to it. As omega/phi/kappa the
// prior enters the adjustment as the camera rotation (core/pipeline/stages.cc turns it into an
// "INS" observation through the prior mounting, R_world_from_ins = R_world_from_cam *
// R_cam_from_ins), so it is right whatever nominal mounting the project holds, and an estimated
// boresight then means "constant offset of the gimbal's angles", which is what a gimbal has.
// The sigmas are applied about the camera head axes (image top, image right, viewing direction),
// i.e. they are (roll, pitch, yaw).
//
// Sources, in the order they are tried for an image with GPS and no attitude:
//  1. XMP of the image file (ReadXmpAttitude): the camera's own angles, when the drone wrote them.
//  2. "strip-heading": the direction of flight between neighbouring exposures (StripHeadingsDeg),
//     image top along the flight, and a nadir camera (or DeriveAttitudeOptions::strip_pitch_deg).
//     This assumes the drone turns with its route (DJI mapping missions do by default); a drone
//     that flies sideways or with a fixed heading needs the attitude given explicitly.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/attitude.h"
#include "core/project/project.h"
#include "core/util/progress.h"

namespace aerotri {

// The attitude in an image's XMP, converted to CameraYawPitchRoll. Tags and their conventions:
//  - DJI (and Hasselblad on DJI drones), namespace http://www.dji.com/drone-dji/1.0/:
//    Xmp.drone-dji.GimbalYawDegree / GimbalPitchDegree / GimbalRollDegree: the camera; yaw
//    from true north clockwise, pitch 0 = horizon, -90 = nadir (so pitch + 90), roll as is.
//    Source "xmp-dji". Without gimbal tags, FlightYawDegree / FlightPitchDegree /
//    FlightRollDegree (the aircraft, aerospace signs) for a camera fixed nadir under it: source
//    "xmp-dji-flight".
//  - Parrot Anafi, namespace http://www.parrot.com/drone-parrot/1.0/: Xmp.drone-parrot.
//    CameraYawDegree / CameraPitchDegree / CameraRollDegree, the DJI convention (pitch -90 =
//    nadir, so pitch + 90). Source "xmp-parrot".
//  - Pix4D camera namespace http://pix4d.com/camera/1.0/ (Parrot Sequoia, MicaSense RedEdge/
//    Altum, senseFly S.O.D.A.): Xmp.Camera.Yaw / Pitch / Roll in degrees, already camera yaw/
//    pitch/roll with pitch 0 = nadir (as OpenDroneMap reads them). senseFly writes roll with the
//    opposite sign (ODM negates it; the make is taken from Exif.Image.Make): source
//    "xmp-camera-sensefly", otherwise "xmp-camera". (MicaSense's DLS.Yaw/Pitch/Roll, radians,
//    are the light sensor's attitude and are not read.)
// Namespaces are matched by URI, so a file using another prefix for them is read too.
struct XmpAttitude {
  CameraYawPitchRoll ypr;
  std::string source;
};
// nullopt when the XMP holds none of these tags. Throws InputError naming the file and the tag
// when the file cannot be read or a tag is not a finite number of degrees in range.
std::optional<XmpAttitude> ReadXmpAttitude(const std::filesystem::path& image);

// Exposure time from EXIF DateTimeOriginal (+ SubSecTimeOriginal), seconds since 1970 of the
// camera's clock read as UTC (consistent within a block, which is all ordering needs). nullopt
// when absent or malformed; throws InputError naming the file if it cannot be read.
std::optional<double> ReadExifExposureTime(const std::filesystem::path& image);

struct DeriveAttitudeOptions {
  bool use_xmp = true;
  bool use_strip_heading = true;
  // Camera pitch of strip-heading priors: 0 = nadir; an oblique camera's stated gimbal pitch
  // (0..90, the CameraYawPitchRoll convention).
  double strip_pitch_deg = 0.0;
  // Sigmas (roll, pitch, yaw), degrees:
  //  - gimbal (xmp-dji, xmp-parrot): the gimbal levels the camera with its own IMU to well
  //    under 1 deg, but the angles are those the gimbal commanded/read at the trigger, and yaw
  //    rests on the aircraft's magnetometer + GNSS fusion (compass errors of a few degrees are
  //    common near steel and power lines). On the real DJI FC6310R block the gimbal priors
  //    differ from OpenDroneMap's adjusted orientation by 0.8-1.4 deg and from OpenSfM's by
  //    0.5-1.3 deg (tests/unit/test_project_attitude.cc): 2-3 deg covers that with margin.
  Eigen::Vector3d gimbal_sigma_deg{2.0, 2.0, 3.0};
  //  - the aircraft attitude of a fixed camera (xmp-dji-flight): the camera's mount on the
  //    airframe is not known to better than a few degrees.
  Eigen::Vector3d flight_sigma_deg{5.0, 5.0, 5.0};
  //  - Xmp.Camera.* (fixed multispectral cameras, senseFly): the autopilot's IMU, not a gimbal.
  Eigen::Vector3d camera_xmp_sigma_deg{3.0, 3.0, 5.0};
  //  - strip heading: a multirotor tilts 5-15 deg into wind and acceleration (a gimbal takes
  //    most of it out; a fixed camera does not) and crabs up to ~10 deg against crosswind, so
  //    the track is not the heading.
  Eigen::Vector3d strip_sigma_deg{5.0, 5.0, 15.0};
  // A change of flight direction at an exposure above this is a turn: the exposure takes the
  // direction towards its nearer neighbour instead of the mean of both.
  double turn_deg = 30.0;
  // Neighbours closer than this (horizontally) say nothing about the direction (hovering,
  // duplicates); farther than max_gap_factor x the median spacing, they are another strip.
  double min_baseline_m = 0.5;
  double max_gap_factor = 5.0;
  // Exposures further apart in time are another strip (mapping drones trigger every 2-5 s; a
  // pause of half a minute is a turn, a new flight or a hand-picked frame).
  double max_time_gap_s = 30.0;

  std::vector<std::string> Check() const;
};

// Direction of flight at each exposure of one strip sequence, in degrees clockwise from the
// second axis (north) of `en` (horizontal east/north positions in exposure order); nullopt for
// an exposure with no usable neighbour. Interior exposures take the direction from the previous
// to the next exposure; strip ends and exposures next to a gap take the direction of their one
// usable neighbour; an exposure at a turn (change of direction above turn_deg) takes the
// direction of the leg that runs straight through it (the side whose next step continues that
// direction), and where that does not decide, of its nearer neighbour.
// With `times` (seconds, same order), a step longer than max_time_gap_s is a gap too.
std::vector<std::optional<double>> StripHeadingsDeg(const std::vector<Eigen::Vector2d>& en,
                                                    const DeriveAttitudeOptions& options,
                                                    const std::vector<double>* times = nullptr);

struct DerivedAttitudes {
  std::map<std::string, int> by_source;  // source -> images that got a prior from it
  std::vector<std::string> without;      // images with GPS still without attitude
};

// Sets an attitude prior on every image that has finite GPS and no attitude, from XMP and then
// from the strip heading. Strip sequences: images of one Image::group (all images when groups
// are empty), ordered by exposure time when every image of the group has one (Image::time, else
// EXIF DateTimeOriginal of every image file), else by name.
// Logs how many images got which prior. Throws InputError for bad options or an unreadable image
// (naming the file).
DerivedAttitudes DeriveMissingAttitudes(Project& project, const DeriveAttitudeOptions& options,
                                        Progress& progress);

}  // namespace aerotri
