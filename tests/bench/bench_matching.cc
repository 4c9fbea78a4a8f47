// Matching speed on a synthetic 2 x 3 block at 20,000 features per image (scene points with
// SIFT-like random descriptors, distractors, measured poses with GPS/INS-sized errors). Prints
// the per-method table and checks the ratios: DEM matcher >= 15x faster than FLANN in
// matching time with at least as many verified correspondences, and the prediction error
// after refinement <= 1/4 of before.
// Run: ctest -L bench -R bench_matching --output-on-failure   (or the binary directly)
#include <gtest/gtest.h>

#include <cstdio>

#include "core/matching/matcher.h"
#include "tests/unit/test_matching_support.h"

namespace aerotri::matching {
namespace {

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
  std::printf("%-13s %9s %8s %8s %7s %9s %9s %8s %8s\n", "method", "match_s", "adjust_s",
              "verify_s", "wall_s", "all", "verified", "pred_bef", "pred_aft");
  for (const auto& s : stats)
    std::printf("%-13s %9.3f %8.3f %8.3f %7.2f %9zu %9zu %8.2f %8.2f\n", s.method.c_str(),
                s.matching_s, s.adjustment_s, s.verification_s, s.wall_s, s.correspondences_all,
                s.correspondences_verified, s.prediction_before_median_px,
                s.prediction_after_median_px);
  const MatchingStatistics& flann = stats[0];
  const MatchingStatistics& dem = stats[3];
  std::printf("DEM matcher: %.1fx faster than flann-kdtree in matching time\n",
              flann.matching_s / dem.matching_s);
  EXPECT_GE(flann.matching_s / dem.matching_s, 15.0);
  EXPECT_GE(dem.correspondences_verified, flann.correspondences_verified);
  EXPECT_LE(dem.prediction_after_median_px, 0.25 * dem.prediction_before_median_px);
}

}  // namespace
}  // namespace aerotri::matching
