#pragma once
// Building a project headless from the importers (`aerotri-cli new`, DESIGN.md §5; the GUI's
// new-project dialog calls the same function).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/project/derive_attitude.h"
#include "core/project/importers.h"
#include "core/project/project.h"
#include "core/util/progress.h"

namespace aerotri {

struct NewProjectOptions {
  // Where the project will be saved; image/DEM paths are made relative to its folder.
  std::filesystem::path project_file;
  // Folder with the images (tif, tiff, jpg, jpeg, png), required.
  std::filesystem::path images_dir;
  // Image list CSV with positions/attitudes (ReadPoseCsv). Without it GPS comes from EXIF.
  std::optional<std::filesystem::path> poses_csv;
  std::string poses_crs;  // CRS of poses_csv, required with it
  AttitudeConvention attitude = AttitudeConvention::kAuto;
  // Sensor: focal length in pixels, or in mm together with the pixel pitch in micrometres.
  // Neither: taken from EXIF (FocalLength + FocalPlaneXResolution, else 35 mm equivalent).
  std::optional<double> f_px;
  std::optional<double> f_mm;
  std::optional<double> pixel_um;
  // Control points: CSV or gcp_list.txt (ReadControlFile); control_crs for the CSV format
  // (empty = the project CRS).
  std::optional<std::filesystem::path> control_file;
  std::string control_crs;
  // DEM raster and its vertical datum (required with it: heights are never guessed).
  std::optional<std::filesystem::path> dem;
  std::optional<DemRef::Vertical> dem_vertical;
  // Project CRS; empty = the WGS84 UTM zone of the block centre, ellipsoidal heights.
  std::string crs;
  // Height of the ground plane (project CRS heights, metres): the scene where there is no DEM
  // (project.json "ground_plane_height", DESIGN.md §4). nullopt: not set.
  std::optional<double> ground_plane_height;
  // Sigma of EXIF GPS positions (consumer receivers), metres.
  Eigen::Vector3d exif_sigma_m{5.0, 5.0, 10.0};
  // Attitude priors for images that have GPS but no attitude: XMP gimbal angles, else the
  // direction of flight (core/project/derive_attitude.h; each records its "source").
  bool derive_attitude = true;
  DeriveAttitudeOptions attitude_priors;

  std::vector<std::string> Check() const;
};

// Lists the images, reads their sizes (one sensor per distinct size: cam0, cam1, ...), imports
// poses (CSV or EXIF), control points and the DEM reference. Throws InputError (naming file,
// line and item) for bad input. The result has project.file = options.project_file and is not
// saved; the caller saves it (SaveProject) and may validate it first.
Project CreateProject(const NewProjectOptions& options, Progress& progress);

// The project with its image and DEM paths absolute (the project folder joined lexically), to
// validate it before its folder exists: "../images/a.tif" cannot be opened through a folder
// that does not exist yet.
Project WithAbsolutePaths(const Project& project);

}  // namespace aerotri
