#pragma once
// Pipeline stages after matching (DESIGN.md §2): triangulation and adjustment.
//
// Each stage is `Summary run_X(const Project&, Workspace&, const XOptions&, PipelineState&,
// Progress&)`. PipelineState carries the in-memory results between the stages of one run (the
// block being adjusted, the scene surface, the truth) and what the run will store: these stages
// do not write the workspace themselves; their rows (tracks, stage log records) wait in
// PipelineState until SaveRun (run_store.h) writes them with the run in one transaction, so a
// run cancelled or failed at any stage after matching leaves the workspace as it was. A
// cancelled stage throws Cancelled and leaves the state unchanged.
//
// Frames: everything in the project's ENU computation frame (MakeGeoreference); the block's
// camera index is the project's image index.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/adjust/block.h"
#include "core/adjust/bundle_adjuster.h"
#include "core/adjust/scene.h"
#include "core/dem/surface.h"
#include "core/geo/georeference.h"
#include "core/pipeline/evaluation.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/truth.h"
#include "core/project/project.h"
#include "core/sfm/tracks.h"
#include "core/sfm/triangulation.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

// The scene kind of a run: the ground plane or the DEM (one enum for selection and pipeline).
using SceneKind = selection::SceneKind;

struct PipelineState {
  std::shared_ptr<const geo::Georeference> georef;  // shared: not copyable (PROJ handle)
  adjust::Block block;                              // cameras = project images (same order)
  std::vector<char> has_pose;                       // per image: a measured pose exists
  std::unique_ptr<adjust::SceneSurface> scene;      // the run's ProjectScene (ForAdjustment)
  std::string scene_kind;                           // "plane" | "dem"
  std::optional<Truth> truth;
  // Stored by SaveRun with the run: the tracks (nullopt: the correspondences name no stored
  // keypoints, e.g. test-only ones from truth; the workspace's tracks stay as they are) and the
  // stage log records (stage name, JSON statistics) for Workspace::AddRun.
  std::optional<std::vector<Workspace::Track>> tracks;
  std::vector<std::pair<std::string, std::string>> stage_log;
};

struct BlockOptions {
  bool use_gps = true;       // GPS antenna observations
  bool use_attitude = true;  // INS attitude observations
  // Override every image's GPS sigma (metres, E N U) / attitude sigma (degrees, per angle);
  // nullopt: each image's own sigma from the project.
  std::optional<Eigen::Vector3d> gps_sigma_m, attitude_sigma_deg;
  bool gps_bias_per_group = false;  // one GPS bias per image group (flight) instead of per block
  bool drift_per_group = false;     // one GPS drift per image group (strip)
  bool estimate_focal = false;      // intrinsics to estimate (all others fixed)
  bool estimate_principal_point = false;
  bool estimate_distortion = false;
  // Which distortion coefficients estimate_distortion frees, comma-separated from k1, k2, k3,
  // p1, p2 (a small block determines k1, k2 but not k3 or the tangential terms).
  std::string distortion_terms = "k1,k2,k3,p1,p2";

  std::vector<std::string> Check() const;
  // The intrinsics indices (kK1..kP2) of distortion_terms; nullopt for an unknown name.
  std::optional<std::vector<int>> DistortionIndices() const;
};

// Cameras (measured poses and priors), sensors, mounting and control points of a project.
// GCP/CP observations naming unknown images are InputErrors (validation should have caught them).
void InitialiseBlock(const Project& project, const BlockOptions& options, PipelineState& state);

struct TriangulationStageOptions {
  sfm::TrackOptions tracks;
  sfm::TriangulationOptions triangulation;
  double tie_sigma_px = 0.5;  // sigma of tie-point keypoints in the adjustment, pixels
  std::vector<std::string> Check() const;
};

struct TriangulationSummary {
  sfm::TrackStats tracks;
  size_t triangulated = 0;
  size_t rejected = 0;                     // tracks that failed triangulation
  std::vector<size_t> rejected_by_status;  // indexed by sfm::TriangulationStatus
  double mean_observations_per_point = 0;
  double time_s = 0;
};

// Tracks from the correspondences, triangulated with the measured poses; adds tie points and
// their observations to state.block. Puts the tracks into state.tracks (unless the
// correspondences come from truth: they name no stored keypoints) and its record into
// state.stage_log; the workspace is only read.
TriangulationSummary run_triangulation(const Project& project, Workspace& workspace,
                                       const Correspondences& correspondences,
                                       const TriangulationStageOptions& options,
                                       PipelineState& state, Progress& progress);

struct AdjustmentStageOptions {
  adjust::AdjustOptions adjust;
  adjust::OutlierOptions outliers;
  adjust::PrecisionOptions precision;
  bool compute_precision = true;
  adjust::VarianceComponentOptions variance_components;  // the tie sigma, estimated
  std::vector<std::string> Check() const;
};

struct AdjustmentSummary {
  adjust::OutlierLoopResult loop;
  adjust::VarianceComponentResult variance;
  adjust::Precision precision;
  ReprojectionEvaluation reprojection;
  ControlEvaluation check_points, gcps;
  int points = 0, observations = 0;  // active tie points / their active observations
  double time_s = 0;
};

// Appends its record to state.stage_log; the workspace is only read.
AdjustmentSummary run_adjustment(const Project& project, Workspace& workspace,
                                 const AdjustmentStageOptions& options, PipelineState& state,
                                 Progress& progress);

struct GroundTruthEvaluation {
  size_t cameras = 0, points = 0;
  double camera_position_rmse_m = 0;
  double camera_rotation_rmse_deg = 0;
  double point_rmse_m = 0;  // control points (GCPs re-intersected + CPs) against truth points
};
GroundTruthEvaluation EvaluateAgainstTruth(const Project& project, const PipelineState& state);

}  // namespace aerotri::pipeline
