// Matching speed on a synthetic 2 x 3 block at 20,000 features per image (scene points with
// SIFT-like random descriptors, distractors, measured poses with GPS/INS-sized errors). Prints
// the per-method table and checks the ratios: DEM matcher >= 15x faster than FLANN in
// matching time with at least as many verified correspondences, and the prediction error
// after refinement <= 1/4 of before.
// Run: ctest -L bench -R bench_matching --output-on-failure   (or the binary directly)
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "core/dem/surface.h"
#include "core/matching/matcher.h"
#include "core/matching/stage.h"
#include "tests/unit/test_matching_support.h"

namespace aerotri::matching {
namespace {

// One row per method.
void PrintTable(const std::vector<MatchingStatistics>& stats) {
  std::printf("%-13s %9s %8s %8s %7s %9s %9s %8s %8s\n", "method", "match_s", "adjust_s",
              "verify_s", "wall_s", "all", "verified", "pred_bef", "pred_aft");
  for (const auto& s : stats)
    std::printf("%-13s %9.3f %8.3f %8.3f %7.2f %9zu %9zu %8.2f %8.2f\n", s.method.c_str(),
                s.matching_s, s.adjustment_s, s.verification_s, s.wall_s, s.correspondences_all,
                s.correspondences_verified, s.prediction_before_median_px,
                s.prediction_after_median_px);
}

// The product's scene for the wavy terrain: a DEM raster of it (2 m nodes over the block and a
// margin) triangulated by core/dem and wrapped as the pipeline does (ProjectScene::ForMatching).
struct ProductDem {
  std::shared_ptr<const dem::DemSurface> surface;
  std::unique_ptr<DemScene> scene;
  double build_s = 0;
};

ProductDem MakeProductDem(const testing::WavyScene& wavy, const dem::EnuBox& box) {
  const auto t0 = std::chrono::steady_clock::now();
  ProductDem p;
  const dem::DemGrid grid =
      dem::DemGrid::FromFunction(box, 2.0, [&](double x, double y) { return wavy.H(x, y); });
  p.surface = std::make_shared<const dem::DemSurface>(
      dem::DemSurface::FromGrid(grid, dem::TinOptions{}, Progress::Null()));
  p.scene = std::make_unique<DemScene>(p.surface);
  p.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

// Forwards to a scene and counts the Height calls (single-threaded use).
class CountingScene final : public SceneModel {
 public:
  explicit CountingScene(const SceneModel& s) : s_(s) {}
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& o,
                                           const Eigen::Vector3d& d) const override {
    return s_.Intersect(o, d);
  }
  std::optional<double> Height(double x, double y) const override {
    ++heights;
    return s_.Height(x, y);
  }
  std::optional<SurfaceBound> Bound(const Eigen::AlignedBox2d& box) const override {
    return s_.Bound(box);
  }
  std::string Name() const override { return s_.Name(); }
  mutable size_t heights = 0;

 private:
  const SceneModel& s_;
};

// Per-call cost of the scene queries on the nadir-ish rays of a view (microseconds): Height at
// the hits, the full ray cast (Intersect) and the height-field iteration from the previous hit.
void PrintSceneCosts(const SceneModel& scene, const MatchImage& im) {
  const size_t n = std::min<size_t>(im.features.size(), 20000);
  std::vector<Eigen::Vector3d> rays(n);
  for (size_t i = 0; i < n; ++i)
    rays[i] = UndistortedPixelRay(im.K_inv, im.pose, im.points[i].cast<double>());
  auto time = [&](auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < n; ++i) f(i);
    return 1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() /
           double(n);
  };
  std::vector<std::optional<Eigen::Vector3d>> hits(n);
  const double intersect_us =
      time([&](size_t i) { hits[i] = scene.Intersect(im.pose.C, rays[i]); });
  double sink = 0;
  const double height_us = time([&](size_t i) {
    if (hits[i]) sink += scene.Height(hits[i]->x(), hits[i]->y()).value_or(0);
  });
  size_t fast = 0;
  double worst = 0, start = std::numeric_limits<double>::quiet_NaN();
  const double field_us = time([&](size_t i) {
    const auto X = IntersectHeightField(scene, im.pose.C, rays[i], start);
    if (X) {
      ++fast;
      start = X->z();
      if (hits[i]) worst = std::max(worst, (*X - *hits[i]).norm());
    }
  });
  const CountingScene counting(scene);
  start = std::numeric_limits<double>::quiet_NaN();
  for (size_t i = 0; i < n; ++i)
    if (const auto X = IntersectHeightField(counting, im.pose.C, rays[i], start)) start = X->z();
  std::printf(
      "%s scene, %zu rays: Intersect %.2f us, Height %.3f us, height-field iteration %.2f us "
      "(%.2f Height calls; %zu converged, worst %.2e m from Intersect; mean hit height %.2f m)\n",
      scene.Name().c_str(), n, intersect_us, height_us, field_us,
      double(counting.heights) / double(n), fast, worst, sink / double(n));
}

TEST(BenchMatching, GuidedVersusFlannAt20kFeatures) {
  const testing::WavyScene scene(20, 15, 60);
  testing::SynthOptions so;
  so.views = 3;
  so.spacing_m = 120;
  so.points = 36000;      // ~ 14,000 observed per image
  so.distractors = 6000;  // -> ~ 20,000 features per image
  so.seed = 11;
  std::vector<MatchImage> images;
  for (int strip = 0; strip < 2; ++strip) {
    so.seed = 11 + strip;
    auto views = testing::MakeSurvey(scene, so);
    for (size_t v = 0; v < views.size(); ++v) {
      images.push_back(
          testing::ToMatchImage(views[v], "s" + std::to_string(strip) + "_" + std::to_string(v)));
    }
  }
  // Two independent strips (own scene points and seeds); pairs within each strip.
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {0, 2}, {3, 4}, {4, 5}, {3, 5}};
  size_t features = 0;
  for (const auto& im : images) features += im.features.size();
  std::printf("%zu images, %zu features/image, %zu pairs\n", images.size(),
              features / images.size(), pairs.size());
  MatchingOptions o;
  std::vector<MatchingStatistics> stats;
  for (MatcherKind kind : {MatcherKind::kFlannKdTree, MatcherKind::kFlannKMeans,
                           MatcherKind::kHomography, MatcherKind::kDem})
    stats.push_back(MatchPairs(images, pairs, kind, &scene, 20, o, Progress::Null()).statistics);
  PrintTable(stats);
  const MatchingStatistics& flann = stats[0];
  const MatchingStatistics& dem = stats[3];
  std::printf("DEM matcher: %.1fx faster than flann-kdtree in matching time\n",
              flann.matching_s / dem.matching_s);
  EXPECT_GE(flann.matching_s / dem.matching_s, 15.0);
  EXPECT_GE(dem.correspondences_verified, flann.correspondences_verified);
  EXPECT_LE(dem.prediction_after_median_px, 0.25 * dem.prediction_before_median_px);
}

// Issue 17 item 3, at the seed's scale: 85,000 features per image (the UltraCamX figure) in
// images of the UltraCamX's size. The 1000 x 750 px synthetic views are scaled by 13.5 to
// 13500 x 10125 px (f 13,500 px; every pixel coordinate x -> 13.5 (x + 0.5) - 0.5, the same
// camera with finer pixels), so that 85k features have the seed's density (one per 1,600 px^2)
// instead of one per 9 px^2. Keypoint noise (0.3 px) and the measured poses' errors keep their
// size in pixels (poses 3 m / 13.5 = 0.22 m and 0.3 / 13.5 = 0.022 deg: a DGPS/INS-class
// survey at this GSD, 3.7 cm). One strip of 3 views, 3 pairs (FLANN per pair at this size
// takes tens of seconds). Prints the table and the acceptance's two ratios (DEM matcher >= 50x
// faster than flann-kdtree in matching time with >= 1.2x its verified correspondences); asserts
// only the guided matcher's sanity (at least FLANN's verified correspondences, a refined
// prediction), since timings on a shared machine are noisy. Two DEM matcher rows: on the test's
// analytic wavy scene, and on the product's DemScene of a 2 m DEM raster of the same terrain
// (core/dem TIN; the acceptance's figure), after the per-call costs of both scenes' queries.
TEST(BenchMatching, GuidedVersusFlannAt85kFeatures) {
  const testing::WavyScene scene(20, 15, 60);
  constexpr double kScale = 13.5;
  testing::SynthOptions so;
  so.views = 3;
  so.spacing_m = 120;
  so.points = 165000;      // ~ 64,000 observed per image
  so.distractors = 21000;  // -> ~ 85,000 features per image
  so.keypoint_noise_px = 0.3 / kScale;
  so.position_noise_m = 3.0 / kScale;
  so.rotation_noise_deg = 0.3 / kScale;
  so.seed = 17;
  std::vector<MatchImage> images;
  auto views = testing::MakeSurvey(scene, so);
  for (size_t v = 0; v < views.size(); ++v) {
    testing::SynthView& sv = views[v];
    sv.intrinsics = Intrinsics::Ideal(static_cast<int>(std::lround(1000 * kScale)),
                                      static_cast<int>(std::lround(750 * kScale)), 1000 * kScale);
    for (auto& k : sv.features.keypoints) {
      k.x = static_cast<float>(kScale * (k.x + 0.5) - 0.5);
      k.y = static_cast<float>(kScale * (k.y + 0.5) - 0.5);
    }
    images.push_back(testing::ToMatchImage(sv, "v" + std::to_string(v)));
  }
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 2}, {0, 2}};
  size_t features = 0;
  for (const auto& im : images) features += im.features.size();
  std::printf("%zu images, %zu features/image, %zu pairs\n", images.size(),
              features / images.size(), pairs.size());
  EXPECT_GE(features / images.size(), 85000u);
  MatchingOptions o;
  std::vector<MatchingStatistics> stats;
  for (MatcherKind kind : {MatcherKind::kFlannKdTree, MatcherKind::kDem})
    stats.push_back(MatchPairs(images, pairs, kind, &scene, 20, o, Progress::Null()).statistics);
  stats.back().method = "dem (wavy)";
  // The product path: the DEM matcher on the DemScene of a DEM raster of the same terrain.
  const ProductDem product =
      MakeProductDem(scene, dem::EnuBox(Eigen::Vector2d(-400, -350), Eigen::Vector2d(650, 350)));
  std::printf("DemScene: %zu TIN faces, built in %.2f s (scene stage, not matching)\n",
              product.surface->num_faces(), product.build_s);
  PrintSceneCosts(scene, images[0]);
  PrintSceneCosts(*product.scene, images[0]);
  stats.push_back(
      MatchPairs(images, pairs, MatcherKind::kDem, product.scene.get(), 20, o, Progress::Null())
          .statistics);
  stats.back().method = "dem (DemScene)";
  PrintTable(stats);
  const MatchingStatistics& flann = stats[0];
  const MatchingStatistics& dem = stats[1];
  const MatchingStatistics* guided[] = {&dem, &stats[2]};
  for (const MatchingStatistics* d : guided) {
    std::printf(
        "%s at 85k: %.1fx faster than flann-kdtree in matching time, %.2fx its verified "
        "correspondences (issue 17: >= 50x, >= 1.2x)\n",
        d->method.c_str(), flann.matching_s / d->matching_s,
        double(d->correspondences_verified) / double(flann.correspondences_verified));
    EXPECT_GE(d->correspondences_verified, flann.correspondences_verified);
    EXPECT_LE(d->prediction_after_median_px, 0.25 * d->prediction_before_median_px);
  }
}

}  // namespace
}  // namespace aerotri::matching
