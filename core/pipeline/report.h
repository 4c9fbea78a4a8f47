#pragma once
// The run report: report.json (DESIGN.md §6: those keys, plus added ones listed in ReportToJson),
// report.html (self-contained, tables + inline SVG plots) and cameras.csv (DESIGN.md §5).

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/stages.h"

namespace aerotri::pipeline {

struct Timings {
  std::optional<double> features, view_selection, matching;  // nullopt: stage not run
  double triangulation = 0, adjustment = 0, total = 0;       // seconds
};

struct RunReport {
  std::string project;  // project file
  int images = 0;
  Timings timings;
  // View selection (nullopt: not run).
  std::string scene;  // "plane" | "dem"
  std::optional<size_t> pairs;
  std::optional<double> min_overlap, max_angle_deg;
  std::optional<size_t> pairs_added_for_connectivity;  // of `pairs`, added by the connectivity rule
  // Matching.
  std::string matching_method;
  bool matching_from_truth = false;  // test-only correspondences, named in the report
  size_t correspondences_all = 0, correspondences_verified = 0;
  std::optional<double> prediction_before_median_px, prediction_after_median_px;
  TriangulationSummary triangulation;
  AdjustmentSummary adjustment;
  // Estimated systematic parameters.
  std::vector<Eigen::Vector3d> gps_bias_m;
  Eigen::Vector3d lever_arm_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d boresight_deg = Eigen::Vector3d::Zero();
  bool estimated_gps_bias = false, estimated_lever_arm = false, estimated_boresight = false;
  std::optional<GroundTruthEvaluation> ground_truth;
  std::optional<double> gsd_m;     // from truth.json, for the accuracy in GSD
  std::vector<std::string> notes;  // free text shown in the HTML (e.g. what did not run)
};

// A significant mean error (evaluation.h: SignificantMeanBiases) as one sentence naming `what`
// ("Check points"), the axis, the mean, how many standard errors it lies from zero, the
// standard error and the count.
std::string MeanBiasWarning(const std::string& what, const MeanBias& bias);
// Warnings computed from the report's numbers (not stored in `notes`): the significant mean
// errors of the check points and the re-intersected GCPs. report.html shows them beside the
// notes; the CLI prints them.
std::vector<std::string> ReportWarnings(const RunReport& report);

// The report.json document. Keys beyond DESIGN.md §6 (added, none renamed):
// view_selection.pairs_added_for_connectivity; in adjustment.check_points and adjustment.gcps:
// x/y/z.mean_standard_error (sample std / sqrt(n), null below 2 points), predicted_sigma_m
// ([x, y, z] RMS over the points, null without predictions), mean_predicted_sigma_m (the
// predicted sigma of the mean error per axis, shared camera errors included; check points with
// a covariance, else null) and points (per point: id, observations, error_m [x, y, z],
// predicted_sigma_m [x, y, z] or null).
nlohmann::ordered_json ReportToJson(const RunReport& report);
// The self-contained HTML page.
std::string ReportToHtml(const RunReport& report, const adjust::Block& block);
// cameras.csv: header name,x,y,z,omega,phi,kappa; adjusted centres in the project CRS (metres:
// 4 decimals; geographic: degrees with 9), omega/phi/kappa in degrees (9 decimals), from
// OpkFromCameraRotation with Georeference::R_enu_from_grid. Images without a pose are skipped.
std::string CamerasCsv(const PipelineState& state);

// Writes report.json, report.html and cameras.csv into dir (created if needed). Throws
// InputError naming the file when it cannot be written.
void WriteReport(const RunReport& report, const PipelineState& state,
                 const std::filesystem::path& dir);

}  // namespace aerotri::pipeline
