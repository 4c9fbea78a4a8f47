// core/sfm: union-find tracks with conflict handling, normalised DLT triangulation.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/camera/attitude.h"
#include "core/sfm/tracks.h"
#include "core/sfm/triangulation.h"

using namespace aerotri;
using namespace aerotri::sfm;

TEST(Tracks, ChainsOfMatchesBecomeOneTrack) {
  // 0:5 - 1:7 - 2:1 - 3:4 plus an isolated pair 0:9 - 2:3.
  std::vector<PairMatches> pairs = {
      {0, 1, {{5, 7}, {9, 8}}}, {1, 2, {{7, 1}}}, {2, 3, {{1, 4}}}, {0, 2, {{9, 3}}}};
  TrackStats stats;
  const auto tracks = BuildTracks(pairs, {}, &stats);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(stats.conflicting, 0u);
  const std::vector<FeatureRef> a = {{0, 5}, {1, 7}, {2, 1}, {3, 4}};
  const std::vector<FeatureRef> b = {{0, 9}, {1, 8}, {2, 3}};
  EXPECT_EQ(tracks[0].features, a);
  EXPECT_EQ(tracks[1].features, b);
  EXPECT_NEAR(stats.mean_track_length, 3.5, 1e-12);
}

TEST(Tracks, ConflictingComponentIsSplitOrDropped) {
  // 0:1 - 1:1 - 2:1 and a wrong match 2:1 - 0:2 that links two features of image 0.
  std::vector<PairMatches> pairs = {{0, 1, {{1, 1}}}, {1, 2, {{1, 1}}}, {2, 0, {{1, 2}}}};
  TrackOptions drop;
  drop.conflicts = ConflictPolicy::kDrop;
  TrackStats s1;
  EXPECT_TRUE(BuildTracks(pairs, drop, &s1).empty());
  EXPECT_EQ(s1.conflicting, 1u);
  EXPECT_EQ(s1.dropped_conflicts, 1u);

  TrackStats s2;
  const auto split = BuildTracks(pairs, {}, &s2);  // default: split
  // Greedy in (image, image) order, whatever order the pairs come in (deterministic runs):
  // (0,1) makes 0:1-1:1, (0,2) makes 0:2-2:1, and (1,2) would join them with two features of
  // image 0, so both stay as they are.
  ASSERT_EQ(split.size(), 2u);
  const std::vector<FeatureRef> first = {{0, 1}, {1, 1}};
  const std::vector<FeatureRef> second = {{0, 2}, {2, 1}};
  EXPECT_EQ(split[0].features, first);
  EXPECT_EQ(split[1].features, second);
  EXPECT_EQ(s2.split_tracks, 2u);  // both come from the one conflicting component
  EXPECT_EQ(s2.dropped_short, 0u);
  // Every track has at most one feature per image.
  for (const auto& t : split)
    for (size_t i = 1; i < t.features.size(); ++i)
      EXPECT_NE(t.features[i].image, t.features[i - 1].image);
}

TEST(Tracks, BadIndicesAreInputErrors) {
  EXPECT_THROW(BuildTracks({{0, 0, {{1, 2}}}}, {}), std::runtime_error);
  EXPECT_THROW(BuildTracks({{0, 1, {{-1, 2}}}}, {}), std::runtime_error);
  TrackOptions bad;
  bad.min_track_length = 1;
  EXPECT_FALSE(bad.Check().empty());
}

namespace {
// Nadir cameras along a strip at 500 m above ground.
std::vector<Pose> Strip(int n) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    Pose p;
    p.C = {i * 120.0 - 200.0, 15.0 * (i % 2), 500.0 + 3.0 * i};
    // Nadir: camera z down, camera y = -north.
    p.R_cam_from_world = R_cam_from_photo() * Rz(0.02 * i).transpose() * Rx(0.01 * i).transpose();
    poses.push_back(p);
  }
  return poses;
}
}  // namespace

TEST(Triangulation, ExactObservationsGiveTheTruePoint) {
  Intrinsics k = Intrinsics::Ideal(4000, 3000, 3500.0);
  k.k1 = -0.05;
  k.p2 = 1e-4;
  const auto poses = Strip(4);
  const Eigen::Vector3d X(-50.0, 40.0, 12.0);
  std::vector<ViewObservation> views;
  for (const auto& p : poses) views.push_back({&k, &p, *ProjectPoint(k, p, X)});
  TriangulationOptions opt;
  opt.refine = false;
  const auto dlt = TriangulatePoint(views, opt);
  ASSERT_TRUE(dlt.ok()) << ToString(dlt.status);
  EXPECT_NEAR((dlt.X - X).norm(), 0.0, 1e-6);
  EXPECT_LT(dlt.max_reprojection_px, 1e-6);
}

TEST(Triangulation, RefinementReducesPixelErrorUnderNoise) {
  const Intrinsics k = Intrinsics::Ideal(4000, 3000, 3500.0);
  const auto poses = Strip(5);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.5);
  double err_dlt = 0, err_ref = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const Eigen::Vector3d X(-150 + t * 1.3, -60 + 0.6 * t, 5.0 * std::sin(t));
    std::vector<ViewObservation> views;
    for (const auto& p : poses) {
      auto px = ProjectPoint(k, p, X);
      if (!px || !k.Contains(*px)) continue;
      views.push_back({&k, &p, *px + Eigen::Vector2d(noise(rng), noise(rng))});
    }
    if (views.size() < 2) continue;
    TriangulationOptions a;
    a.refine = false;
    a.min_angle_deg = 0;
    TriangulationOptions b = a;
    b.refine = true;
    const auto r1 = TriangulatePoint(views, a), r2 = TriangulatePoint(views, b);
    ASSERT_TRUE(r1.ok() && r2.ok());
    // Refined point minimises the reprojection error: never worse than the DLT.
    double c1 = 0, c2 = 0;
    for (const auto& v : views) {
      c1 += (*ProjectPoint(k, *v.pose, r1.X) - v.pixel).squaredNorm();
      c2 += (*ProjectPoint(k, *v.pose, r2.X) - v.pixel).squaredNorm();
    }
    EXPECT_LE(c2, c1 * (1 + 1e-9));
    err_dlt += (r1.X - X).squaredNorm();
    err_ref += (r2.X - X).squaredNorm();
  }
  // 0.5 px at 500 m / 3500 px: ~0.07 m ground sampling; depth error larger. Both well below 1 m.
  EXPECT_LT(std::sqrt(err_ref / trials), 1.0);
  EXPECT_LT(std::sqrt(err_dlt / trials), 1.0);
}

TEST(Triangulation, AngleAndCheiralityChecks) {
  const Intrinsics k = Intrinsics::Ideal(4000, 3000, 3500.0);
  auto poses = Strip(2);
  poses[1].C = poses[0].C + Eigen::Vector3d(1.0, 0, 0);  // 1 m baseline at 500 m: 0.11 deg
  const Eigen::Vector3d X(-200.0, 10.0, 0.0);
  std::vector<ViewObservation> views;
  for (const auto& p : poses) views.push_back({&k, &p, *ProjectPoint(k, p, X)});
  const auto r = TriangulatePoint(views, {});
  EXPECT_EQ(r.status, TriangulationStatus::kSmallAngle);
  EXPECT_NEAR(r.max_angle_deg, std::atan2(1.0, 500.0) * 180 / M_PI, 0.01);
  EXPECT_EQ(TriangulatePoint({views[0]}, {}).status, TriangulationStatus::kTooFewViews);
  EXPECT_NEAR(MaxIntersectionAngleDeg({{0, 0, 0}, {2, 0, 0}}, {1, 0, 1}), 90.0, 1e-9);
}
