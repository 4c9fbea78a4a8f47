// The fast back-projection (IntersectHeightField, IntersectNear, BackProjectAll) on the product's
// DemScene over a DEM with relief: a wavy terrain with a steep ridge (slopes up to 2.3). The
// truth is the plain ray cast through the TIN (DemScene::Intersect, CGAL's AABB tree), which
// does not use the height field, and the analytic plane for PlaneScene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <random>

#include "core/dem/surface.h"
#include "core/matching/matcher.h"
#include "core/matching/stage.h"

namespace aerotri::matching {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 50 m base, +-15 m waves of 60 m, and a 40 m Gaussian ridge along y at x = 100 (sigma 15 m:
// flanks of slope up to 40 sqrt(2 / e) / 15 = 2.3).
double Terrain(double x, double y) {
  const double r = (x - 100) / 15;
  return 50 + 15 * std::sin(x / 60) * std::cos(y / 60) + 40 * std::exp(-r * r);
}

class BackProjectDem : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const dem::DemGrid grid = dem::DemGrid::FromFunction(
        dem::EnuBox(Eigen::Vector2d(-400, -400), Eigen::Vector2d(400, 400)), 2.0, Terrain);
    surface_ = new std::shared_ptr<const dem::DemSurface>(std::make_shared<const dem::DemSurface>(
        dem::DemSurface::FromGrid(grid, dem::TinOptions{}, Progress::Null())));
    scene_ = new DemScene(*surface_);
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete surface_;
  }
  static std::shared_ptr<const dem::DemSurface>* surface_;
  static DemScene* scene_;
};
std::shared_ptr<const dem::DemSurface>* BackProjectDem::surface_ = nullptr;
DemScene* BackProjectDem::scene_ = nullptr;

// Rays from a camera at 500 m over the block: every fast hit lies within 1 cm of the ray cast
// (1 mm is the iteration's bound), the fast path serves the rays over the waves, the rays that
// cross the ridge's flanks fall back, and IntersectNear equals the ray cast within 1 cm always.
TEST_F(BackProjectDem, FastHitsAreTheRayCastsHits) {
  const DemScene& scene = *scene_;
  // Off the grid's lines: Simple_cartesian ray casts can slip through an edge that a ray runs
  // exactly over (e.g. from (40, 10) along (-1, -1)), and the cast is the truth here.
  const Eigen::Vector3d C(40.37, 10.61, 550);
  size_t fast = 0, fallback = 0, fallback_near_ridge = 0;
  double worst = 0;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      const Eigen::Vector3d ray(0.03 * i, 0.03 * j, -1);
      const auto truth = scene.Intersect(C, ray);
      ASSERT_TRUE(truth) << i << " " << j;
      // Started high above, at the hit's height and far below: the start does not matter.
      for (double start : {kNaN, 120.0, truth->z(), 0.0}) {
        const auto X = IntersectHeightField(scene, C, ray, start);
        if (X) {
          ++fast;
          worst = std::max(worst, (*X - *truth).norm());
        } else {
          ++fallback;
          if (std::abs(truth->x() - 100) < 60) ++fallback_near_ridge;
        }
        const auto near = IntersectNear(scene, C, ray, Eigen::Vector3d(0, 0, start));
        ASSERT_TRUE(near);
        EXPECT_LT((*near - *truth).norm(), 0.01) << i << " " << j << " " << start;
      }
    }
  std::printf("%zu fast, %zu fallback (%zu near the ridge), worst %.2e m\n", fast, fallback,
              fallback_near_ridge, worst);
  EXPECT_LT(worst, 1e-3);
  // 41 x 41 rays x 4 starts; the ridge's band (|x - 100| < 60 m) is about a fifth of the
  // footprint: the others converge.
  EXPECT_GT(fast, 0.6 * 41 * 41 * 4) << fast << " fast, " << fallback << " fallback";
  EXPECT_GT(fallback, 0u);
  EXPECT_EQ(fallback_near_ridge, fallback);
}

// A ray that enters the ridge's near flank and, behind the ridge, would meet the valley floor
// again: the hit is the first one (the ridge). A plain fixed point z <- h started at the valley
// floor converges to the occluded far point; IntersectHeightField refuses (the slope condition
// fails over the segment) and IntersectNear falls back to the ray cast.
TEST_F(BackProjectDem, OccludedFixedPointIsNotTaken) {
  const DemScene& scene = *scene_;
  // Along y = 30 pi (+ 0.01) the waves vanish: the terrain is the ridge on a 50 m floor.
  const double y = 30 * M_PI + 0.01;
  const Eigen::Vector3d C(0.013, y, 200);
  const Eigen::Vector3d ray = Eigen::Vector3d(130, 0, -150).normalized();
  const auto truth = scene.Intersect(C, ray);
  ASSERT_TRUE(truth);
  EXPECT_GT(truth->x(), 90);  // on the near flank of the ridge (peak at x = 100, 90 m high)
  EXPECT_LT(truth->x(), 100);
  EXPECT_GT(truth->z(), 80);
  // The naive fixed point from the valley floor's height ends behind the ridge.
  double z = 50;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d X = C + (z - C.z()) / ray.z() * ray;
    z = *scene.Height(X.x(), X.y());
  }
  const Eigen::Vector3d naive = C + (z - C.z()) / ray.z() * ray;
  ASSERT_GT(naive.x(), 120);  // a second intersection exists: the case is a real occlusion
  EXPECT_LT(std::abs(*scene.Height(naive.x(), naive.y()) - naive.z()), 0.01);
  EXPECT_FALSE(IntersectHeightField(scene, C, ray, 50.0));
  const auto near = IntersectNear(scene, C, ray, naive);
  ASSERT_TRUE(near);
  EXPECT_LT((*near - *truth).norm(), 0.01);
}

// A shallow ray over the waves alone (run 3.04 m per metre of descent against their slope
// 0.25: q = 0.76) converges to the ray cast's hit; the same ray across the ridge (slope 2.3)
// falls back. Rays pointing up, of zero length, or from below the surface's lowest point never
// take the fast path.
TEST_F(BackProjectDem, ShallowUpwardAndUndergroundRays) {
  const DemScene& scene = *scene_;
  const Eigen::Vector3d shallow(-3, 0.5, -1);
  const Eigen::Vector3d C(0, 0, 150);
  const auto truth = scene.Intersect(C, shallow);
  ASSERT_TRUE(truth);
  EXPECT_LT(truth->x(), -150);
  const auto X = IntersectHeightField(scene, C, shallow, kNaN);
  ASSERT_TRUE(X);
  EXPECT_LT((*X - *truth).norm(), 1e-3);
  const Eigen::Vector3d across(3, 0.5, -1);
  ASSERT_TRUE(scene.Intersect(C, across));
  EXPECT_FALSE(IntersectHeightField(scene, C, across, kNaN));
  EXPECT_FALSE(IntersectHeightField(scene, C, Eigen::Vector3d(0.1, 0, 1), kNaN));
  EXPECT_FALSE(IntersectHeightField(scene, C, Eigen::Vector3d(0, 0, 0), kNaN));
  // The surface's lowest point is about 35 m; a camera at 20 m sees it from below.
  EXPECT_FALSE(
      IntersectHeightField(scene, Eigen::Vector3d(0, 0, 20), Eigen::Vector3d(0, 0, -1), kNaN));
}

// The bound holds: sampled heights in random boxes lie in [min_z, max_z], and height
// differences along segments in the box stay within max_slope times their length.
TEST_F(BackProjectDem, BoundIsConservative) {
  const DemScene& scene = *scene_;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-390, 390), w(1, 60), f(0, 1);
  for (int b = 0; b < 200; ++b) {
    const Eigen::Vector2d lo(u(rng), u(rng));
    const Eigen::AlignedBox2d box(lo, lo + Eigen::Vector2d(w(rng), w(rng)));
    const auto bound = scene.Bound(box);
    ASSERT_TRUE(bound);
    auto sample = [&]() -> Eigen::Vector2d {
      const double x = box.min().x() + f(rng) * box.sizes().x();
      const double y = box.min().y() + f(rng) * box.sizes().y();
      return {std::min(x, 400.0), std::min(y, 400.0)};
    };
    for (int k = 0; k < 50; ++k) {
      const Eigen::Vector2d p = sample(), q = sample();
      const auto hp = scene.Height(p.x(), p.y()), hq = scene.Height(q.x(), q.y());
      ASSERT_TRUE(hp && hq);
      EXPECT_GE(*hp, bound->min_z - 1e-9);
      EXPECT_LE(*hp, bound->max_z + 1e-9);
      EXPECT_LE(std::abs(*hp - *hq), bound->max_slope * (p - q).norm() + 1e-9);
    }
  }
  // The ridge's flank is in the bound of a box over it, the waves' slope elsewhere.
  EXPECT_GT(
      scene.Bound(Eigen::AlignedBox2d(Eigen::Vector2d(80, 0), Eigen::Vector2d(90, 10)))->max_slope,
      2.0);
  EXPECT_LT(scene.Bound(Eigen::AlignedBox2d(Eigen::Vector2d(-300, 0), Eigen::Vector2d(-280, 10)))
                ->max_slope,
            0.3);
  EXPECT_FALSE(
      scene.Bound(Eigen::AlignedBox2d(Eigen::Vector2d(500, 500), Eigen::Vector2d(510, 510))));
}

// BackProjectAll on an image over the ridge: every feature's point is the ray cast's within
// 1 cm, and two calls give bit-identical points (the start is the previous hit, in feature
// order).
TEST_F(BackProjectDem, BackProjectAllMatchesTheRayCast) {
  const DemScene& scene = *scene_;
  const Intrinsics k = Intrinsics::Ideal(1000, 750, 1000);
  Pose pose;
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;  // nadir: camera x east, y south, z down
  pose.R_cam_from_world = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).matrix() * R;
  pose.C = Eigen::Vector3d(80, 0, 450);
  FeatureSet features;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> px(0, 999), py(0, 749);
  const std::vector<uint8_t> desc(128, 1);
  for (int i = 0; i < 3000; ++i) features.Add({px(rng), py(rng), 4, 0}, desc.data());
  const MatchImage im = MatchImage::Make("v", k, pose, features);
  const auto X = BackProjectAll(im, scene);
  const auto again = BackProjectAll(im, scene);
  ASSERT_EQ(X.size(), im.features.size());
  size_t fast = 0;
  for (uint32_t i = 0; i < X.size(); ++i) {
    const Eigen::Vector3d ray = UndistortedPixelRay(im.K_inv, pose, im.points[i].cast<double>());
    const auto truth = scene.Intersect(pose.C, ray);
    ASSERT_EQ(X[i].has_value(), truth.has_value()) << i;
    if (!truth) continue;
    EXPECT_LT((*X[i] - *truth).norm(), 0.01) << i;
    ASSERT_TRUE(again[i]);
    EXPECT_EQ(X[i]->x(), again[i]->x());
    EXPECT_EQ(X[i]->y(), again[i]->y());
    EXPECT_EQ(X[i]->z(), again[i]->z());
    if (IntersectHeightField(scene, pose.C, ray, kNaN)) ++fast;
  }
  std::printf("BackProjectAll: %zu of %zu rays fast\n", fast, X.size());
  // The footprint (about 450 x 340 m) spans the ridge: some rays fall back, most do not.
  EXPECT_GT(fast, X.size() / 2);
  EXPECT_LT(fast, X.size());
}

// On a plane the fast path is exact: the analytic hit C + s ray with s = (h - C.z) / ray.z.
TEST(BackProjectPlane, FastHitIsTheAnalyticHit) {
  const PlaneScene plane(12.5);
  const Eigen::Vector3d C(3, -4, 300);
  for (const Eigen::Vector3d& ray :
       {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0.4, -0.3, -1), Eigen::Vector3d(5, 2, -1)}) {
    const auto X = IntersectHeightField(plane, C, ray, kNaN);
    ASSERT_TRUE(X);
    const Eigen::Vector3d truth = C + (12.5 - C.z()) / ray.z() * ray;
    EXPECT_LT((*X - truth).norm(), 1e-6);
  }
}

}  // namespace
}  // namespace aerotri::matching
