#pragma once
// Synthetic aerial surveys with ground truth: `aerotri-cli synth` (DESIGN.md §5).
//
// GenerateSurvey() builds a scene, plans a flight, renders the images and simulates what an
// operator receives - GPS/INS with realistic errors, surveyed control points, manual image
// measurements and a coarse public DEM - and writes a project directory (DESIGN.md §4):
//   DIR/project.json     the project (SaveProject), what the pipeline may use
//   DIR/truth.json       the ground truth (never read by the pipeline, only by evaluation)
//   DIR/images/*.tif     rendered images (8-bit RGB, tiled TIFF)
//   DIR/dem/srtm90.tif   the "user DEM": 90 m posts, SRTM-like errors, no buildings, EGM96
//   DIR/truth/dtm.tif    the true bare-earth terrain, ellipsoidal heights (project CRS)
//   DIR/truth/dsm.tif    the true surface with buildings and trees, ellipsoidal heights
//
// Frames: everything is generated in the project's ENU frame (origin at the block centre on
// the ellipsoid, h = 0) and converted to the project CRS (default EPSG:32632, ellipsoidal
// heights) at output. truth.json uses the cameras.csv conventions (DESIGN.md §5): camera centres
// in the project CRS, omega/phi/kappa in degrees against the grid axes (core/camera/attitude.h).
//
// Measurements: the true antenna position and INS attitude are predicted from the true pose
// with the true mounting and GPS bias/drift (PredictNavMeasurement; bias per flight, drift per
// survey or per strip: NavErrorOptions), then noise of the chosen GNSS/INS grade is added
// (time-correlated: first-order Gauss-Markov). truth.json lists the bias of every flight
// ("gps_flights") and the drift of every strip ("gps_strips": index, first group, flight, t0,
// drift), and each camera's "strip" and "flight". The project carries the lever arms but
// neither the boresight nor the GPS bias: estimating them is the adjustment's job.
// MeasuredPose() of core/project inverts the same model, so with zero noise it returns the true
// pose up to the boresight and bias (tested).
//
// Determinism: the same options (seed included) give byte-identical files.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/mounting.h"
#include "core/synth/flight.h"
#include "core/synth/render.h"
#include "core/synth/scene.h"
#include "core/util/progress.h"

namespace aerotri::synth {

enum class NavGrade {
  kCaCode,         // stand-alone C/A code GPS, 4-6 m; MEMS-grade attitude
  kDgps,           // differential code GPS, 0.5-2 m
  kRtk,            // real-time kinematic, 0.1-0.3 m
  kPostProcessed,  // post-processed GNSS/INS (Applanix POS AV class), 0.05-0.3 m
};
const char* ToString(NavGrade g);
// "ca" | "dgps" | "rtk" | "ppk"; throws InputError listing the names otherwise.
NavGrade ParseNavGrade(const std::string& s);

// GNSS/INS error model (1 sigma). Position errors are time-correlated (Gauss-Markov).
struct NavErrorOptions {
  NavGrade grade = NavGrade::kPostProcessed;
  double sigma_horizontal_m = 0.1;      // per horizontal axis, metres
  double sigma_vertical_m = 0.15;       // metres
  double correlation_time_s = 30.0;     // of the position error, seconds (0 = white)
  double sigma_roll_pitch_deg = 0.005;  // degrees
  double sigma_heading_deg = 0.03;      // degrees
  double bias_sigma_m = 0.1;            // sigma of the constant GPS bias per axis, metres
  double drift_sigma_mps = 0.0;         // sigma of a linear GPS drift per axis, metres/second
  // The strips (cross strips last) are flown in this many flights of consecutive strips, as
  // equal in count as possible; each flight has its own bias (drawn with bias_sigma_m): a new
  // base station or ambiguity fix per take-off. 1: one bias for the survey.
  int flights = 1;
  // false: one drift for the survey, from its first exposure. true: each strip its own drift
  // (drawn with drift_sigma_mps), zero at the strip's first exposure - the GNSS solution
  // re-initialised in every turn; what the adjustment's drift per strip models.
  bool drift_per_strip = false;

  static NavErrorOptions Preset(NavGrade grade);
  std::vector<std::string> Check() const;
};

struct SurveyOptions {
  std::string preset = "custom";  // name written to truth.json
  uint64_t seed = 1;              // every random choice derives from this
  double scale = 0.25;            // rendered / full-resolution pixel count along each axis
  bool render_images = true;      // false: poses, control and DEM only (no images, no scene)

  // Location: the ENU origin (block centre) and the project CRS.
  double origin_lat_deg = 47.0, origin_lon_deg = 11.0;
  std::string crs = "EPSG:32632";

  SensorSpec sensor = LargeFormatFrameCamera();
  FlightPlanOptions flight;
  TerrainOptions terrain;
  SceneOptions scene;
  RenderOptions render;
  // A real DEM to use as the bare terrain instead of the procedural one (its vertical datum
  // given by dem_vertical: "egm96" or "ellipsoidal"). The block is centred on the DEM.
  std::string dem_file;
  std::string dem_vertical = "egm96";

  // True mounting. The project receives the lever arms, not the boresight.
  Mounting mounting;
  NavErrorOptions nav;

  int gcps = 5;                     // ground control points
  int cps = 6;                      // check points
  double target_size_m = 1.5;       // side of the white target square, metres
  double survey_sigma_h_m = 0.02;   // surveyed control point error per horizontal axis, metres
  double survey_sigma_v_m = 0.03;   // metres
  double click_sigma_min_px = 0.5;  // manual measurement noise range, pixels (per image)
  double click_sigma_max_px = 1.0;

  double user_dem_post_m = 90.0;          // posting of the user DEM, metres
  double user_dem_bias_m = 2.0;           // sigma of its constant vertical bias, metres
  double user_dem_sigma_m = 3.5;          // correlated vertical error, metres
  double user_dem_corr_length_m = 600.0;  // metres
  double user_dem_slope_factor = 4.0;     // additional error per unit slope (m per m/m)
  double truth_dem_cell_m = 2.0;          // posting of the written true DTM/DSM, metres

  std::vector<std::string> Check() const;
};

// The presets of `aerotri-cli synth --preset`: demo, mountain, oblique, block-10k.
std::vector<std::string> SurveyPresetNames();
// Throws InputError naming the preset and listing the known ones.
SurveyOptions SurveyPreset(const std::string& name);

struct SurveyReport {
  int images = 0;
  int rendered = 0;
  int observations = 0;
  double gsd_m = 0.0;  // rendered nadir GSD over the mean terrain, metres
  double flying_height_m = 0.0;
  size_t buildings = 0, trees = 0;
  double seconds_scene = 0, seconds_render = 0, seconds_total = 0;  // wall clock
  double cpu_seconds = 0;  // process CPU time (all threads) spent in GenerateSurvey
};

// Writes the survey into out_dir (created if missing; existing files are overwritten).
// Throws InputError for invalid options or an unwritable directory, Cancelled when asked to.
SurveyReport GenerateSurvey(const SurveyOptions& options, const std::filesystem::path& out_dir,
                            Progress& progress);

}  // namespace aerotri::synth
