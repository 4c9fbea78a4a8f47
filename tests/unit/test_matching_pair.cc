// Guided matchers and the FLANN baseline on synthetic pairs with known truth: which matches are
// correct (same scene point), prediction errors before/after refinement, refined poses.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/matching/flann.h"
#include "core/matching/height_correction.h"
#include "core/matching/matcher.h"
#include "core/matching/reconstructing.h"
#include "core/matching/refine.h"
#include "core/util/error.h"
#include "tests/unit/test_matching_support.h"

namespace aerotri::matching {
namespace {

struct Truth {
  size_t correct = 0, wrong = 0, possible = 0;
};

Truth Score(const testing::SynthView& a, const testing::SynthView& b, const PairResult& r) {
  Truth t;
  for (const auto& m : r.matches.matches) {
    const int pa = a.point_id[m.index1], pb = b.point_id[m.index2];
    (pa >= 0 && pa == pb ? t.correct : t.wrong)++;
  }
  std::vector<int> in_b(100000, 0);
  for (int id : b.point_id)
    if (id >= 0) in_b[id] = 1;
  for (int id : a.point_id)
    if (id >= 0 && in_b[id]) ++t.possible;
  return t;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

class SyntheticPair : public ::testing::Test {
 protected:
  void SetUp() override {
    views_ = testing::MakeSurvey(scene_, testing::SynthOptions{});
    a_ = testing::ToMatchImage(views_[0], "a");
    b_ = testing::ToMatchImage(views_[1], "b");
    // ~2,300 features per image: draw a quarter as the primary set so that the secondary set
    // (where the prediction errors are measured) stays the larger part.
    options_.primary_count = 500;
  }
  testing::WavyScene scene_{20, 15, 60};
  std::vector<testing::SynthView> views_;
  MatchImage a_, b_;
  MatchingOptions options_;
};

TEST_F(SyntheticPair, DemMatcherFindsTheTruthAndRefinesPoses) {
  const PairResult r = MatchPairDem(a_, b_, scene_, options_, 1);
  ASSERT_TRUE(r.ok) << r.failure;
  const Truth t = Score(views_[0], views_[1], r);
  // Keypoint noise of 0.3 px puts ~10 % of the true matches above the 0.25 px^2 Sampson bound.
  EXPECT_GT(t.correct, 0.85 * t.possible) << t.correct << " of " << t.possible;
  EXPECT_LT(t.wrong, 0.01 * t.correct + 2);
  EXPECT_GE(r.primary_matches, 200u);
  ASSERT_GT(r.error_after_px.size(), 500u);
  const double before = Median(r.error_before_px), after = Median(r.error_after_px);
  EXPECT_GT(before, 3.0);  // measured poses: metres and tenths of a degree off
  EXPECT_LE(after, 0.25 * before) << before << " -> " << after;
  EXPECT_LT(after, 1.0);
  // The refined relative orientation is closer to the truth than the measured one.
  auto rel = [](const Pose& p, const Pose& q) {
    return Eigen::Matrix3d(q.R_cam_from_world * p.R_cam_from_world.transpose());
  };
  const double err_measured = RotationAngleDeg(rel(views_[0].measured, views_[1].measured),
                                               rel(views_[0].truth, views_[1].truth));
  const double err_refined =
      RotationAngleDeg(rel(r.refined1, r.refined2), rel(views_[0].truth, views_[1].truth));
  EXPECT_LT(err_refined, 0.5 * err_measured) << err_measured << " -> " << err_refined;
}

TEST_F(SyntheticPair, DemMatcherCorrectsAnErroneousDem) {
  // The matcher's DEM is 3 m too high plus an undulating error of +-8 m over ~190 m (a user
  // DEM's bias and correlated error): refining the poses alone leaves metres of height error,
  // i.e. pixels of parallax; the scene refined by the triangulated primary matches removes it.
  const testing::ErroneousDem dem(scene_, 3, 8, 30);
  const PairResult r = MatchPairDem(a_, b_, dem, options_, 1);
  ASSERT_TRUE(r.ok) << r.failure;
  const Truth t = Score(views_[0], views_[1], r);
  EXPECT_GT(t.correct, 0.85 * t.possible) << t.correct << " of " << t.possible;
  EXPECT_LT(t.wrong, 0.01 * t.correct + 2);
  const double before = Median(r.error_before_px), after = Median(r.error_after_px);
  EXPECT_LE(after, 0.25 * before) << before << " -> " << after;
  EXPECT_LT(after, 1.5);
  // Without the scene correction the refined poses alone do much worse on this DEM.
  MatchingOptions plain = options_;
  plain.refinement.correction_neighbours = 0;
  const PairResult p = MatchPairDem(a_, b_, dem, plain, 1);
  ASSERT_TRUE(p.ok) << p.failure;
  EXPECT_GT(Median(p.error_after_px), 1.5 * after)
      << Median(p.error_after_px) << " (poses only) vs " << after;
}

TEST(HeightCorrection, RobustMedianAndBilinearInterpolation) {
  // Samples of a height residual that is 2 m on the left half and 4 m on the right, with
  // every fifth sample an "object" 15 m up: the node medians ignore the objects.
  std::vector<Eigen::Vector2d> at;
  std::vector<double> dz;
  for (int y = 0; y <= 100; y += 10)
    for (int x = 0; x <= 200; x += 10) {
      at.emplace_back(x, y);
      dz.push_back((x < 100 ? 2.0 : 4.0) + (at.size() % 5 == 0 ? 15.0 : 0.0));
    }
  const HeightCorrection c(Eigen::AlignedBox2d(Eigen::Vector2d(0, 0), Eigen::Vector2d(200, 100)),
                           at, dz, 4, 2, 9);
  EXPECT_NEAR(c.At({10, 50}), 2.0, 1e-9);
  EXPECT_NEAR(c.At({190, 50}), 4.0, 1e-9);
  EXPECT_NEAR(c.At({-50, 50}), 2.0, 1e-9);  // clamped to the grid
  const double mid = c.At({125, 50});       // between a 4 m node and a mixed node
  EXPECT_GT(mid, 2.0);
  EXPECT_LE(mid, 4.0);
  EXPECT_DOUBLE_EQ(HeightCorrection().At({1, 1}), 0.0);
  // Triangulation of two rays meeting at a known point; parallel rays give none.
  const Eigen::Vector3d X(10, 20, 5), C1(0, 0, 100), C2(50, 0, 100);
  const auto m = TriangulateMidpoint(C1, X - C1, C2, X - C2, 0.01);
  ASSERT_TRUE(m);
  EXPECT_LT((*m - X).norm(), 1e-9);
  EXPECT_FALSE(TriangulateMidpoint(C1, X - C1, C2, X - C1, 0.01));
  // The shifted scene: a vertical ray meets z = 20 + 3.
  const PlaneScene plane(20);
  const auto hit = IntersectShifted(plane, C1, Eigen::Vector3d(0, 0, -1), 3.0, nullptr);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->z(), 23.0, 1e-9);
}

TEST_F(SyntheticPair, HomographyMatcherOnWavyTerrain) {
  const PairResult r = MatchPairHomography(a_, b_, 20, options_, 1);
  ASSERT_TRUE(r.ok) << r.failure;
  const Truth t = Score(views_[0], views_[1], r);
  // Terrain relief of +-15 m at 500 m altitude shifts points off the plane's homography by up
  // to ~10 px, well inside the 100 px secondary window.
  EXPECT_GT(t.correct, 0.8 * t.possible) << t.correct << " of " << t.possible;
  EXPECT_LT(t.wrong, 0.01 * t.correct + 2);
  EXPECT_LT(Median(r.error_after_px), Median(r.error_before_px));
}

TEST_F(SyntheticPair, FlannBaselineAgreesWithTruth) {
  const size_t guided = MatchPairDem(a_, b_, scene_, options_, 1).correspondences_verified;
  for (MatcherKind kind : {MatcherKind::kFlannKdTree, MatcherKind::kFlannKMeans}) {
    const FlannIndex index(b_.features, kind, options_.flann);
    const PairResult r = MatchPairFlann(a_, b_, index, kind, options_);
    ASSERT_TRUE(r.ok) << r.failure;
    const Truth t = Score(views_[0], views_[1], r);
    // The global ratio test against every distractor loses more true matches than the
    // windowed one: the guided matcher finds more.
    EXPECT_GT(t.correct, 0.6 * t.possible) << MatcherName(kind);
    EXPECT_LT(r.correspondences_verified, guided) << MatcherName(kind);
    EXPECT_LT(t.wrong, 0.01 * t.correct + 2) << MatcherName(kind);
  }
}

TEST_F(SyntheticPair, WindowQueriesRespectRadiusAndBand) {
  // Queries predicted exactly at the truth match; shifted 50 px they must not match with a
  // 30 px radius, and an epipolar band excludes off-line candidates.
  const Pose& ta = views_[0].truth;
  const Pose& tb = views_[1].truth;
  const Eigen::Matrix3d F = FundamentalFromPoses(a_.intrinsics, ta, b_.intrinsics, tb);
  std::vector<WindowQuery> exact, shifted;
  std::vector<int> where_in_b(100000, -1);
  for (uint32_t j = 0; j < b_.features.size(); ++j)
    if (views_[1].point_id[j] >= 0) where_in_b[views_[1].point_id[j]] = static_cast<int>(j);
  for (uint32_t i = 0; i < a_.features.size(); ++i) {
    const int id = views_[0].point_id[i];
    if (id < 0 || where_in_b[id] < 0) continue;
    const Eigen::Vector2d x2 = b_.points[where_in_b[id]].cast<double>();
    exact.push_back({i, x2});
    shifted.push_back({i, x2 + Eigen::Vector2d(50, 0)});
  }
  const DescriptorTests tests(options_.descriptor);
  const auto m1 = MatchInWindows(a_, b_, exact, 30, &F, 15, tests);
  EXPECT_GT(m1.size(), 0.95 * exact.size());
  const auto m2 = MatchInWindows(a_, b_, shifted, 30, nullptr, 0, tests);
  for (const auto& m : m2) EXPECT_NE(views_[0].point_id[m.index1], views_[1].point_id[m.index2]);
  std::set<uint32_t> used;
  for (const auto& m : m1) EXPECT_TRUE(used.insert(m.index2).second);  // one-to-one
}

TEST_F(SyntheticPair, MatchPairsRunsAllMatchersWithStatistics) {
  const std::vector<MatchImage> images = {a_, b_};
  for (MatcherKind kind :
       {MatcherKind::kFlannKdTree, MatcherKind::kHomography, MatcherKind::kDem}) {
    const MatchingRun run =
        MatchPairs(images, {{0, 1}}, kind, &scene_, 20, options_, Progress::Null());
    const MatchingStatistics& s = run.statistics;
    EXPECT_EQ(s.method, MatcherName(kind));
    EXPECT_EQ(s.pairs_verified, 1u);
    EXPECT_GT(s.correspondences_verified, 500u);
    EXPECT_GE(s.correspondences_all, s.correspondences_verified);
    EXPECT_NEAR(s.mean_observations_per_point, 2.0, 1e-9);
    EXPECT_GT(s.matching_s, 0);
    if (kind == MatcherKind::kDem) {
      EXPECT_GT(s.adjustment_s, 0);
      EXPECT_LE(s.prediction_after_median_px, 0.25 * s.prediction_before_median_px);
    }
  }
  EXPECT_THROW(
      MatchPairs(images, {{0, 1}}, MatcherKind::kDem, nullptr, 0, options_, Progress::Null()),
      InputError);
  EXPECT_THROW(
      MatchPairs(images, {{0, 2}}, MatcherKind::kDem, &scene_, 0, options_, Progress::Null()),
      InputError);
  Progress cancelled;
  cancelled.RequestCancel();
  EXPECT_THROW(MatchPairs(images, {{0, 1}}, MatcherKind::kDem, &scene_, 0, options_, cancelled),
               Cancelled);
}

// Issue 19: a part of a run's pairs matched alone (on another rank, on its own image list) gives
// the run's results when seeded by the pairs' indices in the run, and the statistics over all
// results are MatchPairs' statistics.
TEST_F(SyntheticPair, APartOfTheRunMatchedAloneGivesTheRunsResults) {
  const std::vector<MatchImage> images = {a_, b_};
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {1, 0}};
  for (MatcherKind kind : {MatcherKind::kHomography, MatcherKind::kDem}) {
    const MatchingRun run =
        MatchPairs(images, pairs, kind, &scene_, 20, options_, Progress::Null());
    const std::vector<MatchImage> part = {b_, a_};  // the second pair, b first
    const std::vector<PairResult> r =
        MatchPairList(part, {{0, 1}}, kind, &scene_, 20, options_, Progress::Null(), {1});
    ASSERT_EQ(r.size(), 1u);
    const PairResult& want = run.pairs[1];
    EXPECT_EQ(r[0].ok, want.ok);
    EXPECT_GT(want.matches.matches.size(), 100u);
    ASSERT_EQ(r[0].matches.matches.size(), want.matches.matches.size());
    for (size_t m = 0; m < want.matches.matches.size(); ++m) {
      EXPECT_EQ(r[0].matches.matches[m].index1, want.matches.matches[m].index1);
      EXPECT_EQ(r[0].matches.matches[m].index2, want.matches.matches[m].index2);
    }
    EXPECT_EQ(r[0].correspondences_all, want.correspondences_all);
    EXPECT_EQ(r[0].error_before_px, want.error_before_px);
    EXPECT_EQ(r[0].error_after_px, want.error_after_px);
    const MatchingStatistics s = SummarizePairs(images, pairs, kind, run.pairs);
    EXPECT_EQ(s.correspondences_all, run.statistics.correspondences_all);
    EXPECT_EQ(s.correspondences_verified, run.statistics.correspondences_verified);
    EXPECT_EQ(s.pairs_verified, run.statistics.pairs_verified);
    EXPECT_EQ(s.prediction_before_median_px, run.statistics.prediction_before_median_px);
    EXPECT_EQ(s.prediction_after_median_px, run.statistics.prediction_after_median_px);
    EXPECT_EQ(s.tracks, run.statistics.tracks);
  }
  EXPECT_THROW(
      MatchPairList(images, pairs, MatcherKind::kDem, &scene_, 20, options_, Progress::Null(), {0}),
      InternalError);
}

}  // namespace
}  // namespace aerotri::matching

namespace aerotri::matching {
namespace {

TEST(ReconstructingMatcher, ThreeViewTracksAndRefinedPoses) {
  const testing::WavyScene scene(20, 15, 60);
  testing::SynthOptions so;
  so.views = 3;
  so.spacing_m = 100;
  so.seed = 21;
  const auto views = testing::MakeSurvey(scene, so);
  std::vector<MatchImage> images;
  for (size_t v = 0; v < views.size(); ++v)
    images.push_back(testing::ToMatchImage(views[v], "v" + std::to_string(v)));
  MatchingOptions o;
  const ReconstructingRun r =
      MatchReconstructing(images, {{0, 1}, {1, 2}, {0, 2}}, scene, o, Progress::Null());
  ASSERT_FALSE(r.tracks.empty());
  size_t correct = 0, wrong = 0, three = 0;
  for (const auto& t : r.tracks) {
    ASSERT_GE(t.size(), 2u);
    three += t.size() == 3;
    const int id = views[t[0].first].point_id[t[0].second];
    bool same = id >= 0;
    for (const auto& [v, f] : t) same = same && views[v].point_id[f] == id;
    (same ? correct : wrong)++;
  }
  EXPECT_GT(correct, 1000u);
  EXPECT_LT(wrong, 0.02 * correct);
  EXPECT_GT(three, 300u);  // points seen in all three views are found in all three
  EXPECT_GT(r.run.statistics.mean_observations_per_point, 2.1);
  EXPECT_LE(r.run.statistics.prediction_after_median_px,
            0.5 * r.run.statistics.prediction_before_median_px);
  // Images after the first are resected against the scene points: closer to the truth.
  for (size_t k = 1; k < r.order.size(); ++k) {
    const int v = r.order[k];
    EXPECT_LT(RotationAngleDeg(r.refined[v].R_cam_from_world, views[v].truth.R_cam_from_world),
              RotationAngleDeg(views[v].measured.R_cam_from_world, views[v].truth.R_cam_from_world))
        << "view " << v;
  }
}

}  // namespace
}  // namespace aerotri::matching

namespace aerotri::matching {
namespace {

TEST(ReconstructingMatcher, CameraGroupIsAdjustedAsOneRigidBody) {
  // Views 1-3 form a camera group (a rig): their measured poses are the truth moved by ONE
  // common rigid error (0.4 deg, 4 m), as from a shared GNSS/INS. View 0 seeds the points.
  const testing::WavyScene scene(20, 15, 60);
  testing::SynthOptions so;
  so.views = 4;
  so.spacing_m = 80;
  so.seed = 31;
  so.position_noise_m = 0.5;
  so.rotation_noise_deg = 0.05;
  auto views = testing::MakeSurvey(scene, so);
  const Eigen::Matrix3d Re =
      Eigen::AngleAxisd(0.4 * M_PI / 180, Eigen::Vector3d(1, 2, 0.5).normalized()).matrix();
  const Eigen::Vector3d te(3, -2, 2), centre = views[2].truth.C;
  for (int v = 1; v < 4; ++v) {
    views[v].measured.C = Re * (views[v].truth.C - centre) + centre + te;
    views[v].measured.R_cam_from_world = views[v].truth.R_cam_from_world * Re.transpose();
  }
  std::vector<MatchImage> images;
  for (size_t v = 0; v < views.size(); ++v) {
    images.push_back(testing::ToMatchImage(views[v], "v" + std::to_string(v)));
    if (v > 0) images.back().group = 0;
  }
  const std::vector<std::pair<int, int>> pairs = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  const ReconstructingRun r =
      MatchReconstructing(images, pairs, scene, MatchingOptions{}, Progress::Null());
  ASSERT_EQ(r.order.front(), 0);
  for (int v = 1; v < 4; ++v) {
    const double measured =
        RotationAngleDeg(views[v].measured.R_cam_from_world, views[v].truth.R_cam_from_world);
    const double refined =
        RotationAngleDeg(r.refined[v].R_cam_from_world, views[v].truth.R_cam_from_world);
    EXPECT_LT(refined, 0.5 * measured) << "view " << v;
    EXPECT_LT((r.refined[v].C - views[v].truth.C).norm(),
              0.5 * (views[v].measured.C - views[v].truth.C).norm())
        << "view " << v;
  }
  // The group moved rigidly: the members' relative poses are still the measured ones.
  for (int v = 2; v < 4; ++v) {
    const Eigen::Matrix3d rel_m =
        views[v].measured.R_cam_from_world * views[1].measured.R_cam_from_world.transpose();
    const Eigen::Matrix3d rel_r =
        r.refined[v].R_cam_from_world * r.refined[1].R_cam_from_world.transpose();
    EXPECT_LT(RotationAngleDeg(rel_m, rel_r), 1e-4);
    const Eigen::Vector3d t_m =
        views[1].measured.R_cam_from_world * (views[v].measured.C - views[1].measured.C);
    const Eigen::Vector3d t_r = r.refined[1].R_cam_from_world * (r.refined[v].C - r.refined[1].C);
    EXPECT_LT((t_m - t_r).norm(), 1e-6);
  }
  EXPECT_GT(r.tracks.size(), 1000u);
}

}  // namespace
}  // namespace aerotri::matching
