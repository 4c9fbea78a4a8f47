#pragma once
// Two-view verification by a RANSAC fundamental matrix (OpenCV), and the epipolar helpers of
// guided matching.
//
// All coordinates are UNDISTORTED pixels (Intrinsics::UndistortPixel), so the pinhole epipolar
// geometry holds exactly even for lenses with Brown distortion. F maps image 1 to image 2:
// x2^T F x1 = 0 with homogeneous pixels x = (u, v, 1).
//
// Sampson error: the first-order approximation of the squared geometric (reprojection) error
// of a correspondence, in px^2, as computed by cv::sampsonDistance:
//   (x2^T F x1)^2 / ((F x1)_1^2 + (F x1)_2^2 + (F^T x2)_1^2 + (F^T x2)_2^2).
// The "Sampson error < 0.25 px" is this quantity, i.e. a geometric error of ~0.5 px.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

namespace aerotri::matching {

struct VerificationOptions {
  double max_sampson_px2 = 0.25;  // final inlier bound on the Sampson error, px^2
  double confidence = 0.9999;     // RANSAC confidence
  int max_iterations = 10000;     // RANSAC iterations
  int min_inliers = 15;           // fewer verified matches -> the pair is rejected
  bool use_usac = true;           // OpenCV USAC (MAGSAC++) instead of classic FM_RANSAC

  std::vector<std::string> Check() const;
};

double SampsonErrorPx2(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1,
                       const Eigen::Vector2d& x2);
// Distance (px) of x2 from the epipolar line F x1 in image 2.
double EpipolarDistance(const Eigen::Matrix3d& F, const Eigen::Vector2d& x1,
                        const Eigen::Vector2d& x2);

struct FundamentalResult {
  bool ok = false;  // an F was found with >= min_inliers inliers
  Eigen::Matrix3d F = Eigen::Matrix3d::Zero();
  std::vector<uint8_t> inliers;  // per input correspondence: Sampson < threshold
  size_t num_inliers = 0;
};

// RANSAC (threshold sqrt(max_sampson_px2) px) followed by the Sampson inlier test with the
// final F. Needs at least 8 correspondences (ok = false otherwise).
FundamentalResult EstimateFundamental(const std::vector<Eigen::Vector2d>& x1,
                                      const std::vector<Eigen::Vector2d>& x2,
                                      const VerificationOptions& options);

// Robust homography (OpenCV RANSAC, threshold px) from >= 4 correspondences.
std::optional<Eigen::Matrix3d> EstimateHomography(const std::vector<Eigen::Vector2d>& x1,
                                                  const std::vector<Eigen::Vector2d>& x2,
                                                  double threshold_px);

}  // namespace aerotri::matching
