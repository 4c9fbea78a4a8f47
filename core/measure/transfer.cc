#include "core/measure/transfer.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "core/camera/pose.h"
#include "core/measure/target_model.h"
#include "core/util/error.h"

namespace aerotri::measure {

const char* ToString(Mode m) {
  switch (m) {
    case Mode::kDetect:
      return "detect";
    case Mode::kLsm:
      return "lsm";
    case Mode::kBoth:
      return "both";
  }
  return "?";
}

const char* ToString(Status s) {
  switch (s) {
    case Status::kMeasured:
      return "measured";
    case Status::kOutsideImage:
      return "outside-image";
    case Status::kAtBorder:
      return "at-border";
    case Status::kTextureless:
      return "textureless";
    case Status::kSaturated:
      return "saturated";
    case Status::kNoTarget:
      return "no-target";
    case Status::kLowCorrelation:
      return "low-correlation";
    case Status::kLsmSigma:
      return "lsm-sigma";
    case Status::kLsmIterations:
      return "lsm-iterations";
    case Status::kLsmFailed:
      return "lsm-failed";
    case Status::kFarFromPrediction:
      return "far-from-prediction";
    case Status::kNoReference:
      return "no-reference";
    case Status::kReadFailed:
      return "read-failed";
  }
  return "?";
}

std::vector<std::string> MeasureOptions::Check() const {
  std::vector<std::string> p;
  if (lsm.half_size < 2) p.push_back("lsm half_size must be >= 2");
  if (search_margin_px < 1) p.push_back("search_margin_px must be >= 1");
  if (!(max_prediction_sigmas > 0)) p.push_back("max_prediction_sigmas must be > 0");
  if (!(min_prediction_sigma_deg > 0)) p.push_back("min_prediction_sigma_deg must be > 0");
  if (!(max_sigma_px > 0)) p.push_back("max_sigma_px must be > 0");
  if (!(max_search_radius_deg > 0 && max_search_radius_deg < 45))
    p.push_back("max_search_radius_deg must be in (0, 45)");
  return p;
}

std::optional<Eigen::Vector2d> TransferThroughPlane(const sfm::SuggestionCamera& from,
                                                    const sfm::SuggestionCamera& to,
                                                    const Eigen::Vector3d& X,
                                                    const Eigen::Vector3d& normal,
                                                    const Eigen::Vector2d& px) {
  const Eigen::Vector3d d = PixelRay(from.intrinsics, from.pose, px);
  const double den = normal.dot(d);
  if (std::fabs(den) < 1e-12) return std::nullopt;
  const double s = normal.dot(X - from.pose.C) / den;
  if (!(s > 0)) return std::nullopt;
  return ProjectPoint(to.intrinsics, to.pose, from.pose.C + s * d);
}

namespace {

double SigmaOf(const Eigen::Matrix2d& cov) {
  return std::sqrt(0.5 * cov.trace());
}

struct Context {
  const std::vector<sfm::SuggestionCamera>& cameras;
  const Eigen::Vector3d& X;
  const Eigen::Vector3d& normal;
  const WindowReader& read;
  const MeasureOptions& o;
};

// Reads a square window of half size `half` around `centre`; kAtBorder when it would cross the
// image border, kReadFailed on I/O errors.
std::optional<GrayPatch> ReadWindow(const Context& ctx, int camera, const Eigen::Vector2d& centre,
                                    int half, ImageMeasurement& m) {
  const Intrinsics& k = ctx.cameras[size_t(camera)].intrinsics;
  const int x0 = int(std::lround(centre.x())) - half, y0 = int(std::lround(centre.y())) - half;
  const int n = 2 * half + 1;
  if (x0 < 0 || y0 < 0 || x0 + n > k.width || y0 + n > k.height) {
    m.status = Status::kAtBorder;
    char b[96];
    std::snprintf(b, sizeof b, "a %dx%d px patch at (%.1f, %.1f) crosses the image border", n, n,
                  centre.x(), centre.y());
    m.detail = b;
    return std::nullopt;
  }
  try {
    return ctx.read(camera, x0, y0, n, n);
  } catch (const Cancelled&) {
    throw;  // the operator's stop, not a property of this image
  } catch (const std::exception& e) {
    m.status = Status::kReadFailed;
    m.detail = e.what();
    return std::nullopt;
  }
}

// The texture and saturation gates on a patch; false (with the status set) when one rejects it.
bool PatchUsable(const GrayPatch& p, const MeasureOptions& o, ImageMeasurement& m) {
  const PatchStats s = Stats(p);
  char b[96];
  if (s.saturated_fraction > o.max_saturated_fraction) {
    m.status = Status::kSaturated;
    std::snprintf(b, sizeof b, "%.0f %% of the patch is black or white (max %.0f %%)",
                  100 * s.saturated_fraction, 100 * o.max_saturated_fraction);
    m.detail = b;
    return false;
  }
  if (s.stddev < o.min_texture) {
    m.status = Status::kTextureless;
    std::snprintf(b, sizeof b, "grey-value spread %.2f (min %.2f)", s.stddev, o.min_texture);
    m.detail = b;
    return false;
  }
  return true;
}

// An angle seen from camera `camera` in pixels.
double AnglePx(const Context& ctx, int camera, double deg) {
  return ctx.cameras[size_t(camera)].intrinsics.f * std::tan(deg * M_PI / 180.0);
}

double PredictionSigma(const Context& ctx, const Prediction& p) {
  const double floor = AnglePx(ctx, p.camera, ctx.o.min_prediction_sigma_deg);
  return std::isfinite(p.sigma_px) ? std::max(p.sigma_px, floor) : floor;
}

double SearchRadius(const Context& ctx, const Prediction& p) {
  return std::min(AnglePx(ctx, p.camera, ctx.o.max_search_radius_deg),
                  ctx.o.max_prediction_sigmas * PredictionSigma(ctx, p));
}

// The distance gate and the sigma gate on a finished measurement.
// own_sigma: the match's own sigma (without the reference's), for the sigma gate.
void FinalGates(const Context& ctx, const Prediction& p, double own_sigma, ImageMeasurement& m) {
  const MeasureOptions& o = ctx.o;
  char b[128];
  const double d = (m.px - p.px).norm(), s = PredictionSigma(ctx, p);
  if (d > o.max_prediction_sigmas * s) {
    m.status = Status::kFarFromPrediction;
    std::snprintf(b, sizeof b, "%.2f px from the prediction = %.1f sigma (max %.1f)", d, d / s,
                  o.max_prediction_sigmas);
    m.detail = b;
  } else if (!(own_sigma <= o.max_sigma_px)) {
    m.status = m.source == "auto-lsm" ? Status::kLsmSigma : Status::kNoTarget;
    std::snprintf(b, sizeof b, "sigma %.3f px (max %.3f)", own_sigma, o.max_sigma_px);
    m.detail = b;
  } else {
    m.status = Status::kMeasured;
  }
}

// The expected signal size in pixels in one image: target_size_m over the ground sample
// distance at X.
double ExpectedSizePx(const Context& ctx, int camera) {
  if (!(ctx.o.target_size_m > 0)) return 0;
  const sfm::SuggestionCamera& c = ctx.cameras[size_t(camera)];
  const double depth = c.pose.WorldToCamera(ctx.X).z();
  return depth > 0 ? ctx.o.target_size_m * c.intrinsics.f / depth : 0;
}

// The square of known size: the model fit (target_model.h); otherwise the blob or corner
// detector (targets.h).
TargetDetection DetectOne(const Context& ctx, const Prediction& p, const GrayPatch& w,
                          const TargetOptions& t) {
  if (t.kind != TargetKind::kSquare || !(ctx.o.target_size_m > 0)) return DetectTarget(w, p.px, t);
  const sfm::SuggestionCamera& c = ctx.cameras[size_t(p.camera)];
  const auto J = sfm::ProjectionJacobian(c.intrinsics, c.pose, ctx.X);
  if (!J) {
    TargetDetection out;
    out.failure = "the point is behind the camera";
    return out;
  }
  SquareModelOptions so;
  so.size_m = ctx.o.target_size_m;
  so.search_radius_px = t.search_radius_px;
  so.min_contrast = t.min_contrast;
  so.point_samples = ctx.o.point_samples;
  TargetDetection d = FitSquareTarget(w, p.px, J->leftCols<2>(), so);
  d.covariance += t.square_model_sigma_px * t.square_model_sigma_px * Eigen::Matrix2d::Identity();
  return d;
}

void Detect(const Context& ctx, const Prediction& p, ImageMeasurement& m) {
  TargetOptions t = ctx.o.target;
  t.search_radius_px = SearchRadius(ctx, p);
  t.expected_size_px = ExpectedSizePx(ctx, p.camera);
  const int half = int(std::ceil(t.search_radius_px + std::max(4.0, 1.5 * t.expected_size_px)));
  const std::optional<GrayPatch> w = ReadWindow(ctx, p.camera, p.px, half, m);
  if (!w) return;
  if (!PatchUsable(*w, ctx.o, m)) return;
  const TargetDetection d = DetectOne(ctx, p, *w, t);
  if (!d.found) {
    m.status = Status::kNoTarget;
    m.detail = d.failure;
    return;
  }
  m.correlation = d.correlation;
  if (d.correlation < ctx.o.min_correlation) {
    m.status = Status::kLowCorrelation;
    char b[96];
    std::snprintf(b, sizeof b, "target model correlation %.3f (min %.3f)", d.correlation,
                  ctx.o.min_correlation);
    m.detail = b;
    return;
  }
  m.source = "auto-target";
  m.px = d.px;
  m.covariance = d.covariance;
  m.sigma_px = SigmaOf(d.covariance);
  FinalGates(ctx, p, m.sigma_px, m);
}

// The reference frame patch (template + margin) of the target image, resampled through the
// plane; the Jacobian of the map at the reference point goes to *J.
std::optional<GrayPatch> Rectify(const Context& ctx, const Reference& ref, const Prediction& p,
                                 ImageMeasurement& m, Eigen::Matrix2d* J) {
  const sfm::SuggestionCamera &from = ctx.cameras[size_t(ref.camera)],
                              &to = ctx.cameras[size_t(p.camera)];
  const int half = ctx.o.lsm.half_size + ctx.o.search_margin_px;
  const int cx = int(std::lround(ref.px.x())), cy = int(std::lround(ref.px.y()));
  GrayPatch rect(cx - half, cy - half, 2 * half + 1, 2 * half + 1);
  std::vector<Eigen::Vector2d> mapped(rect.data.size());
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int j = 0; j < rect.height; ++j)
    for (int i = 0; i < rect.width; ++i) {
      const auto q = TransferThroughPlane(from, to, ctx.X, ctx.normal,
                                          Eigen::Vector2d(rect.x0 + i, rect.y0 + j));
      if (!q) {
        m.status = Status::kLsmFailed;
        m.detail = "the rectifying plane does not map the reference patch into this image";
        return std::nullopt;
      }
      mapped[size_t(j) * size_t(rect.width) + size_t(i)] = *q;
      lo = lo.cwiseMin(*q), hi = hi.cwiseMax(*q);
    }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const int whalf = int(std::ceil(0.5 * (hi - lo).maxCoeff())) + 3;
  const std::optional<GrayPatch> w = ReadWindow(ctx, p.camera, centre, whalf, m);
  if (!w || !PatchUsable(*w, ctx.o, m)) return std::nullopt;
  for (size_t k = 0; k < mapped.size(); ++k) {
    double g;
    if (!w->Sample(mapped[k].x(), mapped[k].y(), &g)) {
      m.status = Status::kAtBorder;
      m.detail = "the rectified patch leaves the read window";
      return std::nullopt;
    }
    rect.data[k] = float(g);
  }
  // Jacobian of the plane map at the reference point (central differences, 0.5 px).
  const auto f = [&](double dx, double dy) {
    return TransferThroughPlane(from, to, ctx.X, ctx.normal, ref.px + Eigen::Vector2d(dx, dy));
  };
  const auto xp = f(0.5, 0), xm = f(-0.5, 0), yp = f(0, 0.5), ym = f(0, -0.5);
  if (!xp || !xm || !yp || !ym) return std::nullopt;
  J->col(0) = *xp - *xm;
  J->col(1) = *yp - *ym;
  return rect;
}

void Match(const Context& ctx, const Reference& ref, const GrayPatch& ref_patch,
           const Prediction& p, ImageMeasurement& m) {
  Eigen::Matrix2d J;
  const std::optional<GrayPatch> rect = Rectify(ctx, ref, p, m, &J);
  if (!rect) return;
  LsmOptions lo = ctx.o.lsm;
  lo.max_iterations = std::max(lo.max_iterations, ctx.o.max_iterations + 1);
  const int radius = ctx.o.search_margin_px - 2;
  const Eigen::Vector2d start = CoarseShift(ref_patch, ref.px, *rect, lo.half_size, radius);
  lo.max_shift_px = radius + 1.5;
  const LsmResult r = MatchLsm(ref_patch, ref.px, *rect, lo, start);
  {
    // The thumbnail: the template-sized part of the rectified patch around the match.
    const Eigen::Vector2d c = r.ok && r.position.allFinite() ? r.position : ref.px;
    const int n = 2 * lo.half_size + 1;
    const int x0 = std::clamp(int(std::lround(c.x())) - lo.half_size, rect->x0,
                              rect->x0 + rect->width - n),
              y0 = std::clamp(int(std::lround(c.y())) - lo.half_size, rect->y0,
                              rect->y0 + rect->height - n);
    m.rectified = GrayPatch(x0, y0, n, n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        m.rectified.at(i, j) = rect->at(x0 - rect->x0 + i, y0 - rect->y0 + j);
  }

  m.iterations = r.iterations;
  m.correlation = r.correlation;
  char b[128];
  if (!r.ok) {
    m.status = r.iterations >= lo.max_iterations ? Status::kLsmIterations : Status::kLsmFailed;
    m.detail = r.failure;
    return;
  }
  const auto q = TransferThroughPlane(ctx.cameras[size_t(ref.camera)],
                                      ctx.cameras[size_t(p.camera)], ctx.X, ctx.normal, r.position);
  if (!q) {
    m.status = Status::kLsmFailed;
    m.detail = "the matched point does not map into this image";
    return;
  }
  m.source = "auto-lsm";
  m.px = *q;
  m.covariance = J * (r.covariance + ref.sigma_px * ref.sigma_px * Eigen::Matrix2d::Identity()) *
                 J.transpose();
  m.sigma_px = SigmaOf(m.covariance);
  if (r.iterations > ctx.o.max_iterations) {
    m.status = Status::kLsmIterations;
    std::snprintf(b, sizeof b, "%d iterations (max %d)", r.iterations, ctx.o.max_iterations);
    m.detail = b;
  } else if (r.correlation < ctx.o.min_correlation) {
    m.status = Status::kLowCorrelation;
    std::snprintf(b, sizeof b, "correlation %.3f (min %.3f)", r.correlation, ctx.o.min_correlation);
    m.detail = b;
  } else {
    FinalGates(ctx, p, SigmaOf(J * r.covariance * J.transpose()), m);
  }
}

}  // namespace

std::vector<ImageMeasurement> MeasurePoint(const std::vector<sfm::SuggestionCamera>& cameras,
                                           const Eigen::Vector3d& X, const Eigen::Vector3d& normal,
                                           const std::vector<Prediction>& predictions,
                                           const std::vector<Reference>& references,
                                           const WindowReader& read,
                                           const MeasureOptions& options) {
  const Context ctx{cameras, X, normal, read, options};
  std::vector<ImageMeasurement> out(predictions.size());
  for (size_t i = 0; i < predictions.size(); ++i) {
    const Prediction& p = predictions[i];
    ImageMeasurement& m = out[i];
    m.camera = p.camera;
    m.predicted = p.px;
    const Intrinsics& k = cameras[size_t(p.camera)].intrinsics;
    if (!p.px.allFinite() || !k.Contains(p.px)) {
      m.status = Status::kOutsideImage;
      char b[96];
      std::snprintf(b, sizeof b, "predicted at (%.1f, %.1f) outside the %dx%d image", p.px.x(),
                    p.px.y(), k.width, k.height);
      m.detail = b;
      continue;
    }
    if (options.mode != Mode::kLsm) Detect(ctx, p, m);
  }
  if (options.mode == Mode::kDetect) return out;
  // The reference: the best placed observation, else the best detection.
  std::optional<Reference> ref;
  for (const Reference& r : references)
    if (!ref || r.sigma_px < ref->sigma_px) ref = r;
  if (!ref)
    for (const ImageMeasurement& m : out)
      if (m.status == Status::kMeasured && (!ref || m.sigma_px < ref->sigma_px))
        ref = Reference{m.camera, m.px, m.sigma_px};
  ImageMeasurement ref_read;
  std::optional<GrayPatch> ref_patch;
  if (ref) ref_patch = ReadWindow(ctx, ref->camera, ref->px, options.lsm.half_size + 2, ref_read);
  for (size_t i = 0; i < predictions.size(); ++i) {
    ImageMeasurement& m = out[i];
    if (m.status == Status::kMeasured || m.status == Status::kOutsideImage) continue;
    if (ref && ref->camera == m.camera) continue;
    if (!ref_patch) {
      if (options.mode == Mode::kLsm || m.status == Status::kNoTarget) {
        m.status = ref ? ref_read.status : Status::kNoReference;
        m.detail =
            ref ? "reference patch: " + ref_read.detail : "no reference observation to match from";
      }
      continue;
    }
    ImageMeasurement lsm = m;
    lsm.detail.clear();
    Match(ctx, *ref, *ref_patch, predictions[i], lsm);
    // A detection's rejection stays when LSM fails too, unless LSM was asked for alone.
    if (lsm.status == Status::kMeasured || options.mode == Mode::kLsm ||
        m.status == Status::kNoTarget)
      m = lsm;
  }
  return out;
}

}  // namespace aerotri::measure
