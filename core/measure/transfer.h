#pragma once
// Measuring one control point in every image where it is predicted (issue 18): target
// detection near the prediction (core/measure/targets.h) and/or least-squares matching
// (core/measure/lsm.h) from a reference observation, each result through named quality gates.
//
// Rectification (own code): the search window of a target image is resampled into the
// reference image's geometry through the scene plane at the point (the plane through X with
// normal n: the DEM's tangent plane or the horizontal plane): a reference pixel's ray is cut
// with the plane and the 3-D point projected into the target camera, both through the full
// camera models (the plane-induced homography, lens distortion included). Perspective and scale
// differences between the views are thus gone and LSM starts from the identity. The matched
// reference-frame position is mapped back the same way; its covariance is propagated with the
// map's Jacobian J: Cov = J (Cov_lsm + sigma_ref^2 I) J^T, so the reference's own error counts.
//
// Reference for LSM: the given reference observations (placed by the operator), the one with
// the smallest sigma; without one (mode kBoth) the detection with the smallest sigma.
// Frames: world = project ENU, pixels as DESIGN.md §3.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/measure/lsm.h"
#include "core/measure/patch.h"
#include "core/measure/targets.h"
#include "core/sfm/point_suggestion.h"

namespace aerotri::measure {

enum class Mode { kDetect, kLsm, kBoth };
const char* ToString(Mode m);  // "detect" | "lsm" | "both"

// Why an image has (or has no) measurement. Every value but kMeasured is a rejection.
enum class Status {
  kMeasured,
  kOutsideImage,       // the prediction falls outside the image
  kAtBorder,           // the patch would cross the image border
  kTextureless,        // the patch's grey-value spread is below min_texture
  kSaturated,          // too many pixels at black or white
  kNoTarget,           // detection found no signal (detail says why)
  kLowCorrelation,     // LSM correlation below min_correlation
  kLsmSigma,           // LSM sigma above max_sigma_px
  kLsmIterations,      // LSM needed more than max_iterations
  kLsmFailed,          // LSM diverged or was singular (detail says why)
  kFarFromPrediction,  // farther from the prediction than max_prediction_sigmas
  kNoReference,        // LSM without any reference observation
  kReadFailed,         // the image window could not be read (detail says why)
};
const char* ToString(Status s);  // "measured", "outside-image", "at-border", ...

struct Prediction {
  int camera = -1;                                             // index into the cameras
  Eigen::Vector2d px = Eigen::Vector2d::Zero();                // predicted pixel
  double sigma_px = std::numeric_limits<double>::quiet_NaN();  // NaN: unknown
};

struct Reference {
  int camera = -1;
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  double sigma_px = 0.5;
};

struct MeasureOptions {
  Mode mode = Mode::kBoth;
  TargetOptions target;      // kind, contrast, model sigma (search radius: see below)
  double target_size_m = 0;  // ground size of the signal; gives expected_size_px; 0 = unknown
  // A square of known size is fitted as a model (target_model.h); point_samples as there.
  int point_samples = 0;
  // LSM with both patches smoothed by a 1 px Gaussian: on the demo survey's 1 m GSD texture the
  // unsmoothed iteration diverges from a start 1-2 px off.
  LsmOptions lsm{.smooth_sigma_px = 1.0};
  int search_margin_px = 10;  // LSM: rectified search patch = template + this margin
  // Gates.
  double min_correlation = 0.8;
  double max_sigma_px = 0.5;  // LSM / detection sigma (sqrt(trace / 2))
  int max_iterations = 20;
  double max_prediction_sigmas = 4;  // distance gate; also the detection search radius
  // Floor of the prediction sigma and cap of the search radius, as angles seen from the camera
  // (pixels = f tan(angle)): the poses err by angles (attitude noise, an unknown boresight),
  // so the pixels they cost grow with the focal length. 0.06 deg is 2.9 px on the demo survey
  // (f 2780 px) and 14 px on its 128 MP frames (f 13475 px), where the unestimated 0.1 deg
  // boresight puts the prediction 15-23 px off.
  double min_prediction_sigma_deg = 0.06;
  double max_search_radius_deg = 0.8;
  double min_texture = 3;               // grey-value standard deviation of the patch
  double max_saturated_fraction = 0.3;  // pixels at <= 0.5 or >= 254.5

  std::vector<std::string> Check() const;
};

struct ImageMeasurement {
  int camera = -1;
  Status status = Status::kNoTarget;
  std::string detail;  // the gate's numbers or the failure
  std::string source;  // "auto-target" | "auto-lsm" when measured
  Eigen::Vector2d predicted = Eigen::Vector2d::Zero();
  Eigen::Vector2d px = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double sigma_px = std::numeric_limits<double>::quiet_NaN();     // sqrt(trace / 2)
  double correlation = std::numeric_limits<double>::quiet_NaN();  // LSM only
  int iterations = 0;                                             // LSM only
  // LSM: the target image's patch rectified into the reference geometry (image coordinates of
  // the reference image), the template's size centred on the matched pixel (on the reference
  // pixel when LSM failed): the GUI's thumbnail beside the reference patch. Empty otherwise.
  GrayPatch rectified;
};

// Reads the image pixels x0 .. x0 + w - 1, y0 .. y0 + h - 1 of camera `camera` (inside the
// image: the caller checks). Throws on I/O problems (reported as kReadFailed); a Cancelled it
// throws (core/util/error.h) ends MeasurePoint, so a reader that checks the job's Progress
// stops the measurement between two windows.
using WindowReader = std::function<GrayPatch(int camera, int x0, int y0, int w, int h)>;

// Measures the point X (ENU, on the plane with unit normal `normal`) in every predicted image.
// One result per prediction, in their order. Never throws on image content (only the reader's
// Cancelled passes through).
std::vector<ImageMeasurement> MeasurePoint(const std::vector<sfm::SuggestionCamera>& cameras,
                                           const Eigen::Vector3d& X, const Eigen::Vector3d& normal,
                                           const std::vector<Prediction>& predictions,
                                           const std::vector<Reference>& references,
                                           const WindowReader& read, const MeasureOptions& options);

// The map of reference pixels to target pixels through the plane (see the header comment);
// nullopt when the ray misses the plane or the point is behind the target camera.
std::optional<Eigen::Vector2d> TransferThroughPlane(const sfm::SuggestionCamera& from,
                                                    const sfm::SuggestionCamera& to,
                                                    const Eigen::Vector3d& X,
                                                    const Eigen::Vector3d& normal,
                                                    const Eigen::Vector2d& px);

}  // namespace aerotri::measure
