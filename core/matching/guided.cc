// Guided matchers: homography (plane) and DEM. See matcher.h for the algorithm.
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

#include "core/matching/bucketing.h"
#include "core/matching/cpu_timer.h"
#include "core/matching/height_correction.h"
#include "core/matching/matcher.h"
#include "core/matching/refine.h"

namespace aerotri::matching {
namespace {

Eigen::Vector2d P(const MatchImage& im, uint32_t i) {
  return im.points[i].cast<double>();
}

// Predicts a feature's position in image 2.
using Predictor = std::function<std::optional<Eigen::Vector2d>(uint32_t index1)>;

struct Predictions {
  std::vector<Eigen::Vector2d> at;  // per feature of a
  std::vector<uint8_t> valid;       // prediction exists and lies inside b
};

Predictions PredictAll(const MatchImage& a, const MatchImage& b, const Predictor& predict) {
  Predictions p;
  p.at.assign(a.features.size(), Eigen::Vector2d::Zero());
  p.valid.assign(a.features.size(), 0);
  for (uint32_t i = 0; i < a.features.size(); ++i) {
    if (const auto x = predict(i)) {
      p.at[i] = *x;
      p.valid[i] = b.Contains(*x);
    }
  }
  return p;
}

std::vector<uint32_t> ValidIndices(const Predictions& p) {
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < p.valid.size(); ++i)
    if (p.valid[i]) out.push_back(i);
  return out;
}

std::vector<uint32_t> PrimaryDraw(const MatchImage& a, const Predictions& pred,
                                  const MatchingOptions& o, uint64_t seed) {
  BucketGrid grid;
  grid.region =
      Eigen::AlignedBox2f(Eigen::Vector2f(-0.5f, -0.5f),
                          Eigen::Vector2f(a.intrinsics.width - 0.5f, a.intrinsics.height - 0.5f));
  grid.cols = o.bucket_cols;
  grid.rows = o.bucket_rows;
  // Undistorted positions may leave the nominal frame slightly; clamp into the grid.
  std::vector<Eigen::Vector2f> pos(a.points.size());
  for (size_t i = 0; i < pos.size(); ++i)
    pos[i] = a.points[i].cwiseMax(grid.region.min()).cwiseMin(grid.region.max());
  return SelectByBuckets(pos, ValidIndices(pred), grid, static_cast<size_t>(o.primary_count), seed);
}

std::vector<WindowQuery> Queries(const std::vector<uint32_t>& idx, const Predictions& pred) {
  std::vector<WindowQuery> q;
  q.reserve(idx.size());
  for (uint32_t i : idx)
    if (pred.valid[i]) q.push_back({i, pred.at[i]});
  return q;
}

// Coarse F from the primary matches: loose threshold, used only for the epipolar band.
FundamentalResult CoarseFundamental(const MatchImage& a, const MatchImage& b,
                                    const std::vector<FeatureMatch>& m, const MatchingOptions& o) {
  std::vector<Eigen::Vector2d> x1, x2;
  for (const auto& fm : m) {
    x1.push_back(P(a, fm.index1));
    x2.push_back(P(b, fm.index2));
  }
  VerificationOptions v = o.verification;
  v.max_sampson_px2 = o.coarse_threshold_px * o.coarse_threshold_px;
  v.min_inliers = std::max(8, o.min_primary_matches);
  return EstimateFundamental(x1, x2, v);
}

// Merges primary and secondary matches one-to-one, verifies with F and fills the result.
void Verify(const MatchImage& a, const MatchImage& b, const std::vector<FeatureMatch>& primary,
            const std::vector<FeatureMatch>& secondary, const MatchingOptions& o, PairResult* r,
            std::vector<uint8_t>* secondary_verified) {
  std::vector<FeatureMatch> all = primary;
  std::vector<uint8_t> used2(b.features.size(), 0), used1(a.features.size(), 0);
  for (const auto& m : primary) used1[m.index1] = used2[m.index2] = 1;
  std::vector<int> secondary_slot;  // index into `all` of each secondary match, -1 if dropped
  for (const auto& m : secondary) {
    if (used1[m.index1] || used2[m.index2]) {
      secondary_slot.push_back(-1);
      continue;
    }
    used1[m.index1] = used2[m.index2] = 1;
    secondary_slot.push_back(static_cast<int>(all.size()));
    all.push_back(m);
  }
  r->correspondences_all = all.size();
  std::vector<Eigen::Vector2d> x1, x2;
  for (const auto& m : all) {
    x1.push_back(P(a, m.index1));
    x2.push_back(P(b, m.index2));
  }
  const FundamentalResult f = EstimateFundamental(x1, x2, o.verification);
  secondary_verified->assign(secondary.size(), 0);
  if (!f.ok) {
    r->failure = "verification: " + std::to_string(f.num_inliers) + " inliers of " +
                 std::to_string(all.size());
    return;
  }
  for (size_t k = 0; k < all.size(); ++k)
    if (f.inliers[k]) r->matches.matches.push_back(all[k]);
  for (size_t s = 0; s < secondary.size(); ++s)
    (*secondary_verified)[s] = secondary_slot[s] >= 0 && f.inliers[secondary_slot[s]];
  r->matches.verified = true;
  std::array<double, 9> F{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) F[3 * i + j] = f.F(i, j);
  r->matches.fundamental = F;
  r->correspondences_verified = r->matches.matches.size();
  r->ok = true;
}

PairResult NewResult(const MatchImage& a, const MatchImage& b, const char* method) {
  PairResult r;
  r.matches.image1 = a.name;
  r.matches.image2 = b.name;
  r.matches.method = method;
  return r;
}

}  // namespace

MatchImage MatchImage::Make(std::string name, const Intrinsics& intrinsics, const Pose& pose,
                            FeatureSet features) {
  MatchImage m;
  m.name = std::move(name);
  m.intrinsics = intrinsics;
  m.pose = pose;
  m.features = std::move(features);
  m.points.resize(m.features.size());
  const bool distorted = intrinsics.HasDistortion();
  for (size_t i = 0; i < m.points.size(); ++i) {
    const auto& k = m.features.keypoints[i];
    const Eigen::Vector2d px(k.x, k.y);
    m.points[i] = (distorted ? intrinsics.UndistortPixel(px) : px).cast<float>();
  }
  m.tree = KdTree2D(m.points);
  m.K = CalibrationMatrix(intrinsics);
  m.K_inv = m.K.inverse();
  return m;
}

bool MatchImage::Contains(const Eigen::Vector2d& x, double margin) const {
  return x.x() >= -0.5 - margin && x.y() >= -0.5 - margin &&
         x.x() <= intrinsics.width - 0.5 + margin && x.y() <= intrinsics.height - 0.5 + margin;
}

std::vector<FeatureMatch> MatchQueriesInWindows(const FeatureSet& query_descriptors,
                                                const std::vector<WindowQuery>& queries,
                                                const std::vector<Eigen::Vector3d>* lines,
                                                const MatchImage& b, double radius, double band,
                                                const DescriptorTests& tests) {
  struct Found {
    FeatureMatch m;
    int sq;
  };
  std::vector<Found> found;
  std::vector<uint32_t> window, kept;
  for (size_t k = 0; k < queries.size(); ++k) {
    const WindowQuery& q = queries[k];
    b.tree.RadiusSearch(q.predicted.cast<float>(), static_cast<float>(radius), &window);
    const std::vector<uint32_t>* cand = &window;
    if (lines) {
      const Eigen::Vector3d& l = (*lines)[k];
      kept.clear();
      for (uint32_t c : window) {
        const Eigen::Vector2f& x = b.points[c];
        if (std::abs(l.x() * x.x() + l.y() * x.y() + l.z()) <= band) kept.push_back(c);
      }
      cand = &kept;
    }
    if (cand->empty()) continue;
    const NearestTwo n =
        FindNearestTwo(query_descriptors.Descriptor(q.index1), b.features, *cand, tests);
    if (tests.Pass(n)) found.push_back({{q.index1, (*cand)[n.best]}, n.best_sq});
  }
  // One-to-one in b: the closest descriptor wins.
  std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) {
    return x.m.index2 != y.m.index2 ? x.m.index2 < y.m.index2 : x.sq < y.sq;
  });
  std::vector<FeatureMatch> out;
  for (size_t k = 0; k < found.size(); ++k)
    if (k == 0 || found[k].m.index2 != found[k - 1].m.index2) out.push_back(found[k].m);
  return out;
}

std::vector<FeatureMatch> MatchInWindows(const MatchImage& a, const MatchImage& b,
                                         const std::vector<WindowQuery>& queries, double radius,
                                         const Eigen::Matrix3d* F, double band,
                                         const DescriptorTests& tests) {
  if (!F) return MatchQueriesInWindows(a.features, queries, nullptr, b, radius, band, tests);
  // Epipolar lines l = F x1, normalised so that l . x2 is the distance in pixels.
  std::vector<WindowQuery> q;
  std::vector<Eigen::Vector3d> lines;
  q.reserve(queries.size());
  lines.reserve(queries.size());
  for (const WindowQuery& w : queries) {
    const Eigen::Vector3d l = *F * P(a, w.index1).homogeneous();
    const double n = std::hypot(l.x(), l.y());
    if (!(n > 0)) continue;
    q.push_back(w);
    lines.push_back(l / n);
  }
  return MatchQueriesInWindows(a.features, q, &lines, b, radius, band, tests);
}

namespace {
// The secondary pass shared by the guided matchers: every predicted feature of a outside the
// primary set, matched in a window around its prediction inside the epipolar band of F, then
// primary + secondary verified together. t0 is when the predictions started (matching time).
std::vector<FeatureMatch> MatchAndVerifySecondary(const MatchImage& a, const MatchImage& b,
                                                  const std::vector<FeatureMatch>& primary,
                                                  const Predictions& pred, const Eigen::Matrix3d& F,
                                                  const MatchingOptions& o,
                                                  const DescriptorTests& tests, double t0,
                                                  PairResult* r,
                                                  std::vector<uint8_t>* secondary_verified) {
  std::vector<uint8_t> in_primary(a.features.size(), 0);
  for (const auto& m : primary) in_primary[m.index1] = 1;
  std::vector<uint32_t> rest;
  for (uint32_t i : ValidIndices(pred))
    if (!in_primary[i]) rest.push_back(i);
  auto secondary = MatchInWindows(a, b, Queries(rest, pred), o.secondary_radius_px, &F,
                                  o.epipolar_band_px, tests);
  r->matching_s += (ThreadCpuSeconds() - t0);
  const double t = ThreadCpuSeconds();
  Verify(a, b, primary, secondary, o, r, secondary_verified);
  r->verification_s += (ThreadCpuSeconds() - t);
  return secondary;
}
}  // namespace

PairResult MatchPairHomography(const MatchImage& a, const MatchImage& b, double plane_height,
                               const MatchingOptions& o, uint64_t seed) {
  PairResult r = NewResult(a, b, MatcherName(MatcherKind::kHomography));
  const DescriptorTests tests(o.descriptor);
  double t = ThreadCpuSeconds();
  const Eigen::Matrix3d H0 =
      PlaneHomography(a.intrinsics, a.pose, b.intrinsics, b.pose, plane_height);
  const Predictions pred0 = PredictAll(a, b, [&](uint32_t i) -> std::optional<Eigen::Vector2d> {
    return ApplyHomography(H0, P(a, i));
  });
  const auto primary = MatchInWindows(a, b, Queries(PrimaryDraw(a, pred0, o, seed), pred0),
                                      o.primary_radius_px, nullptr, 0, tests);
  r.primary_matches = primary.size();
  r.matching_s += (ThreadCpuSeconds() - t);
  if (primary.size() < static_cast<size_t>(o.min_primary_matches)) {
    r.failure = "primary set: " + std::to_string(primary.size()) + " matches";
    return r;
  }
  // Robust H (prediction) and F (epipolar band) from the primary matches.
  t = ThreadCpuSeconds();
  const FundamentalResult coarse = CoarseFundamental(a, b, primary, o);
  std::vector<Eigen::Vector2d> x1, x2;
  for (size_t k = 0; k < primary.size(); ++k) {
    x1.push_back(P(a, primary[k].index1));
    x2.push_back(P(b, primary[k].index2));
  }
  const auto H = EstimateHomography(x1, x2, o.coarse_threshold_px);
  r.verification_s += (ThreadCpuSeconds() - t);
  if (!coarse.ok || !H) {
    r.failure = "no robust F/H from " + std::to_string(primary.size()) + " primary matches";
    return r;
  }
  t = ThreadCpuSeconds();
  const Predictions pred = PredictAll(a, b, [&](uint32_t i) -> std::optional<Eigen::Vector2d> {
    return ApplyHomography(*H, P(a, i));
  });
  std::vector<uint8_t> sec_ok;
  const auto secondary =
      MatchAndVerifySecondary(a, b, primary, pred, coarse.F, o, tests, t, &r, &sec_ok);
  for (size_t s = 0; s < secondary.size(); ++s) {
    if (!sec_ok[s]) continue;
    const Eigen::Vector2d x = P(a, secondary[s].index1), y = P(b, secondary[s].index2);
    r.error_before_px.push_back((ApplyHomography(H0, x) - y).norm());
    r.error_after_px.push_back((ApplyHomography(*H, x) - y).norm());
  }
  return r;
}

std::vector<std::optional<Eigen::Vector3d>> BackProjectAll(const MatchImage& a,
                                                           const SceneModel& scene) {
  // Each ray starts its height-field iteration at the previous hit's height (the features of an
  // image see the same terrain); the start only changes how fast it converges, not where to.
  std::vector<std::optional<Eigen::Vector3d>> X(a.features.size());
  Eigen::Vector3d start(0, 0, std::numeric_limits<double>::quiet_NaN());
  for (uint32_t i = 0; i < X.size(); ++i) {
    X[i] = IntersectNear(scene, a.pose.C, UndistortedPixelRay(a.K_inv, a.pose, P(a, i)), start);
    if (X[i]) start = *X[i];
  }
  return X;
}

std::optional<Eigen::Vector3d> IntersectHeightField(const SceneModel& scene,
                                                    const Eigen::Vector3d& C,
                                                    const Eigen::Vector3d& ray, double start_z) {
  // Along the downward unit ray d the point at height z is X(z) = C + (z - C.z) / d.z d; its
  // XY moves by t = |d.xy| / |d.z| per metre of z. Let g(z) = h(xy(X(z))) - z. Every hit lies
  // in the segment S of the ray between the heights max_z and min_z of the surface under it
  // (above S the ray is over all of the surface, below S under it). With L the slope bound over
  // S's XY box and q = L t < 1, for z1 > z2 on S
  //   g(z1) - g(z2) <= L |xy(z1) - xy(z2)| - (z1 - z2) = -(1 - q) (z1 - z2) < 0:
  // g is strictly decreasing, so the ray meets the surface exactly once (no point of the
  // surface can occlude another along it: the root is the first hit), and
  // |g(z)| >= (1 - q) |z - z*|. A sample with |g| <= (1 - q) |d.z| kTol therefore lies within
  // kTol (3D) of the hit, whichever way it was found. Rays that do not meet the slope condition
  // (q >= kMaxQ), leave the model or do not converge in kMaxSteps return nullopt.
  constexpr double kTol = 1e-3;  // metres, 3D distance to the true hit
  constexpr double kMaxQ = 0.8;
  constexpr int kMaxSteps = 24;
  const double n = ray.norm();
  if (!(n > 0) || !C.allFinite()) return std::nullopt;
  const Eigen::Vector3d d = ray / n;
  if (!(d.z() < -1e-3)) return std::nullopt;
  const double t = d.head<2>().norm() / -d.z();
  auto at = [&](double z) -> Eigen::Vector3d { return C + ((z - C.z()) / d.z()) * d; };
  const double big = std::numeric_limits<double>::max();
  const auto global =
      scene.Bound(Eigen::AlignedBox2d(Eigen::Vector2d(-big, -big), Eigen::Vector2d(big, big)));
  if (!global || !(global->min_z < C.z())) return std::nullopt;
  double hi = std::min(global->max_z, C.z()), lo = global->min_z;
  Eigen::AlignedBox2d box(at(hi).head<2>());
  box.extend(at(lo).head<2>());
  const auto local = scene.Bound(box);
  // A camera below the surface under S may see it from underneath: the full ray cast decides.
  if (!local || !(local->max_z < C.z())) return std::nullopt;
  hi = std::min(hi, local->max_z);
  lo = std::max(lo, local->min_z);
  const double q = local->max_slope * t;
  if (!(q < kMaxQ) || !(lo <= hi)) return std::nullopt;
  const double tol_g = (1 - q) * -d.z() * kTol;
  // Bracketed secant: g(lo) >= 0 >= g(hi). The first step is the fixed point z <- h; later ones
  // the secant through the last two samples (exact within one face of a TIN), its slope clamped
  // to g's range [-1 - q, -1 + q]; a step leaving the bracket bisects instead.
  double z = std::isfinite(start_z) ? std::clamp(start_z, lo, hi) : 0.5 * (lo + hi);
  double z_prev = 0, g_prev = 0;
  for (int k = 0; k < kMaxSteps; ++k) {
    const Eigen::Vector3d X = at(z);
    const auto h = scene.Height(X.x(), X.y());
    if (!h) return std::nullopt;
    const double g = *h - z;
    if (std::abs(g) <= tol_g) return X;
    (g > 0 ? lo : hi) = z;
    double slope = -1;
    if (k > 0 && z != z_prev) slope = std::clamp((g - g_prev) / (z - z_prev), -1 - q, -1 + q);
    double next = z - g / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    z_prev = z;
    g_prev = g;
    z = next;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> IntersectNear(const SceneModel& scene, const Eigen::Vector3d& C,
                                             const Eigen::Vector3d& ray,
                                             const Eigen::Vector3d& hint) {
  if (auto X = IntersectHeightField(scene, C, ray, hint.z())) return X;
  return scene.Intersect(C, ray);
}

PairResult MatchPairDem(const MatchImage& a, const MatchImage& b, const SceneModel& scene,
                        const MatchingOptions& o, uint64_t seed,
                        const std::vector<std::optional<Eigen::Vector3d>>* backprojected) {
  PairResult r = NewResult(a, b, MatcherName(MatcherKind::kDem));
  const DescriptorTests tests(o.descriptor);
  double t = ThreadCpuSeconds();
  // Back-projection of image a's features with the measured pose: shared by all pairs of a
  // when the caller passes it (MatchPairs computes it once per image), else computed here.
  std::vector<std::optional<Eigen::Vector3d>> own;
  if (!backprojected) {
    own = BackProjectAll(a, scene);
    backprojected = &own;
  }
  const auto& X0 = *backprojected;
  const Predictions pred0 = PredictAll(a, b, [&](uint32_t i) -> std::optional<Eigen::Vector2d> {
    if (!X0[i]) return std::nullopt;
    return ProjectUndistorted(b.K, b.pose, *X0[i]);
  });
  const auto primary = MatchInWindows(a, b, Queries(PrimaryDraw(a, pred0, o, seed), pred0),
                                      o.primary_radius_px, nullptr, 0, tests);
  r.primary_matches = primary.size();
  r.matching_s += (ThreadCpuSeconds() - t);
  if (primary.size() < static_cast<size_t>(o.min_primary_matches)) {
    r.failure = "primary set: " + std::to_string(primary.size()) + " matches";
    return r;
  }
  // F separately (epipolar band), then the pose refinement over F's inliers.
  t = ThreadCpuSeconds();
  const FundamentalResult coarse = CoarseFundamental(a, b, primary, o);
  r.verification_s += (ThreadCpuSeconds() - t);
  if (!coarse.ok) {
    r.failure = "no robust F from " + std::to_string(primary.size()) + " primary matches";
    return r;
  }
  t = ThreadCpuSeconds();
  std::vector<Eigen::Vector2d> x1, x2;
  std::vector<Eigen::Vector3d> Xs;
  for (size_t k = 0; k < primary.size(); ++k) {
    if (!coarse.inliers[k] || !X0[primary[k].index1]) continue;
    x1.push_back(P(a, primary[k].index1));
    x2.push_back(P(b, primary[k].index2));
    Xs.push_back(*X0[primary[k].index1]);
  }
  const PairRefinementResult refined =
      RefinePairPoses(a.K, a.pose, b.K, b.pose, x1, x2, Xs, scene, o.refinement);
  r.refined1 = refined.ok ? refined.pose1 : a.pose;
  r.refined2 = refined.ok ? refined.pose2 : b.pose;
  // Refined scene: the primary matches triangulated with the refined poses measure the height
  // error of the DEM where they are; the median of the nearest ones corrects it locally.
  HeightCorrection correction;
  const PairRefinementOptions& ro = o.refinement;
  if (refined.ok && ro.correction_neighbours > 0) {
    std::vector<Eigen::Vector2d> at;
    std::vector<double> dz;
    const double min_angle = ro.correction_min_angle_deg * M_PI / 180.0;
    for (size_t k = 0; k < x1.size(); ++k) {
      const auto X = TriangulateMidpoint(
          r.refined1.C, UndistortedPixelRay(a.K_inv, r.refined1, x1[k]), r.refined2.C,
          UndistortedPixelRay(b.K_inv, r.refined2, x2[k]), min_angle);
      if (!X) continue;
      const auto h = scene.Height(X->x(), X->y());
      if (!h) continue;
      at.push_back(x1[k]);
      dz.push_back(X->z() - *h);
    }
    const Eigen::AlignedBox2d region(
        Eigen::Vector2d(-0.5, -0.5),
        Eigen::Vector2d(a.intrinsics.width - 0.5, a.intrinsics.height - 0.5));
    correction = HeightCorrection(region, at, dz, ro.correction_cols, ro.correction_rows,
                                  ro.correction_neighbours);
  }
  r.adjustment_s += (ThreadCpuSeconds() - t);
  t = ThreadCpuSeconds();
  // Secondary predictions with the refined poses on the refined scene: re-intersect each ray
  // near its measured-pose hit (height-field iteration, exact once converged; full ray cast as
  // the fallback).
  const Predictions pred = PredictAll(a, b, [&](uint32_t i) -> std::optional<Eigen::Vector2d> {
    const Eigen::Vector2d x = P(a, i);
    const Eigen::Vector3d ray = UndistortedPixelRay(a.K_inv, r.refined1, x);
    const auto X =
        IntersectShifted(scene, r.refined1.C, ray, correction.At(x), X0[i] ? &*X0[i] : nullptr);
    if (!X) return std::nullopt;
    return ProjectUndistorted(b.K, r.refined2, *X);
  });
  std::vector<uint8_t> sec_ok;
  const auto secondary =
      MatchAndVerifySecondary(a, b, primary, pred, coarse.F, o, tests, t, &r, &sec_ok);
  for (size_t s = 0; s < secondary.size(); ++s) {
    if (!sec_ok[s]) continue;
    const uint32_t i = secondary[s].index1;
    const Eigen::Vector2d y = P(b, secondary[s].index2);
    if (pred0.valid[i]) r.error_before_px.push_back((pred0.at[i] - y).norm());
    r.error_after_px.push_back((pred.at[i] - y).norm());
  }
  return r;
}

}  // namespace aerotri::matching
