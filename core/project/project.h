#pragma once
// The project model and its JSON file (DESIGN.md §4).
//
// A Project holds what the operator supplies: sensors, images with measured GPS/INS poses,
// control points with their image observations, an optional DEM and the stage settings. It is a
// plain value type; the GUI edits a copy through its undo stack, stages read it const.
//
// Frames and units:
//  - Map coordinates (GpsFix::xyz, ControlPoint::xyz) are in the project CRS (`crs`), in GIS axis
//    order: easting/northing/height or longitude/latitude/height (degrees). Heights follow the
//    CRS: ellipsoidal unless the CRS is compound with a vertical datum (e.g. EPSG:32633+5773).
//  - Sigmas are metres (also for a geographic CRS: they describe the position error on the
//    ground, not in degrees), attitude sigmas degrees, observation sigmas pixels.
//  - Pixel coordinates: x right, y down, (0,0) = centre of the top-left pixel.
//  - The computation frame is local ENU around MakeGeoreference(project).origin.
//
// Paths (Image::path, DemRef::path, truth) are stored relative to the project file's folder and
// resolved with Project::Resolve(). SaveProject rewrites them relative to the new location.
//
// Loading is strict about syntax and types (an unparseable file or a string where a number
// belongs throws InputError naming the file and the JSON path, e.g. "images[3].gps.x") but
// lenient about meaning: a null or NaN coordinate, a missing image file, an observation outside
// its image are loaded as they are and reported by ValidateProject (core/project/validation.h).

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/attitude.h"
#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/geo/georeference.h"

namespace aerotri {

inline constexpr int kProjectFormatVersion = 1;
inline constexpr const char* kProjectFormatName = "aerotri-project";

// A camera model shared by images. JSON: id, width, height, f_px, cx, cy, k1, k2, k3, p1, p2
// (+ skew, optional, default 0).
struct Sensor {
  std::string id;
  Intrinsics intrinsics;
  // Where the intrinsics come from: "" a calibration (given by the operator, or the
  // generator's), "exif" the nominal focal length of the image metadata with the lens distortion
  // unknown (`new` without --sensor). An "exif" sensor makes the run self-calibrate by default
  // (pipeline::ProjectDefaults). JSON "calibration", written only when not "".
  std::string calibration;
  bool Uncalibrated() const { return calibration == "exif"; }

  bool operator==(const Sensor&) const;
};

// A measured antenna position. Null/NaN coordinates are kept (NaN) so validation can name them.
struct GpsFix {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // project CRS, GIS order
  Eigen::Vector3d sigma{3.0, 3.0, 5.0};           // metres, (x, y, z) standard deviations

  bool IsFinite() const { return xyz.allFinite(); }
  bool operator==(const GpsFix&) const;
};

// A measured attitude in exactly one convention (core/camera/attitude.h):
//  - rph: INS roll/pitch/heading of the INS body against local NED at the exposure;
//  - opk: photogrammetric omega/phi/kappa of the camera against the map CRS grid axes.
// JSON "attitude": {"roll","pitch","heading","sigma_deg":[..]} or {"omega","phi","kappa",...},
// optionally with "source" (absent in older files, read as "").
// The adjustment applies sigma_deg about the INS body axes (x forward, y right, z down); for a
// camera attitude (opk) those are the camera head axes through the nominal mounting (image top,
// image right, viewing direction), so a drone prior's sigmas are (roll, pitch, yaw).
struct AttitudeFix {
  std::optional<RollPitchHeading> rph;
  std::optional<OmegaPhiKappa> opk;
  Eigen::Vector3d sigma_deg{0.5, 0.5, 1.0};  // degrees, per angle in the order given
  // Where the prior came from, for the report and `check` (core/project/derive_attitude.h):
  // "" (not recorded), "csv" (roll/pitch/heading or omega/phi/kappa columns as given),
  // "csv-ypr-camera" (camera yaw/pitch/roll columns, converted to omega/phi/kappa),
  // "xmp-dji", "xmp-dji-flight", "xmp-parrot", "xmp-camera", "xmp-camera-sensefly" (image XMP),
  // "strip-heading" (direction of flight between neighbouring exposures).
  std::string source;

  // The three angles in file order (roll, pitch, heading) or (omega, phi, kappa).
  Eigen::Vector3d Angles() const;
  bool operator==(const AttitudeFix&) const;
};

struct Image {
  std::string name;            // unique id, usually the file name
  std::string path;            // image file, relative to the project folder
  std::string sensor;          // Sensor::id
  std::string group;           // strip / flight / camera head; may be empty
  std::optional<double> time;  // exposure time, seconds (any epoch, consistent per project)
  std::optional<GpsFix> gps;
  std::optional<AttitudeFix> attitude;

  bool operator==(const Image&) const = default;
};

// One measurement of a control point in an image.
struct Observation {
  std::string image;                             // Image::name
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // pixels
  double sigma_px = 1.0;                         // pixels
  // Who placed it: "" (not recorded: older files, a manual click), "manual", "auto-target"
  // (target detection, core/measure) or "auto-lsm" (least-squares matching, core/measure).
  // `aerotri-cli measure` replaces only observations whose source starts with "auto-".
  std::string source;

  bool operator==(const Observation&) const;
};

enum class PointType {
  kGcp,  // ground control point: constrains the adjustment
  kCp,   // check point: only evaluated, never used in the adjustment
};
const char* ToString(PointType t);  // "gcp" | "cp"

struct ControlPoint {
  std::string id;
  PointType type = PointType::kGcp;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  // project CRS, GIS order
  Eigen::Vector3d sigma{0.02, 0.02, 0.03};        // metres
  std::vector<Observation> observations;

  bool operator==(const ControlPoint&) const;
};

struct DemRef {
  enum class Vertical {
    kEgm96,        // orthometric heights above the EGM96 geoid (SRTM, Copernicus GLO-30)
    kEllipsoidal,  // heights above the WGS84 ellipsoid
  };
  std::string path;  // raster file, relative to the project folder
  Vertical vertical = Vertical::kEgm96;

  bool operator==(const DemRef&) const = default;
};
const char* ToString(DemRef::Vertical v);  // "egm96" | "ellipsoidal"

struct Project {
  int version = kProjectFormatVersion;
  std::string crs;                      // project CRS (EPSG code or PROJ string)
  std::optional<geo::Geodetic> origin;  // ENU origin; default: see MakeGeoreference
  std::vector<Sensor> sensors;
  Mounting mounting;
  std::vector<Image> images;
  std::vector<ControlPoint> control_points;
  std::optional<DemRef> dem;
  std::optional<double> ground_plane_height;           // metres, project CRS heights
  nlohmann::json settings = nlohmann::json::object();  // every stage's options, by stage name
  std::optional<std::string> truth;  // truth.json of a synthetic survey, relative path

  // Where the project was loaded from / saved to. Empty for a project built in memory; relative
  // paths then resolve against the current directory.
  std::filesystem::path file;

  // Absolute-or-cwd-relative path of a path stored relative to the project folder. Absolute
  // inputs are returned unchanged.
  std::filesystem::path Resolve(const std::string& relative) const;
  std::filesystem::path dir() const;  // file.parent_path() (or "." when file is empty)

  // nullptr when absent. With duplicate ids the first match is returned (validation reports
  // duplicates).
  const Image* FindImage(const std::string& name) const;
  Image* FindImage(const std::string& name);
  const Sensor* FindSensor(const std::string& id) const;
  Sensor* FindSensor(const std::string& id);
  const ControlPoint* FindControlPoint(const std::string& id) const;
  ControlPoint* FindControlPoint(const std::string& id);

  // Compares the content (not `file`). A NaN equals a NaN in the same place, so a project with
  // null coordinates survives a save/load round trip equal to itself.
  bool operator==(const Project& other) const;
};

// Reads a project file. Throws InputError naming the file and the JSON path ("images[3].gps.x")
// for unparseable files (with the line number), wrong value types, missing required keys, or a
// newer format version. Unknown keys are logged as warnings (with the closest known key) and
// ignored. Sets Project::file to `path`.
Project LoadProject(const std::filesystem::path& path);
// Parses the JSON text of a project; `file` names it in messages and anchors relative paths.
Project ParseProject(const std::string& text, const std::filesystem::path& file);

// Writes the project atomically: a temporary file in the target folder, fsync, rename over the
// target. Image/DEM/truth paths are written relative to the new location: rebased from
// project.file's folder when it differs; kept as they are when project.file is empty (a project
// built in memory holds paths relative to where it will be saved). Absolute paths become
// relative when possible. Does not change project.file. Throws InputError if the folder is not
// writable.
void SaveProject(const Project& project, const std::filesystem::path& path);
// The JSON document SaveProject writes, with paths relative to `dir`.
nlohmann::ordered_json ProjectToJson(const Project& project, const std::filesystem::path& dir);

// The computation frame of a project: its CRS with the ENU origin from the file, or else the
// block centre (mean of the finite GPS positions, else of the control points) on the ellipsoid
// (h = 0). Throws InputError if the CRS is unknown or there is nothing to centre on.
geo::Georeference MakeGeoreference(const Project& project);
// The origin MakeGeoreference would use.
geo::Geodetic ProjectOrigin(const Project& project);

// Camera groups (rig, sweep camera: frames whose measured poses are mutually rigid), as an
// index per project image (-1 = none). Image::group also names strips and flights, which are
// not rigid, so a group counts only when every member has an exposure time and those span at
// most max_span_s.
std::vector<int> CameraGroupIndices(const Project& project, double max_span_s = 2.0);

// The measured camera pose in ENU implied by an image's GPS + attitude through the mounting
// model (camera/mounting.h):
//  - roll/pitch/heading: INS attitude against local NED (Georeference::R_enu_from_local_ned at
//    the antenna), lever arms and boresight applied by PoseFromNavMeasurement;
//  - omega/phi/kappa: already the camera attitude against the grid (R_enu_from_grid); the lever
//    arm is applied through R_cam_from_ins, the boresight is not (it is part of the OPK).
// nullopt without GPS or attitude or with non-finite values. Throws InputError if the position
// cannot be transformed.
std::optional<Pose> MeasuredPose(const Project& project, const Image& image,
                                 const geo::Georeference& georef);
// The measured antenna position in ENU; nullopt without finite GPS.
std::optional<Eigen::Vector3d> MeasuredAntennaEnu(const Image& image,
                                                  const geo::Georeference& georef);

}  // namespace aerotri
