// Matching machinery against brute force and analytic geometry: kd-tree window queries,
// descriptor distances with early exit, the distance and ratio tests, bucketing, Sampson
// verification, plane homography and F from poses.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "core/matching/bucketing.h"
#include "core/matching/descriptor_search.h"
#include "core/matching/geometry.h"
#include "core/matching/kdtree2d.h"
#include "core/matching/verification.h"
#include "tests/unit/test_matching_support.h"

namespace aerotri::matching {
namespace {

TEST(KdTree2D, RadiusAndBoxQueriesEqualBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1000);
  std::vector<Eigen::Vector2f> pts(5000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  for (int k = 0; k < 50; ++k) pts.push_back(pts[k]);  // duplicates
  const KdTree2D tree(pts);
  std::vector<uint32_t> got;
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector2f c(u(rng) * 1.2f - 100, u(rng) * 1.2f - 100);
    const float r = u(rng) / 10;
    tree.RadiusSearch(c, r, &got);
    std::vector<uint32_t> want;
    for (uint32_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - c).squaredNorm() <= r * r) want.push_back(i);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
    const Eigen::Vector2f lo = c, hi = c + Eigen::Vector2f(r, 2 * r);
    tree.BoxSearch(lo, hi, &got);
    want.clear();
    for (uint32_t i = 0; i < pts.size(); ++i)
      if (pts[i].x() >= lo.x() && pts[i].x() <= hi.x() && pts[i].y() >= lo.y() &&
          pts[i].y() <= hi.y())
        want.push_back(i);
    std::sort(got.begin(), got.end());
    EXPECT_EQ(got, want);
  }
  KdTree2D empty{std::vector<Eigen::Vector2f>{}};
  empty.RadiusSearch({0, 0}, 10, &got);
  EXPECT_TRUE(got.empty());
}

TEST(DescriptorSearch, DistanceAndEarlyExit) {
  std::mt19937 rng(5);
  for (int k = 0; k < 100; ++k) {
    const auto a = testing::RandomDescriptor(rng), b = testing::RandomDescriptor(rng);
    int naive = 0;
    for (int i = 0; i < 128; ++i) naive += (a[i] - b[i]) * (a[i] - b[i]);
    EXPECT_EQ(SquaredDistanceU8(a.data(), b.data()), naive);
    const int bound = naive / 3;
    EXPECT_GE(SquaredDistanceU8(a.data(), b.data(), bound), bound);
    EXPECT_EQ(SquaredDistanceU8(a.data(), b.data(), naive + 1), naive);
  }
}

TEST(DescriptorSearch, NearestTwoEqualsBruteForce) {
  std::mt19937 rng(6);
  FeatureSet set;
  for (int i = 0; i < 300; ++i) set.Add({}, testing::RandomDescriptor(rng).data());
  DescriptorTestOptions loose;
  loose.max_distance = 2.0;
  loose.max_ratio = 1.0;
  const DescriptorTests tests(loose);  // bound beyond any distance: exact two nearest
  for (int q = 0; q < 50; ++q) {
    const std::vector<uint8_t> base(set.Descriptor(q * 3), set.Descriptor(q * 3) + 128);
    const auto query = testing::Perturb(base, 0.1, rng);
    std::vector<uint32_t> cand;
    for (uint32_t i = q; i < 300; i += 2) cand.push_back(i);
    std::vector<int> d;
    for (uint32_t c : cand) d.push_back(SquaredDistanceU8(query.data(), set.Descriptor(c)));
    std::vector<int> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    const NearestTwo n = FindNearestTwo(query.data(), set, cand, tests);
    ASSERT_GE(n.best, 0);
    EXPECT_EQ(n.best_sq, sorted[0]);
    EXPECT_EQ(n.second_sq, sorted[1]);
    EXPECT_EQ(d[n.best], sorted[0]);
  }
}

// Unit vectors at a chosen angle: a = e0, b = cos t e0 + sin t e1; |a - b| = 2 sin(t/2).
std::vector<uint8_t> AtDistance(double dist) {
  const double t = 2 * std::asin(dist / 2);
  std::vector<uint8_t> d(128, 0);
  // Spread over 8 components so each stays below 255/512 (saturation).
  for (int i = 0; i < 8; ++i) {
    d[i] = static_cast<uint8_t>(std::lround(512 * std::cos(t) / std::sqrt(8.0)));
    d[8 + i] = static_cast<uint8_t>(std::lround(512 * std::sin(t) / std::sqrt(8.0)));
  }
  return d;
}

TEST(DescriptorSearch, DistanceAndRatioTests) {
  const DescriptorTests tests{DescriptorTestOptions{}};  // 0.5, 0.6
  const auto query = AtDistance(0);
  auto eval = [&](double d1, double d2) {
    FeatureSet set;
    set.Add({}, AtDistance(d1).data());
    if (d2 > 0) set.Add({}, AtDistance(d2).data());
    std::vector<uint32_t> cand = {0};
    if (d2 > 0) cand.push_back(1);
    return tests.Pass(FindNearestTwo(query.data(), set, cand, tests));
  };
  EXPECT_NEAR(
      DescriptorTests::UnitDistance(SquaredDistanceU8(query.data(), AtDistance(0.4).data())), 0.4,
      0.01);
  EXPECT_TRUE(eval(0.45, -1));     // lone candidate: only the absolute test
  EXPECT_FALSE(eval(0.55, -1));    // beyond 0.5
  EXPECT_TRUE(eval(0.30, 0.55));   // ratio 0.545 < 0.6
  EXPECT_FALSE(eval(0.40, 0.60));  // ratio 0.667 > 0.6
  EXPECT_FALSE(eval(0.45, 0.70));  // ratio 0.64
  EXPECT_TRUE(eval(0.45, 1.20));   // second far away
  DescriptorTestOptions bad;
  bad.max_ratio = 1.5;
  EXPECT_FALSE(bad.Check().empty());
}

TEST(Bucketing, SpreadsDrawsAndUsesEachFeatureOnce) {
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector2f> pos;
  // Dense corner (bucket 0,0) and a sparse rest; two buckets stay empty.
  for (int i = 0; i < 2000; ++i) pos.push_back({u(rng) * 100, u(rng) * 100});
  for (int bx = 0; bx < 4; ++bx)
    for (int by = 0; by < 4; ++by) {
      if ((bx == 3 && by == 3) || (bx == 2 && by == 3) || (bx == 0 && by == 0)) continue;
      for (int i = 0; i < 20; ++i)
        pos.push_back({bx * 100 + u(rng) * 100, by * 100 + u(rng) * 100});
    }
  std::vector<uint32_t> cand(pos.size());
  std::iota(cand.begin(), cand.end(), 0u);
  BucketGrid grid{Eigen::AlignedBox2f(Eigen::Vector2f(0, 0), Eigen::Vector2f(400, 400)), 4, 4};
  const auto sel = SelectByBuckets(pos, cand, grid, 130, 42);
  ASSERT_EQ(sel.size(), 130u);
  EXPECT_EQ(std::set<uint32_t>(sel.begin(), sel.end()).size(), sel.size());
  // 14 non-empty buckets, 130 draws: each gets 9 or 10 (round-robin), not ~ proportional.
  std::map<int, int> per_bucket;
  for (uint32_t i : sel) ++per_bucket[int(pos[i].x() / 100) + 4 * int(pos[i].y() / 100)];
  EXPECT_EQ(per_bucket.size(), 14u);
  for (auto [b, n] : per_bucket) {
    EXPECT_GE(n, 9) << "bucket " << b;
    EXPECT_LE(n, 10) << "bucket " << b;
  }
  // Asking for more than exists returns every candidate exactly once.
  const auto all = SelectByBuckets(pos, cand, grid, 100000, 1);
  EXPECT_EQ(all.size(), pos.size());
  // Different seeds draw different features from the dense bucket.
  EXPECT_NE(SelectByBuckets(pos, cand, grid, 130, 1), SelectByBuckets(pos, cand, grid, 130, 2));
  // Priorities: the highest-priority feature of every bucket comes first.
  std::vector<float> prio(pos.size(), 0);
  prio[5] = 10;
  prio[2000] = 10;
  const auto first = SelectByBuckets(pos, cand, grid, 14, 3, &prio);
  EXPECT_NE(std::find(first.begin(), first.end(), 5u), first.end());
  EXPECT_NE(std::find(first.begin(), first.end(), 2000u), first.end());
}

// Two cameras, points in general position: truth for F, homography and Sampson.
struct TwoView {
  Intrinsics k = Intrinsics::Ideal(1000, 800, 900);
  Pose p1, p2;
  TwoView() {
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // nadir
    p1.R_cam_from_world = R;
    p1.C = {0, 0, 400};
    p2.R_cam_from_world = Eigen::AngleAxisd(0.05, Eigen::Vector3d(0.3, 1, 0.2).normalized()) * R;
    p2.C = {120, 15, 395};
  }
};

TEST(Geometry, PlaneHomographyEqualsRayIntersection) {
  const TwoView tv;
  const PlaneScene plane(35);
  const Eigen::Matrix3d H = PlaneHomography(tv.k, tv.p1, tv.k, tv.p2, 35);
  const Eigen::Matrix3d K_inv = CalibrationMatrix(tv.k).inverse();
  for (double u : {0.0, 400.0, 999.0})
    for (double v : {0.0, 300.0, 799.0}) {
      const Eigen::Vector2d x(u, v);
      const auto X = plane.Intersect(tv.p1.C, UndistortedPixelRay(K_inv, tv.p1, x));
      ASSERT_TRUE(X);
      EXPECT_NEAR(X->z(), 35, 1e-9);
      const auto y = ProjectUndistorted(CalibrationMatrix(tv.k), tv.p2, *X);
      ASSERT_TRUE(y);
      EXPECT_LT((ApplyHomography(H, x) - *y).norm(), 1e-6);
    }
}

TEST(Verification, SampsonAndEpipolarDistanceAgainstTruth) {
  const TwoView tv;
  const Eigen::Matrix3d F = FundamentalFromPoses(tv.k, tv.p1, tv.k, tv.p2);
  const Eigen::Matrix3d K = CalibrationMatrix(tv.k);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-150, 150), h(0, 60);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d X(u(rng) + 60, u(rng), h(rng));
    const Eigen::Vector2d x1 = *ProjectUndistorted(K, tv.p1, X),
                          x2 = *ProjectUndistorted(K, tv.p2, X);
    EXPECT_LT(SampsonErrorPx2(F, x1, x2), 1e-12);
    // Move x2 by 2 px perpendicular to its epipolar line.
    Eigen::Vector3d l = F * x1.homogeneous();
    const Eigen::Vector2d n = Eigen::Vector2d(l.x(), l.y()).normalized();
    const Eigen::Vector2d y2 = x2 + 2 * n;
    EXPECT_NEAR(EpipolarDistance(F, x1, y2), 2, 1e-6);
    // The Sampson error shares the 4 px^2 between both images: in (0, 4].
    const double s = SampsonErrorPx2(F, x1, y2);
    EXPECT_GT(s, 1.0);
    EXPECT_LE(s, 4.0 + 1e-9);
    // Equal to cv::sampsonDistance's formula evaluated by hand.
    const Eigen::Vector3d a = x1.homogeneous(), b = y2.homogeneous(), Fa = F * a,
                          Ftb = F.transpose() * b;
    const double e = b.dot(Fa);
    EXPECT_NEAR(s, e * e / (Fa.head<2>().squaredNorm() + Ftb.head<2>().squaredNorm()), 1e-9);
  }
}

TEST(Verification, RansacSeparatesOutliersWithSampsonBound) {
  const TwoView tv;
  const Eigen::Matrix3d K = CalibrationMatrix(tv.k);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-150, 150), h(0, 60), px(0, 999);
  std::normal_distribution<double> noise(0, 0.15);
  std::vector<Eigen::Vector2d> x1, x2;
  std::vector<bool> truth;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d X(u(rng) + 60, u(rng), h(rng));
    x1.push_back(*ProjectUndistorted(K, tv.p1, X) + Eigen::Vector2d(noise(rng), noise(rng)));
    const bool inlier = i % 10 >= 3;  // 30 % outliers
    x2.push_back(inlier ? *ProjectUndistorted(K, tv.p2, X) + Eigen::Vector2d(noise(rng), noise(rng))
                        : Eigen::Vector2d(px(rng), px(rng) * 0.8));
    truth.push_back(inlier);
  }
  for (bool usac : {true, false}) {
    VerificationOptions o;
    o.use_usac = usac;
    const FundamentalResult r = EstimateFundamental(x1, x2, o);
    ASSERT_TRUE(r.ok);
    int tp = 0, fp = 0;
    for (size_t i = 0; i < x1.size(); ++i) {
      tp += r.inliers[i] && truth[i];
      fp += r.inliers[i] && !truth[i];
    }
    EXPECT_GT(tp, 0.9 * 280) << "usac " << usac;  // noise 0.15 px: nearly all below 0.25 px^2
    EXPECT_LE(fp, 3) << "usac " << usac;  // a random point rarely lands within 0.5 px of a line
    for (size_t i = 0; i < x1.size(); ++i)
      if (r.inliers[i]) {
        EXPECT_LT(SampsonErrorPx2(r.F, x1[i], x2[i]), 0.25);
      }
  }
  // Too few correspondences: not verified, no exception.
  EXPECT_FALSE(EstimateFundamental({x1.begin(), x1.begin() + 5}, {x2.begin(), x2.begin() + 5},
                                   VerificationOptions{})
                   .ok);
}

}  // namespace
}  // namespace aerotri::matching
