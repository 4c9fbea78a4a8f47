#pragma once
// Accuracy evaluation of an adjusted block: reprojection statistics, residual patterns over the
// image (tiles, radial), check-point and GCP errors, histograms with Gauss and Laplace maximum
// likelihood fits. Pure functions over core/adjust types; the report (report.h) prints them.
//
// Units: pixels for reprojection, metres (world ENU: x east, y north, z up) for points.
// Residual convention: observed minus predicted is NOT used; everything is predicted - observed
// (projection of the adjusted point minus the measured pixel) and adjusted - known for points.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/adjust/block.h"
#include "core/adjust/bundle_adjuster.h"

namespace aerotri::pipeline {

struct Stats {
  size_t count = 0;
  double mean = 0, median = 0, std = 0;  // std: population (ML) standard deviation
  double min = 0, max = 0;
  double max_abs = 0;  // max |value|: the "max" of the report
  double rms = 0;
  // The sample standard error of the mean: the sample (n - 1) standard deviation / sqrt(n).
  // NaN for fewer than 2 values.
  double mean_standard_error = std::numeric_limits<double>::quiet_NaN();
};
Stats ComputeStats(std::vector<double> values);

// A mean error too far from zero to be noise: |mean| > kMeanBiasStandardErrors standard errors,
// on at least kMeanBiasMinPoints values (with fewer the standard error itself is too uncertain
// to test against). At 3 standard errors a zero-mean normal sample of 5 trips it in 4 % of the
// cases per axis (Student t, 4 degrees of freedom), of 12 in 1.2 %.
inline constexpr size_t kMeanBiasMinPoints = 5;
inline constexpr double kMeanBiasStandardErrors = 3.0;
//
// The sample standard error assumes independent errors. Check points share their cameras'
// errors (a block a few centimetres too high puts every CP too high), so their mean scatters
// more than that: when the adjustment's covariance gives the predicted sigma of the mean
// (adjust::Precision::cov_check_point_mean, with the survey errors), the yardstick is the
// larger of the two. A mean beyond it is more than the precision the report claims can explain.
struct MeanBias {
  int axis = 0;  // 0 x (east), 1 y (north), 2 z (up)
  double mean = 0, standard_error = 0;
  double predicted_sigma = std::numeric_limits<double>::quiet_NaN();  // of the mean; NaN: none
  size_t count = 0;
  double Yardstick() const {
    return std::isfinite(predicted_sigma) ? std::max(standard_error, predicted_sigma)
                                          : standard_error;
  }
  double Ratio() const { return std::abs(mean) / Yardstick(); }  // inf for a zero yardstick
};
// The axes (in x, y, z order) whose mean is significantly off zero; mean_predicted_sigma per
// axis when known (ControlEvaluation::mean_predicted_sigma).
std::vector<MeanBias> SignificantMeanBiases(
    const Stats& x, const Stats& y, const Stats& z,
    const std::optional<Eigen::Vector3d>& mean_predicted_sigma = std::nullopt);

// Histogram with the maximum-likelihood Gauss (mean, ML sigma) and Laplace (median, mean
// absolute deviation from the median) fits and their mean log-likelihoods per sample.
struct Histogram {
  double lo = 0, hi = 0, bin_width = 0;
  std::vector<size_t> counts;
  size_t total = 0;
  double gauss_mean = 0, gauss_sigma = 0, gauss_loglik = 0;
  double laplace_median = 0, laplace_b = 0, laplace_loglik = 0;
  // Expected count in a bin [a, b) under each fit (for plotting the curves).
  double GaussCount(double a, double b) const;
  double LaplaceCount(double a, double b) const;
};
// Bins symmetric around 0 up to the 99th percentile of |value| (outliers go to the end bins).
Histogram MakeHistogram(const std::vector<double>& values, int bins = 40);

struct TileResidual {
  int col = 0, row = 0;
  size_t count = 0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  // mean residual vector, pixels
};
struct RadialBin {
  double r_lo = 0, r_hi = 0;  // distance from the principal point, pixels
  size_t count = 0;
  double mean_dr = 0;  // mean radial component of the residual (+ outwards), pixels
  double rms_dr = 0;
};

struct ReprojectionEvaluation {
  size_t count = 0;
  Stats x, y;
  double rms = 0;              // sqrt(mean(dx^2 + dy^2))
  std::vector<double> dx, dy;  // every active tie observation (histograms)
  int tiles_x = 0, tiles_y = 0;
  std::vector<TileResidual> tiles;  // over all sensors, in fractions of the image size
  std::vector<RadialBin> radial;
};
// Active tie-point observations of active points.
ReprojectionEvaluation EvaluateReprojection(const adjust::Block& block, int tiles_x = 8,
                                            int tiles_y = 6, int radial_bins = 10);

// ---- Plot and table data shared by the GUI's Adjustment tab and report.html, so both show the
// same numbers.

// Residuals of one image over every active observation of an active point (tie points, GCPs
// and check points), pixels. Observations behind the camera are left out.
struct ImageResiduals {
  int camera = -1;          // index into Block::cameras
  size_t observations = 0;  // active observations with a residual
  size_t removed = 0;       // inactive observations or observations of inactive points
  double rms = 0, max = 0;  // of |r|; 0 without observations
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  // mean residual vector
};
// One entry per camera, worst RMS first (stable: camera order among equal RMS).
std::vector<ImageResiduals> EvaluateImages(const adjust::Block& block);

// The view limit of the residual scatter plot: the `quantile` of max(|dx|, |dy|) over the
// observations, so that a few outliers do not squash the cloud; 0 without values.
inline constexpr double kScatterClipQuantile = 0.995;
double ScatterLimit(const std::vector<double>& dx, const std::vector<double>& dy,
                    double quantile = kScatterClipQuantile);

// The magnification of an arrow plot: arrows are drawn `scale` times their value, in the
// plot's units per unit of the value; `longest` is the largest value drawn (0: none, scale 1).
struct ArrowScale {
  double longest = 0;
  double scale = 1;
};
// Mean residual per tile (EvaluateReprojection's tiles) drawn in image pixels of a
// width x height image: the longest mean spans kTileArrowFraction of the smaller tile side, so
// every arrow stays inside its tile.
inline constexpr double kTileArrowFraction = 0.45;
ArrowScale TileArrowScale(const ReprojectionEvaluation& e, double width, double height);
// Horizontal control-point errors drawn at their positions (plan view, metres): the longest
// error spans kPlanArrowFraction of the east extent of the positions (at least 1 m).
inline constexpr double kPlanArrowFraction = 0.12;
ArrowScale PlanArrowScale(const std::vector<Eigen::Vector2d>& positions,
                          const std::vector<Eigen::Vector2d>& errors);

struct PointError {
  std::string id;
  int observations = 0;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();  // triangulated - known, metres
  // Predicted sigma of `error`, metres per axis: the point's own sigma (check points: from the
  // adjustment's covariance; GCPs, re-intersected from the images: from the intersection with
  // the cameras fixed) combined with the survey sigma of the known coordinate
  // (adjust::Point::sigma), see EvaluateControl. nullopt when the point's own sigma is unknown.
  std::optional<Eigen::Vector3d> sigma;
};
struct ControlEvaluation {
  size_t count = 0;
  Stats x, y, z, norm;
  double rmse_horizontal = 0, rmse_vertical = 0;
  // RMS of the predicted sigmas over the points that have them (horizontal: sqrt(sx^2+sy^2)),
  // and per axis (x, y, z).
  std::optional<double> predicted_horizontal, predicted_vertical;
  std::optional<Eigen::Vector3d> predicted_sigma;
  // Predicted sigma of the mean error per axis (check points with a covariance): the errors the
  // points share through their cameras included, and the survey sigmas / n.
  std::optional<Eigen::Vector3d> mean_predicted_sigma;
  std::vector<PointError> points;
};
// Errors of the control points of one kind. Check points must have been triangulated
// (adjust::TriangulateCheckPoints); GCPs are re-intersected here from their image observations
// with the adjusted cameras, so their error shows the misfit rather than the fixed coordinate.
ControlEvaluation EvaluateControl(const adjust::Block& block, adjust::PointKind kind,
                                  const adjust::Precision* precision);

}  // namespace aerotri::pipeline
