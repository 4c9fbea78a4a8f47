#pragma once
// Importers that fill a Project from the files operators have (DESIGN.md §4, issue #2):
//  - an image list CSV with positions and attitudes in any CRS,
//  - GPS positions from the EXIF tags of JPEG/TIFF images,
//  - a control point CSV (id, type gcp|cp, x y z, sigma),
//  - OpenDroneMap's gcp_list.txt (CRS line, then x y z px py image [id]),
//  - image sizes (GDAL, header only).
// Every importer rejects bad input with an InputError naming file, line and field
// ("poses.csv:7: column 'lat': 'nan' is not a finite number"): missing columns, empty or
// non-finite numbers, unknown CRS, duplicate ids, images that are not in the project.
// Heights are labelled, never guessed: a CSV's heights are whatever its CRS says (EPSG:4326 is
// 2D: heights pass through unchanged and are taken as ellipsoidal; use EPSG:4326+5773 for heights
// above the EGM96 geoid), EXIF GPSAltitude is above sea level and read as EGM96.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/project/project.h"
#include "core/util/progress.h"

namespace aerotri {

// ---------------------------------------------------------------- image list CSV with poses

enum class AttitudeConvention {
  kAuto,              // whichever attitude columns the header has (none: positions only)
  kRollPitchHeading,  // roll, pitch, heading (alias yaw) of the INS against local NED
  kOmegaPhiKappa,     // omega, phi, kappa of the camera against the file CRS's grid axes
  // roll, pitch, yaw (alias heading) of the CAMERA as drones give them (OpenDroneMap's
  // odm_lla_rpy.csv, DJI gimbal angles): yaw from true north, pitch 0 = nadir, 90 = horizon
  // (DJI GimbalPitchDegree + 90); core/camera/attitude.h CameraYawPitchRoll. Converted on
  // reading to the camera's omega/phi/kappa (source "csv-ypr-camera"): a gimbal reports the
  // camera itself, not a rigidly mounted INS, so the prior must not go through the INS mounting.
  kCameraYawPitchRoll,
};
// "auto", "rpy" | "rph" | "ypr", "opk", "ypr-camera" | "gimbal" | "odm". Throws InputError
// naming the value otherwise.
AttitudeConvention ParseAttitudeConvention(const std::string& text);

struct PoseCsvOptions {
  // CRS of the coordinates in the file: EPSG code, PROJ string or shorthand (wgs84, egm96,
  // utm33n, ...). Required.
  std::string crs;
  // Which attitude columns to read; an explicit convention requires its three columns.
  AttitudeConvention attitude = AttitudeConvention::kAuto;
  // Sigmas for rows without sigma columns: metres (x, y, z) and degrees (per angle).
  Eigen::Vector3d default_sigma_m{3.0, 3.0, 5.0};
  Eigen::Vector3d default_sigma_deg{0.5, 0.5, 1.0};
  // The same for camera yaw/pitch/roll (roll, pitch, yaw): a drone gimbal's angles
  // (derive_attitude.h DeriveAttitudeOptions::gimbal_sigma_deg explains the values).
  Eigen::Vector3d default_camera_ypr_sigma_deg{2.0, 2.0, 3.0};

  std::vector<std::string> Check() const;
};

// One CSV row.
struct PoseRecord {
  int line = 0;      // line in the file
  std::string name;  // image name as written (with or without extension)
  std::optional<double> time;
  std::string group, sensor;  // empty when the column is absent
  GpsFix gps;                 // in PoseTable::crs
  std::optional<AttitudeFix> attitude;
};

struct PoseTable {
  std::string file;
  std::string crs;  // CRS of the positions (and grid of omega/phi/kappa)
  std::vector<PoseRecord> rows;
};

// Reads an image list. Columns by header name (case-insensitive):
//   name | image | filename | file | label              required
//   x | easting | east | lon | longitude | long         required (GIS order: x = easting/lon)
//   y | northing | north | lat | latitude               required
//   z | h | height | alt | altitude | elevation         required
//   roll, pitch, heading | yaw   /   omega, phi, kappa  degrees (camera yaw/pitch/roll with
//                                  AttitudeConvention::kCameraYawPitchRoll: roll, pitch, yaw)
//   sigma (all three axes) | sigma_xy + sigma_z | sigma_x, sigma_y, sigma_z     metres
//   sigma_deg | sigma_roll, sigma_pitch, sigma_heading | sigma_omega, ...        degrees
//   time | t | gps_time,  group | strip | flight,  sensor | camera
// Separators ',', ';' or tab. Throws InputError naming file, line and column.
PoseTable ReadPoseCsv(const std::filesystem::path& file, const PoseCsvOptions& options);

// Transforms positions to `to_crs` (geo::CrsTransform) and re-expresses omega/phi/kappa against
// the grid axes of `to_crs` (meridian convergence differs between CRS); roll/pitch/heading are
// against local NED and do not change. Throws InputError "file:line: ..." for a point outside
// the CRS's domain.
void TransformPoses(PoseTable& table, const std::string& to_crs);

// Sets gps/attitude/time (and group/sensor when given) of the project's images from the rows,
// matching names exactly or, failing that, by file stem ("IMG_1" matches "IMG_1.tif"). Rows must
// already be in the project CRS. Throws InputError "file:line: image 'X' not found" for rows
// naming no image, and for two rows naming the same image. Returns the number of images set.
int ApplyPoses(const PoseTable& table, Project& project);

// The default project CRS (DESIGN.md §3): the WGS84 UTM zone of the mean of `points` (given in
// `crs`), with ellipsoidal heights. Throws InputError if `points` is empty.
std::string BlockUtmCrs(const std::vector<Eigen::Vector3d>& points, const std::string& crs);

// ---------------------------------------------------------------- EXIF GPS

// The GPS position in an image's EXIF tags (GPSLatitude/Ref, GPSLongitude/Ref,
// GPSAltitude/Ref).
struct ExifGps {
  double lat_deg = 0.0, lon_deg = 0.0;
  // Altitude above mean sea level (EXIF 2.3: GPSAltitude, Ref 1 = below sea level), read as
  // EGM96 orthometric height. nullopt when the tag is absent.
  std::optional<double> altitude_msl;
};
// nullopt if the image has no GPS latitude/longitude. Throws InputError naming the file and tag
// if the file cannot be read or a tag is malformed.
std::optional<ExifGps> ReadExifGps(const std::filesystem::path& image);

// The text of one EXIF tag by its EXIF name ("DateTimeOriginal", "SubSecTimeOriginal", "Make"),
// trimmed; read like ReadExifGps (exiv2, else GDAL's EXIF_* metadata, so it works for the
// JPEG-in-TIFF frames GDAL wrote). nullopt when the tag is absent. Throws InputError naming the
// file if it is missing or unreadable.
std::optional<std::string> ReadExifTagText(const std::filesystem::path& image,
                                           const std::string& tag);

// Focal-length tags of an image's EXIF. Read with exiv2 and, where exiv2 finds no EXIF (a TIFF
// written by GDAL keeps it in its GDAL_METADATA tag), from GDAL's EXIF_* metadata; the same
// holds for ReadExifGps.
struct ExifFocal {
  std::optional<double> f_mm;       // FocalLength
  std::optional<double> px_per_mm;  // FocalPlaneXResolution / FocalPlaneResolutionUnit
  std::optional<double> f_px;       // f_mm * px_per_mm: pixels of the camera's own image size
  std::optional<double> f_35mm_mm;  // FocalLengthIn35mmFilm
  std::optional<int> exif_width, exif_height;  // PixelXDimension, PixelYDimension
  std::string make, model;                     // Make, Model (trimmed)
};
ExifFocal ReadExifFocal(const std::filesystem::path& image);

struct ImageSize;  // image files section below

// A focal length in pixels and the rule that gave it (for the log).
struct FocalFromExif {
  double f_px = 0.0;
  std::string rule;
};
// The focal length in pixels of an image stored at `size`, by the first rule that applies:
//  1. FocalLength x FocalPlaneXResolution, scaled by stored / camera long side when the frame
//     was resized after capture (camera size: PixelX/YDimension, else the focal-plane
//     resolution times the known sensor width);
//  2. FocalLengthIn35mmFilm as the diagonal field of view of a 36 x 24 mm frame:
//     f_px = f35 * hypot(width, height) / hypot(36, 24) (see the comment in the code for why
//     the diagonal and not the width);
//  3. FocalLength / KnownSensorWidthMm(Make, Model) x the stored long side.
// nullopt when none applies.
std::optional<FocalFromExif> FocalLengthFromExif(const ExifFocal& exif, const ImageSize& size);
// Sensor width in mm (the long side) of common survey cameras by EXIF Make and Model
// (case-insensitive), e.g. DJI FC6310R -> 13.2; nullopt for cameras not in the table.
std::optional<double> KnownSensorWidthMm(const std::string& make, const std::string& model);

// Sets the GPS of every project image that has none from its EXIF, transformed from
// EPSG:4326+5773 (lat, lon, EGM96 height) to the project CRS; images without EXIF altitude are
// skipped with a warning (a height cannot be guessed). Returns the number of images set.
int ImportExifGps(Project& project, const Eigen::Vector3d& sigma_m, Progress& progress);

// ---------------------------------------------------------------- control points

struct ControlImportOptions {
  // CRS of the file's coordinates for the CSV format; empty = the project CRS. (gcp_list.txt
  // names its own CRS in the first line.)
  std::string crs;
  // Sigma for rows without sigma columns, metres.
  Eigen::Vector3d default_sigma{0.02, 0.02, 0.03};
  // gcp_list.txt pixel coordinates: true if (0,0) is the top-left CORNER of the image (as in
  // ODM / WebODM's GCP interface), shifted by -0.5 px to Aerotri's pixel-centre convention.
  bool odm_pixel_origin_corner = true;
  // Observation sigma for gcp_list.txt rows, pixels.
  double odm_sigma_px = 1.0;

  std::vector<std::string> Check() const;
};

// Control point CSV: columns id | name | label, type (gcp | cp), x/easting/lon, y/northing/lat,
// z/h/height, and optionally sigma | sigma_xy + sigma_z | sigma_x, sigma_y, sigma_z (metres).
// Coordinates are transformed to project.crs. Throws InputError for duplicate ids (also against
// the project's points) and bad rows, naming file, line and column.
std::vector<ControlPoint> ReadControlCsv(const std::filesystem::path& file, const Project& project,
                                         const ControlImportOptions& options = {});

// OpenDroneMap gcp_list.txt: first line the CRS (EPSG:xxxx, a +proj string, or "WGS84 UTM 33N"),
// then whitespace-separated lines "x y z px py image [id [extra...]]". Lines with the same id
// (or, without an id, the same x y z) are observations of one GCP. Every point is a GCP.
// Observations must name project images. Coordinates are transformed to project.crs.
std::vector<ControlPoint> ReadOdmGcpList(const std::filesystem::path& file, const Project& project,
                                         const ControlImportOptions& options = {});
// The CRS definition of a gcp_list.txt header line ("WGS84 UTM 33N" -> "EPSG:32633").
std::string OdmCrsLine(const std::string& line);

// Either format: gcp_list.txt when the first non-empty line is a CRS definition, else CSV.
std::vector<ControlPoint> ReadControlFile(const std::filesystem::path& file, const Project& project,
                                          const ControlImportOptions& options = {});

// ---------------------------------------------------------------- image files

struct ImageSize {
  int width = 0, height = 0;
};
// Width and height in pixels from the file header (GDAL; no pixel data is read). Throws
// InputError naming the file if GDAL cannot open it as a raster.
ImageSize ReadImageSize(const std::filesystem::path& image);

// Image files (tif, tiff, jpg, jpeg, png; any case) directly in `dir`, sorted by name.
std::vector<std::filesystem::path> ListImageFiles(const std::filesystem::path& dir);

}  // namespace aerotri
