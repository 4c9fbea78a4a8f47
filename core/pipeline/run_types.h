#pragma once
// The value types of a stored pipeline run (run_store.h stores and loads them, run_codec.h
// encodes them, run_comparison.h compares two of them).
//
// A finished run as stored: its id, time, settings, report.json and the results the review
// needs (adjusted camera poses with their sigmas / covariances when computed, the sparse points
// with colour-able attributes, every image observation with its residual, the CP and GCP errors
// and the view selection the run matched on). The types are plain values: a StoredRun owns
// everything it holds and needs neither the project nor the workspace afterwards (exports,
// export.h, work from a StoredRun alone).
//
// Frames and conventions (DESIGN.md §3):
//  - world: the project's ENU computation frame, metres, around StoredRun::origin; the map CRS
//    is StoredRun::crs (geo::Georeference(crs, origin) converts, as the run did);
//  - poses: x_cam = R_cam_from_world (X - C), camera x right, y down, z forward;
//  - pixels: x right, y down, (0,0) = centre of the top-left pixel;
//  - residual = predicted - measured (projection of the adjusted point minus the measured pixel,
//    pixels), as in evaluation.h; control errors = adjusted/triangulated - known (metres, ENU).
//
// Indices: StoredRun::cameras[i] is the project's image i at the time of the run (names are
// stored; match by name when the project has changed since). StoredResidual::point indexes
// StoredRun::points; StoredControlError::point too. StoredViewPair::i/j index
// StoredSelection::image_names (= the project's images at the time of the selection).

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/adjust/block.h"
#include "core/camera/intrinsics.h"
#include "core/camera/mounting.h"
#include "core/camera/pose.h"
#include "core/geo/geodesy.h"
#include "core/selection/selection.h"

namespace aerotri::pipeline {

struct RunOptions;  // run.h

// One line of the run list (cheap: read without the bulky data).
struct RunInfo {
  int64_t id = 0;       // workspace id (0: not stored yet)
  std::string created;  // UTC, ISO 8601
  std::string label;    // operator's name for the run (may be empty)
  std::string project;  // project file of the run
  std::string matcher;  // matching method ("flann-kdtree", ..., or the test-only source)
  std::string scene;    // "plane" | "dem"
  bool matching_from_truth = false;  // test-only correspondences
  int images = 0;
  int points = 0, observations = 0;  // active tie points / their active observations
  int outliers_removed = 0;
  double reprojection_rms_px = 0;
  double sigma0 = 0;
  size_t check_points = 0;
  double cp_rmse_horizontal_m = 0, cp_rmse_vertical_m = 0;
  double total_time_s = 0;
};

struct StoredSensor {
  std::string id;
  Intrinsics intrinsics;                            // adjusted (= project values when held fixed)
  std::array<bool, kIntrinsicsParams> estimated{};  // per intrinsics.h parameter index
};

struct StoredCamera {
  std::string name;              // image name
  int sensor = 0;                // index into StoredRun::sensors
  bool adjusted = false;         // false: the image had no measured pose and took no part
  Pose pose;                     // adjusted pose, ENU (meaningless when !adjusted)
  std::optional<Pose> measured;  // from GPS/INS through the prior mounting
  double time = 0;               // exposure time, seconds
  int group = -1;                // image group (strip / flight) index, -1 = none
  // Precision (when computed; a-posteriori if PrecisionOptions::scale_by_sigma0).
  std::optional<Eigen::Matrix3d> cov_C;         // m^2, world ENU
  std::optional<Eigen::Matrix3d> cov_rotation;  // rad^2, of the angle-axis vector
  std::optional<Eigen::Vector3d> sigma_C_m;     // E N U
  std::optional<Eigen::Vector3d> sigma_rotation_deg;
};

struct StoredPoint {
  Eigen::Vector3d X = Eigen::Vector3d::Zero();  // ENU, metres (last estimate, also if removed)
  adjust::PointKind kind = adjust::PointKind::kTie;
  std::string id;        // control point id (empty for tie points)
  bool active = true;    // false: removed as outlier / check point not triangulated
  int track_length = 0;  // active observations (images that see the point)
  double mean_error_px = std::numeric_limits<double>::quiet_NaN();  // mean |residual| over
                                                                    // them; NaN when none
};

struct StoredResidual {
  int camera = -1;                                     // index into StoredRun::cameras
  int point = -1;                                      // index into StoredRun::points
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();     // measured, pixels
  Eigen::Vector2d residual = Eigen::Vector2d::Zero();  // predicted - measured; NaN: behind cam
  double sigma_px = 1.0;
  adjust::PointKind kind = adjust::PointKind::kTie;  // tie / gcp / cp
  bool inlier = true;  // the observation and its point are active (false: removed outlier)
  double norm() const { return residual.norm(); }
};

struct StoredControlError {
  int point = -1;  // index into StoredRun::points
  adjust::PointKind kind = adjust::PointKind::kCheck;
  std::string id;
  int observations = 0;
  Eigen::Vector3d known = Eigen::Vector3d::Zero();  // surveyed, ENU
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  // triangulated - known, metres ENU
  // Predicted sigma of `error`, metres: the point's own (covariance) with the survey sigma.
  std::optional<Eigen::Vector3d> sigma;
  std::optional<Eigen::Matrix3d> covariance;  // of the triangulated point, m^2 (check points)
};

struct StoredViewPair {
  int i = 0, j = 0;  // indices into StoredSelection::image_names, i < j
  double overlap = 0, overlap_ij = 0, overlap_ji = 0;                 // O_ij and its two directions
  double angle_deg = 0;                                               // alpha_ij
  selection::PairReason reason = selection::PairReason::kThresholds;  // why it was selected
};

struct StoredSelection {
  std::string scene;                          // "plane" | "dem"
  std::string created;                        // UTC, ISO 8601 (empty before it was stored)
  std::vector<std::string> image_names;       // all project images at selection time
  std::vector<char> has_camera;               // per image: took part (had a measured pose)
  double min_overlap = 0, max_angle_deg = 0;  // the thresholds used
  size_t candidates = 0;                      // box-intersecting pairs examined
  double plane_z = 0;                         // ENU z of the ground plane (scene "plane")
  size_t dem_faces = 0;                       // TIN faces (scene "dem")
  std::vector<StoredViewPair> pairs;          // selected pairs, sorted by (i, j)
};

// How the adjustment went (the report.json keys are in StoredRun::report; these are the details
// the review shows besides them).
struct StoredOutlierRound {
  int round = 0;  // 1-based
  int removed_reprojection = 0, removed_scene = 0;
  double rms_px = 0;  // reprojection RMS after this round's adjustment
  int iterations = 0;
  double sigma0 = 0;
};
struct StoredAdjustment {
  std::string termination, solver;  // Ceres' message and linear solver of the last adjustment
  bool usable = false;
  int iterations = 0;
  double sigma0 = 0, initial_cost = 0, final_cost = 0, time_s = 0;
  std::vector<StoredOutlierRound> rounds;
  bool precision_available = false;
  std::string precision_message;  // why not, or which datum was used
  std::optional<Eigen::Vector3d> sigma_lever_arm_m, sigma_boresight_deg;
  std::vector<Eigen::Vector3d> sigma_gps_bias_m;  // per estimated bias
};

struct StoredRun {
  RunInfo info;
  // RunOptionsToJson of the run plus the project's "features", "selection" and "matching"
  // settings sections (what produced the matches).
  nlohmann::ordered_json settings;
  nlohmann::ordered_json report;  // report.json (ReportToJson)
  std::string crs;                // project CRS (PROJ definition as in the project file)
  geo::Geodetic origin;           // ENU origin
  std::vector<StoredSensor> sensors;
  std::vector<StoredCamera> cameras;
  Mounting mounting;                        // adjusted (lever arms, boresight)
  std::vector<Eigen::Vector3d> gps_bias_m;  // per block / flight, world metres
  std::vector<StoredPoint> points;          // tie points and control points (Block order)
  std::vector<StoredResidual> residuals;    // every image observation (Block order)
  std::vector<StoredControlError> check_points, gcps;
  std::optional<StoredSelection> selection;  // the view selection the run matched on
  StoredAdjustment adjustment;

  // The settings as RunOptions (RunOptionsFromJson; other sections ignored).
  RunOptions Options() const;
};

}  // namespace aerotri::pipeline
