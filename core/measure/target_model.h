#pragma once
// Model-based fit of a square control-point target of known ground size (our own code; the
// coarse search is OpenCV's matchTemplate). For signals only a few pixels wide, where blob
// centroids fail (the generator's 1.5 m squares at 1 m GSD are 1.5 px): the signal as
// core/synth paints it (a white square of side s, a black centre dot of diameter s / 5 and a
// black square surround of side 2 s, axis-aligned in ENU) is mapped into the image by the local
// affine map A = d(pixel) / d(ground east, north) at the point, integrated over each pixel
// (sub x sub samples with a soft edge, so the model is continuous in the shift), and fitted as
//   g(x) = b f_background(x - t) + d f_black(x - t) + w f_white(x - t)
// over the window: the shift t and the three grey levels b, d, w, by Gauss-Newton (numeric
// derivatives in t) from the best matchTemplate peak near the prediction. The background under
// the pattern's edge is treated as noise. Covariance sigma0^2 [(J^T J)^-1]_tt.
//
// Cost: a big signal (surround half width >= 16 px, as on 100 MP frames) is found and fitted
// first on the pyramid level where it is ~8 px (k x k means of the linearised grey values, which
// the area model integrates as on the full level), then at full resolution from there with few
// subsamples. Pixels whose coverage cannot change over the centres a step tries are summed once
// (exactly); only the edge band is evaluated per centre.

#include <Eigen/Core>

#include "core/measure/patch.h"
#include "core/measure/targets.h"

namespace aerotri::measure {

struct SquareModelOptions {
  double size_m = 1.5;  // side of the white square, metres
  int subsamples = 8;   // per pixel axis (area integration)
  int max_iterations = 20;
  double search_radius_px = 6;
  double min_contrast = 20;  // white - black, grey values (linear when srgb)
  // The grey values are sRGB-encoded (8-bit camera output): linearised before the fit, so
  // partly covered pixels mix the levels in proportion to their coverage.
  bool srgb = true;
  // > 0: the sensor samples each pixel at point_samples x point_samples points (a renderer's
  // supersampling, core/synth: 2) instead of integrating over it. The Gauss-Newton solution
  // (area model) is then refined by a grid search (0.02 px steps, +-0.3 px) with that
  // point-sampled model, whose residual is piecewise constant in the shift: the centre of the
  // positions within 1e-6 of the smallest residual is taken, and their spread (a uniform
  // distribution over that plateau) is added to the covariance.
  int point_samples = 0;
};

// window: the image around `predicted`; A: image pixels per metre east / north (2x2).
TargetDetection FitSquareTarget(const GrayPatch& window, const Eigen::Vector2d& predicted,
                                const Eigen::Matrix2d& A, const SquareModelOptions& options);

}  // namespace aerotri::measure
