#pragma once
// Area-based least-squares matching (LSM) of a reference patch into a search patch. Our own code
// (OpenCV has no LSM): Gauss-Newton on
//   g_ref(q) = r0 + r1 * g_search(c + t + M (q - c)) + noise,   M = I + [a11 a12; a21 a22],
// q the integer reference pixels within half_size of the centre c, g_search resampled
// bilinearly with central-difference gradients (GrayPatch::Sample). Unknowns: the shift t, the
// four affine terms (kAffine; none for kShift) and the radiometric gain r1 and offset r0. The
// two patches share one coordinate frame: the search patch has been rectified into the
// reference's geometry (core/measure/transfer.h), so the iteration starts from the identity
// (t = 0, M = I) and the matched position of c is c + t.
//
// Precision: sigma0^2 = sum(residual^2) / (n - unknowns) at the solution and
// Cov(t) = sigma0^2 [(J^T J)^-1]_tt (the 2x2 shift block), pixels^2 of the shared frame. This
// assumes independent noise per reference pixel; correlation is the normalised cross-correlation
// of the reference and the resampled search patch at the solution.

#include <Eigen/Core>
#include <string>

#include "core/measure/patch.h"

namespace aerotri::measure {

struct LsmOptions {
  enum class Geometry { kAffine, kShift };
  Geometry geometry = Geometry::kAffine;
  // > 0: both patches are smoothed by a Gaussian of this sigma first (wider convergence on fine
  // or aliased texture). The covariance is then scaled by 4 pi sigma^2, the number of pixels
  // the smoothing correlates (an approximation; the exact factor depends on the texture).
  double smooth_sigma_px = 0;
  int half_size = 7;           // template (2 half_size + 1)^2 pixels
  int max_iterations = 30;     // Gauss-Newton steps
  double converged_px = 1e-3;  // stop when the shift changes less (pixels)
  double max_shift_px = 5.0;   // give up when the shift runs further from the start
};

struct LsmResult {
  bool ok = false;      // converged within max_iterations with a usable solution
  std::string failure;  // why not, when !ok
  int iterations = 0;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // c + t, shared frame (pixels)
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double sigma0 = 0;       // grey values
  double correlation = 0;  // [-1, 1]
  double gain = 1, offset = 0;
  Eigen::Matrix2d affine = Eigen::Matrix2d::Identity();  // M
};

// c: the reference point (pixels of the shared frame); the template pixels (integers within
// half_size of round(c)) must lie inside `reference`. Never throws on image content.
// start: the initial shift t (e.g. from CoarseShift).
LsmResult MatchLsm(const GrayPatch& reference, const Eigen::Vector2d& c, const GrayPatch& search,
                   const LsmOptions& options = {},
                   const Eigen::Vector2d& start = Eigen::Vector2d::Zero());

// The integer shift t within +-radius that maximises the normalised cross-correlation of the
// template (the reference pixels within half_size of round(c)) with the search patch (OpenCV
// matchTemplate), for a start of MatchLsm beyond its convergence radius (about a pixel on
// fine texture). Zero when the patches are too small.
Eigen::Vector2d CoarseShift(const GrayPatch& reference, const Eigen::Vector2d& c,
                            const GrayPatch& search, int half_size, int radius);

}  // namespace aerotri::measure
