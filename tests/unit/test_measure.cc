// core/measure (issue 18): least-squares matching against a known affine + radiometric warp,
// its stated precision against the scatter over noise draws, target detection on rendered
// signals at known subpixel positions, the transfer through the scene plane between two
// cameras, and the quality gates (each rejection named, never a crash).

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "core/camera/pose.h"
#include "core/measure/lsm.h"
#include "core/measure/target_model.h"
#include "core/measure/targets.h"
#include "core/measure/transfer.h"
#include "core/util/error.h"

namespace aerotri::measure {
namespace {

// A band-limited texture: a sum of sinusoids with wavelengths of 6..16 px.
struct Texture {
  std::vector<Eigen::Vector4d> waves;  // kx, ky, phase, amplitude
  explicit Texture(uint32_t seed, double scale = 1.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> angle(0, 2 * M_PI), wl(6, 16), amp(8, 20);
    for (int i = 0; i < 12; ++i) {
      const double a = angle(rng), k = 2 * M_PI / (wl(rng) * scale);
      waves.emplace_back(k * std::cos(a), k * std::sin(a), angle(rng), amp(rng));
    }
  }
  double operator()(double x, double y) const {
    double v = 120;
    for (const auto& w : waves) v += w[3] * std::sin(w[0] * x + w[1] * y + w[2]);
    return v;
  }
};

GrayPatch Render(int x0, int y0, int n, const std::function<double(double, double)>& f,
                 double noise, std::mt19937& rng) {
  std::normal_distribution<double> g(0, noise);
  GrayPatch p(x0, y0, n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) p.at(i, j) = float(f(x0 + i, y0 + j) + (noise > 0 ? g(rng) : 0));
  return p;
}

// The reference texture and the search patch warped by search(c + t + A (q - c)) = r0 + r1 ref(q).
struct WarpCase {
  Eigen::Vector2d c{40.3, 39.6}, t{0.83, -0.41};
  Eigen::Matrix2d A;
  double r0 = 12, r1 = 0.8;
  WarpCase() { A << 1.06, 0.05, -0.04, 0.95; }
  double Search(const Texture& f, double x, double y) const {
    const Eigen::Vector2d q = c + A.inverse() * (Eigen::Vector2d(x, y) - c - t);
    return r0 + r1 * f(q.x(), q.y());
  }
};

TEST(Lsm, RecoversAffineWarpAndRadiometry) {
  const Texture f(7);
  const WarpCase w;
  std::mt19937 rng(1);
  const GrayPatch ref = Render(20, 20, 41, f, 1.0, rng);
  const GrayPatch search = Render(
      20, 20, 41, [&](double x, double y) { return w.Search(f, x, y); }, 1.0, rng);
  const LsmResult r = MatchLsm(ref, w.c, search);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_LT((r.position - (w.c + w.t)).norm(), 0.05);
  // Gain and offset of ref = r0' + r1' search: 1 / r1 and -r0 / r1 (the gain a little larger:
  // bilinear resampling damps the search patch's finest waves).
  EXPECT_NEAR(r.gain, 1 / w.r1, 0.06);
  EXPECT_NEAR(r.offset + r.gain * (w.r0 + w.r1 * 120), 120, 1.0);
  EXPECT_LT((r.affine - w.A).norm(), 0.02);
  EXPECT_GT(r.correlation, 0.99);
  EXPECT_LT(r.iterations, 15);
}

TEST(Lsm, StatedSigmaAgreesWithScatterOverNoiseDraws) {
  const Texture f(11);
  const WarpCase w;
  std::mt19937 rng(5);
  double chi2 = 0, max_err = 0;
  const int draws = 200;
  for (int k = 0; k < draws; ++k) {
    const GrayPatch ref = Render(20, 20, 41, f, 3.0, rng);
    const GrayPatch search = Render(
        20, 20, 41, [&](double x, double y) { return w.Search(f, x, y); }, 3.0, rng);
    const LsmResult r = MatchLsm(ref, w.c, search);
    ASSERT_TRUE(r.ok) << r.failure;
    const Eigen::Vector2d e = r.position - (w.c + w.t);
    chi2 += e.dot(r.covariance.ldlt().solve(e));
    max_err = std::max(max_err, e.norm());
  }
  // RMS of the normalised errors per axis (chi-square with 2 degrees of freedom / 2).
  const double rms = std::sqrt(chi2 / (2.0 * draws));
  std::printf("LSM: RMS of normalised errors %.3f, max error %.3f px over %d draws\n", rms, max_err,
              draws);
  EXPECT_GE(rms, 0.7);
  EXPECT_LE(rms, 1.4);
  EXPECT_LT(max_err, 0.2);
}

// Supersampled (8 x 8) rendering of an indicator: bright inside, dark outside.
GrayPatch RenderSignal(int n, const std::function<bool(double, double)>& inside, double noise,
                       std::mt19937& rng, double dark = 25, double bright = 215) {
  std::normal_distribution<double> g(0, noise);
  GrayPatch p(100, 200, n, n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      int hits = 0;
      for (int sj = 0; sj < 8; ++sj)
        for (int si = 0; si < 8; ++si)
          hits += inside(p.x0 + i + (si + 0.5) / 8 - 0.5, p.y0 + j + (sj + 0.5) / 8 - 0.5);
      p.at(i, j) = float(dark + (bright - dark) * hits / 64.0 + g(rng));
    }
  return p;
}

struct SignalCase {
  TargetKind kind;
  std::function<bool(double, double)> inside;  // in coordinates relative to the centre
  double size_px;
};

TEST(Targets, DetectsEachKindAtItsSubpixelCentre) {
  const std::vector<SignalCase> cases = {
      {TargetKind::kSquare,  // white square of 9 px, black centre dot, black surround
       [](double x, double y) {
         return std::max(std::fabs(x), std::fabs(y)) <= 4.5 && std::hypot(x, y) > 0.9;
       },
       9},
      {TargetKind::kCircle,  // ring: outer radius 6, inner 3
       [](double x, double y) {
         const double r = std::hypot(x, y);
         return r <= 6 && r >= 3;
       },
       12},
      {TargetKind::kCross,  // arms 15 px long, 3 px wide
       [](double x, double y) {
         return (std::fabs(x) <= 1.5 && std::fabs(y) <= 7.5) ||
                (std::fabs(y) <= 1.5 && std::fabs(x) <= 7.5);
       },
       15},
      {TargetKind::kCheckerboard,  // quadrants, rotated by 12 degrees
       [](double x, double y) {
         const double a = 12 * M_PI / 180, u = std::cos(a) * x + std::sin(a) * y,
                      v = -std::sin(a) * x + std::cos(a) * y;
         return (u > 0) == (v > 0);
       },
       20},
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> sub(-0.5, 0.5);
  for (const SignalCase& sc : cases)
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::Vector2d truth(130 + sub(rng), 230 + sub(rng));
      const GrayPatch w = RenderSignal(
          61, [&](double x, double y) { return sc.inside(x - truth.x(), y - truth.y()); }, 2.0,
          rng);
      TargetOptions o;
      o.kind = sc.kind;
      o.expected_size_px = sc.size_px;
      const Eigen::Vector2d predicted = truth + Eigen::Vector2d(1.7, -1.2);
      const TargetDetection d = DetectTarget(w, predicted, o);
      ASSERT_TRUE(d.found) << ToString(sc.kind) << ": " << d.failure;
      const double err = (d.px - truth).norm();
      std::printf("target %-12s error %.4f px, sigma %.4f px\n", ToString(sc.kind), err,
                  std::sqrt(0.5 * d.covariance.trace()));
      EXPECT_LT(err, 0.1) << ToString(sc.kind);
    }
}

// The generator's signal (white square of side s, black dot of diameter s / 5, black surround of
// side 2 s, axis-aligned on the ground) on a textured background, mapped into the image by
// pixel = truth + A ground, rendered sRGB-encoded as core/synth does: the linear mix of
// n x n point samples per pixel, then the sRGB curve, plus 1 grey value of noise.
GrayPatch RenderSquare(const GrayPatch& geometry, const Eigen::Vector2d& truth,
                       const Eigen::Matrix2d& A, double s, int samples, std::mt19937& rng) {
  const Texture bg(33);
  std::normal_distribution<double> noise(0, 1.0);
  const auto srgb = [](double l) {
    l = std::clamp(l, 0.0, 1.0);
    return 255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1 / 2.4) - 0.055);
  };
  const Eigen::Matrix2d Ainv = A.inverse();
  GrayPatch w = geometry;
  for (int j = 0; j < w.height; ++j)
    for (int i = 0; i < w.width; ++i) {
      double sum = 0;
      for (int sj = 0; sj < samples; ++sj)
        for (int si = 0; si < samples; ++si) {
          const double x = w.x0 + i + (si + 0.5) / samples - 0.5,
                       y = w.y0 + j + (sj + 0.5) / samples - 0.5;
          const Eigen::Vector2d g = Ainv * (Eigen::Vector2d(x, y) - truth);
          const double dx = std::fabs(g.x()), dy = std::fabs(g.y());
          double v = 0.3 + (bg(x, y) - 120) / 2000;  // background reflectance 0.3 +- 0.1
          if (std::max(dx, dy) <= s) v = 0.04;
          if (std::max(dx, dy) <= 0.5 * s && std::hypot(dx, dy) > 0.1 * s) v = 0.92;
          sum += v;
        }
      w.at(i, j) = float(srgb(sum / (samples * samples)) + noise(rng));
    }
  return w;
}

// s = 2 px: the model fit finds the centre within 0.1 px with area integration (n = 8); with the
// renderer's 2 x 2 point samples within 3 of its stated sigma (per axis).
TEST(Targets, SquareModelFitsSmallTargetsAtTheirSubpixelCentre) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> sub(-0.5, 0.5);
  for (int samples : {8, 2})
    for (int trial = 0; trial < 6; ++trial) {
      const Eigen::Vector2d truth(130 + sub(rng), 230 + sub(rng));
      const double s = 2.0;
      const GrayPatch w = RenderSquare(GrayPatch(110, 210, 41, 41), truth,
                                       Eigen::Matrix2d::Identity(), s, samples, rng);
      SquareModelOptions o;
      o.size_m = s;  // 1 px per metre
      o.point_samples = samples == 2 ? 2 : 0;
      o.search_radius_px = 6;
      const TargetDetection d =
          FitSquareTarget(w, truth + Eigen::Vector2d(1.3, -0.8), Eigen::Matrix2d::Identity(), o);
      ASSERT_TRUE(d.found) << d.failure;
      const double err = (d.px - truth).norm();
      std::printf("square model, %d x %d samples: error %.4f px, sigma %.4f px, correlation %.3f\n",
                  samples, samples, err, std::sqrt(0.5 * d.covariance.trace()), d.correlation);
      // Area sampling: within 0.1 px. Point sampling (2 x 2) leaves a plateau of equally good
      // shifts (up to +-0.25 px per axis for a 2 px target); its spread is in the sigma.
      const double sigma = std::sqrt(0.5 * d.covariance.trace());
      const double bound = samples == 8 ? 0.1 : std::max(0.1, 3 * std::sqrt(2.0) * sigma);
      EXPECT_LT(err, bound) << samples << " x " << samples << " samples";
      EXPECT_GT(d.correlation, 0.9);
    }
}

// A 2 m target at 20 px per metre, turned 30 deg against the image axes (40 px white square,
// 80 px surround: the demo's targets on 128 MP frames): fitted on the pyramid level at 1/5
// resolution from a prediction 17 px off, then at full resolution. Within 0.05 px for both
// samplings, and within 3 stated sigmas per axis.
TEST(Targets, SquareModelFitsBigTargetsThroughThePyramid) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> sub(-0.5, 0.5);
  const Eigen::Matrix2d A = 20.0 * Eigen::Rotation2Dd(30 * M_PI / 180).toRotationMatrix() *
                            Eigen::Vector2d(1, -1).asDiagonal();  // ground north up = image y down
  for (int samples : {8, 2})
    for (int trial = 0; trial < 3; ++trial) {
      const Eigen::Vector2d truth(1500 + sub(rng), 700 + sub(rng));
      // The window DetectOne reads: search radius + 1.5 x the signal's size, around the
      // prediction.
      const Eigen::Vector2d predicted = truth + Eigen::Vector2d(-12.4, 11.9);
      const int half = 56 + 60;
      const GrayPatch w = RenderSquare(
          GrayPatch(int(std::lround(predicted.x())) - half, int(std::lround(predicted.y())) - half,
                    2 * half + 1, 2 * half + 1),
          truth, A, 2.0, samples, rng);
      SquareModelOptions o;
      o.size_m = 2.0;
      o.point_samples = samples == 2 ? 2 : 0;
      o.search_radius_px = 56;
      const TargetDetection d = FitSquareTarget(w, predicted, A, o);
      ASSERT_TRUE(d.found) << d.failure;
      const double err = (d.px - truth).norm();
      const double sigma = std::sqrt(0.5 * d.covariance.trace());
      std::printf("big square, %d x %d samples: error %.4f px, sigma %.4f px, correlation %.3f\n",
                  samples, samples, err, sigma, d.correlation);
      EXPECT_LT(err, 0.05);
      EXPECT_LT(std::fabs(d.px.x() - truth.x()), 3 * std::sqrt(d.covariance(0, 0)) + 0.01);
      EXPECT_LT(std::fabs(d.px.y() - truth.y()), 3 * std::sqrt(d.covariance(1, 1)) + 0.01);
      EXPECT_GT(d.correlation, 0.95);
    }
}

TEST(Targets, NoSignalIsReportedNotCrashed) {
  std::mt19937 rng(9);
  const GrayPatch flat = RenderSignal(
      41, [](double, double) { return false; }, 1.0, rng);
  for (TargetKind k :
       {TargetKind::kSquare, TargetKind::kCircle, TargetKind::kCross, TargetKind::kCheckerboard}) {
    TargetOptions o;
    o.kind = k;
    const TargetDetection d = DetectTarget(flat, {120, 220}, o);
    EXPECT_FALSE(d.found) << ToString(k);
    EXPECT_FALSE(d.failure.empty());
  }
}

// Two nadir cameras 1000 m above a textured ground plane z = 0, 60 m apart.
struct TwoViews {
  std::vector<sfm::SuggestionCamera> cameras;
  Texture ground{21, 0.25};  // wavelengths 1.5..4 m (6..16 px at 0.25 m GSD)
  TwoViews() {
    for (int i = 0; i < 2; ++i) {
      sfm::SuggestionCamera c;
      c.image = "img" + std::to_string(i);
      c.intrinsics = Intrinsics::Ideal(800, 600, 4000);
      c.intrinsics.k1 = -0.02;
      c.pose.C = Eigen::Vector3d(60.0 * i, 10.0 * i, 1000);
      c.pose.R_cam_from_world = Eigen::Vector3d(1, -1, -1).asDiagonal();
      // A small tilt of the second camera, so the views differ by more than a shift.
      if (i == 1)
        c.pose.R_cam_from_world =
            Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()).toRotationMatrix() *
            c.pose.R_cam_from_world;
      cameras.push_back(c);
    }
  }
  double Value(int cam, double x, double y) const {
    const sfm::SuggestionCamera& c = cameras[size_t(cam)];
    const Eigen::Vector3d d = PixelRay(c.intrinsics, c.pose, {x, y});
    const Eigen::Vector3d X = c.pose.C - c.pose.C.z() / d.z() * d;
    return ground(X.x(), X.y());
  }
  WindowReader Reader(std::function<double(int, double, double)> f) const {
    return [f](int cam, int x0, int y0, int w, int h) {
      GrayPatch p(x0, y0, w, h);
      for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) p.at(i, j) = float(f(cam, x0 + i, y0 + j));
      return p;
    };
  }
  Eigen::Vector2d Project(int cam, const Eigen::Vector3d& X) const {
    return *ProjectPoint(cameras[size_t(cam)].intrinsics, cameras[size_t(cam)].pose, X);
  }
};

TEST(Transfer, MatchesThroughTheScenePlaneFromAReference) {
  const TwoViews v;
  const Eigen::Vector3d X(30, -20, 0);
  const Eigen::Vector2d truth = v.Project(1, X);
  MeasureOptions o;
  o.mode = Mode::kLsm;
  const std::vector<Prediction> pred = {{1, truth + Eigen::Vector2d(0.8, -0.6), 1.0}};
  const std::vector<Reference> refs = {{0, v.Project(0, X), 0.02}};
  const auto m =
      MeasurePoint(v.cameras, X, Eigen::Vector3d::UnitZ(), pred, refs,
                   v.Reader([&](int c, double x, double y) { return v.Value(c, x, y); }), o);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].status, Status::kMeasured) << m[0].detail;
  EXPECT_EQ(m[0].source, "auto-lsm");
  EXPECT_LT((m[0].px - truth).norm(), 0.05);
  EXPECT_GT(m[0].correlation, 0.95);
}

TEST(Transfer, GatesNameTheReasonAndNeverCrash) {
  const TwoViews v;
  const Eigen::Vector3d X(30, -20, 0);
  const auto texture = [&](int c, double x, double y) { return v.Value(c, x, y); };
  MeasureOptions o;
  o.mode = Mode::kLsm;
  const std::vector<Reference> refs = {{0, v.Project(0, X), 0.02}};
  const auto run = [&](const Prediction& p, const std::function<double(int, double, double)>& f) {
    return MeasurePoint(v.cameras, X, Eigen::Vector3d::UnitZ(), {p}, refs, v.Reader(f), o)[0];
  };
  const Eigen::Vector2d truth = v.Project(1, X);
  // Texture-less and saturated target images (the reference image keeps its texture).
  const auto flat = [&](int c, double x, double y) { return c == 0 ? texture(c, x, y) : 90.0; };
  const auto white = [&](int c, double x, double y) { return c == 0 ? texture(c, x, y) : 255.0; };
  EXPECT_EQ(run({1, truth, 1.0}, flat).status, Status::kTextureless);
  EXPECT_EQ(run({1, truth, 1.0}, white).status, Status::kSaturated);
  // At the border and outside the image.
  // A point imaged 3 px from the left edge of the second image.
  const Eigen::Vector3d Xb(-39.25, -20, 0);
  const ImageMeasurement border =
      MeasurePoint(v.cameras, Xb, Eigen::Vector3d::UnitZ(), {{1, v.Project(1, Xb), 1.0}},
                   {{0, v.Project(0, Xb), 0.02}}, v.Reader(texture), o)[0];
  EXPECT_LT(v.Project(1, Xb).x(), 4.0);
  EXPECT_EQ(border.status, Status::kAtBorder) << border.detail;
  const ImageMeasurement out = run({1, {-50.0, 300.0}, 1.0}, texture);
  EXPECT_EQ(out.status, Status::kOutsideImage);
  EXPECT_NE(out.detail.find("outside"), std::string::npos);
  // Far from the prediction: a prediction 30 px off with a 1 px sigma (floor 0.06 deg = 4.2 px
  // at f 4000 px, 4 sigma).
  o.search_margin_px = 40;
  o.lsm.max_shift_px = 40;
  EXPECT_EQ(run({1, truth + Eigen::Vector2d(30, 0), 1.0}, texture).status,
            Status::kFarFromPrediction);
  o.search_margin_px = MeasureOptions().search_margin_px;
  // No reference: LSM alone cannot run.
  const ImageMeasurement none = MeasurePoint(v.cameras, X, Eigen::Vector3d::UnitZ(),
                                             {{1, truth, 1.0}}, {}, v.Reader(texture), o)[0];
  EXPECT_EQ(none.status, Status::kNoReference);
  // A reader's exception is that image's read-failed, with its message; but the operator's stop
  // (the Cancelled that MeasureControlPoints' reader throws once the job is cancelled) ends
  // MeasurePoint at that window.
  const WindowReader base = v.Reader(texture);
  const WindowReader failing = [&](int cam, int x0, int y0, int w, int h) {
    if (cam == 1) throw std::runtime_error("disk gone");
    return base(cam, x0, y0, w, h);
  };
  const ImageMeasurement unread =
      MeasurePoint(v.cameras, X, Eigen::Vector3d::UnitZ(), {{1, truth, 1.0}}, refs, failing, o)[0];
  EXPECT_EQ(unread.status, Status::kReadFailed);
  EXPECT_EQ(unread.detail, "disk gone");
  int reads = 0;
  const WindowReader cancelling = [&](int cam, int x0, int y0, int w, int h) {
    if (++reads == 2) throw Cancelled();
    return base(cam, x0, y0, w, h);
  };
  EXPECT_THROW(
      MeasurePoint(v.cameras, X, Eigen::Vector3d::UnitZ(), {{1, truth, 1.0}}, refs, cancelling, o),
      Cancelled);
  EXPECT_EQ(reads, 2);
  // Detection where the image has contrast but no target: vertical stripes 3 px wide, and a
  // straight edge through the prediction. (On the random test texture the verdict is left to
  // chance: Otsu's blobs there can pass as a small square. Rejecting look-alikes in textured
  // ground is an open point of the blob detector, not asserted here.)
  o.mode = Mode::kDetect;
  const auto stripes = [&](int c, double x, double y) {
    return c == 0 ? texture(c, x, y) : ((int(std::floor(x / 3)) & 1) ? 200.0 : 40.0);
  };
  const auto edge = [&](int c, double x, double y) {
    return c == 0 ? texture(c, x, y) : (x < truth.x() + 2.3 ? 40.0 : 200.0);
  };
  const ImageMeasurement edged = run({1, truth, 1.0}, edge);
  EXPECT_EQ(edged.status, Status::kNoTarget) << edged.detail;
  const ImageMeasurement nodet = run({1, truth, 1.0}, stripes);
  EXPECT_EQ(nodet.status, Status::kNoTarget);
  EXPECT_FALSE(nodet.detail.empty());
  for (Status s : {Status::kTextureless, Status::kSaturated, Status::kAtBorder,
                   Status::kOutsideImage, Status::kFarFromPrediction, Status::kNoReference})
    EXPECT_STRNE(ToString(s), "?");
}

}  // namespace
}  // namespace aerotri::measure
