#pragma once
// Detection of a painted control-point target near its predicted pixel, in one image window.
//
// Kinds (bright signal on a dark surround, as core/synth paints its squares; invert the window
// for dark-on-bright signals):
//  - kSquare, kCircle (disc or ring), kCross: OpenCV finds the blobs (Otsu threshold,
//    findContours); the blob whose centroid lies nearest the prediction within the search
//    radius, of a plausible size (expected_size_px, when given) and shape (kSquare: solidity of
//    its contour; kCircle: cv::fitEllipse axis ratio) is taken. Its centre is our own grey-value
//    weighted centroid over the blob's box widened by a margin, weights clamp((g - dark) /
//    (bright - dark), 0, 1): all three signals are point-symmetric, so the centroid is their
//    centre (a centre dot or a ring's hole keep it); for kCircle the ellipse fit gives the size.
//  - kCheckerboard: the strongest Shi-Tomasi corner within the radius (cv::goodFeaturesToTrack),
//    refined by cv::cornerSubPix.
// Precision (own code): the centroid's covariance propagated from the grey-value noise
// (estimated from the dark surround), the corner's from the Förstner structure tensor
// sigma_g^2 (sum grad grad^T)^-1; each combined with options.model_sigma_px^2 per axis (the
// rendering / perspective error of treating the projected signal as symmetric).

#include <Eigen/Core>
#include <limits>
#include <string>

#include "core/measure/patch.h"

namespace aerotri::measure {

enum class TargetKind { kSquare, kCircle, kCross, kCheckerboard };
const char* ToString(TargetKind k);  // "square" | "circle" | "cross" | "checkerboard"

struct TargetOptions {
  TargetKind kind = TargetKind::kSquare;
  double search_radius_px = 6;   // the centre must lie this close to the prediction
  double expected_size_px = 0;   // side / diameter / arm span of the signal; 0 = unknown
  double min_contrast = 20;      // bright - dark, grey values
  double model_sigma_px = 0.03;  // added in quadrature to the propagated sigma
  // The same for the model fit of a square of known size (target_model.h), whose propagated
  // sigma misses the local affine map's error, the ground texture under the pattern's edge and
  // the point-sampling plateau's edges. Measured against truth.json on the demo survey: RMS of
  // the normalised errors 0.62 (scale 0.2, 8 px targets) and 1.24 (scale 0.05, 2 px) with 0.03,
  // 0.82 and 1.35 with 0.02, 0.96 and 1.40 with 0.015.
  double square_model_sigma_px = 0.02;
};

struct TargetDetection {
  bool found = false;
  std::string failure;                           // why not, when !found
  Eigen::Vector2d px = Eigen::Vector2d::Zero();  // image pixels
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double size_px = 0;   // blob: sqrt(area); circle: mean ellipse diameter
  double contrast = 0;  // bright - dark, grey values
  double correlation = std::numeric_limits<double>::quiet_NaN();  // model fits: with the window
};

// `window` holds the image around `predicted` (image pixels). Never throws on image content.
TargetDetection DetectTarget(const GrayPatch& window, const Eigen::Vector2d& predicted,
                             const TargetOptions& options);

}  // namespace aerotri::measure
