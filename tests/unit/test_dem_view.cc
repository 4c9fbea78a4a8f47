// Back-projection and scene views against independent truth: analytic ray-plane intersections,
// round trips through the camera model, and the AABB ray cast as the truth for hidden-region
// removal (on a height field, each image ray sees exactly one face).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/dem/view.h"

using namespace aerotri;
using namespace aerotri::dem;

namespace {

EnuBox Box(double half) {
  return EnuBox(Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, half));
}

// Camera at C looking north, tilted forward from nadir by tilt_deg, then turned by yaw_deg
// (counter-clockwise seen from above, 0 = looking north).
Pose LookingNorth(const Eigen::Vector3d& C, double tilt_deg, double yaw_deg = 0.0) {
  const double t = tilt_deg * M_PI / 180.0;
  Eigen::Matrix3d R;
  R.row(0) << 1, 0, 0;
  R.row(1) << 0, -std::cos(t), -std::sin(t);
  R.row(2) << 0, std::sin(t), -std::cos(t);
  const double y = yaw_deg * M_PI / 180.0;
  Eigen::Matrix3d Rz;
  Rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  Pose p;
  p.C = C;
  p.R_cam_from_world = R * Rz.transpose();
  return p;
}

Intrinsics Camera(bool distorted) {
  Intrinsics k = Intrinsics::Ideal(1000, 800, 900.0);
  if (distorted) {
    k.k1 = -0.06;
    k.k2 = 0.01;
    k.p1 = 0.0005;
  }
  return k;
}

bool InsideRing(const Polygon2& r, const Eigen::Vector2d& p) {
  bool in = false;
  for (size_t i = 0, j = r.size() - 1; i < r.size(); j = i++) {
    if ((r[i].y() > p.y()) != (r[j].y() > p.y()) &&
        p.x() < (r[j].x() - r[i].x()) * (p.y() - r[i].y()) / (r[j].y() - r[i].y()) + r[i].x())
      in = !in;
  }
  return in;
}

bool InsidePiece(const ViewPiece& piece, const Eigen::Vector2d& p) {
  if (!piece.complex()) return InsideRing(piece.xy, p);
  for (const auto& pwh : piece.xy_set) {
    if (!InsideRing(pwh.outer, p)) continue;
    bool in_hole = false;
    for (const auto& h : pwh.holes) in_hole |= InsideRing(h, p);
    if (!in_hole) return true;
  }
  return false;
}

DemGrid SrtmGrid(double half) {
  const geo::LocalFrame frame({44.27, -71.30, 300.0});
  DemLoadOptions lo;
  lo.margin_m = 0;
  return LoadDem(std::string(AEROTRI_SHARED_DIR) + "/data/dem/N44W072.hgt", VerticalDatum::kEgm96,
                 frame, Box(half), lo, Progress::Null());
}

}  // namespace

TEST(DemView, TiltedPlanarDemBackProjectsLikeTheAnalyticPlane) {
  const double z0 = 120.0, slope = std::tan(10.0 * M_PI / 180.0);
  const DemGrid grid =
      DemGrid::FromFunction(Box(3000), 100.0, [&](double x, double) { return z0 + slope * x; });
  const DemSurface full = DemSurface::FromGrid(grid, {}, Progress::Null());
  TinOptions simplify;
  simplify.max_faces = 1500;
  const DemSurface coarse = DemSurface::FromGrid(grid, simplify, Progress::Null());
  const Intrinsics k = Camera(true);
  const Pose pose = LookingNorth({100, -200, 1500}, 20.0, 30.0);
  const Eigen::Vector3d n(-slope, 0, 1);
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      const Eigen::Vector2d px(i * 99.9, j * 79.9);
      const Eigen::Vector3d d = PixelRay(k, pose, px);
      const double t = (z0 - n.dot(pose.C)) / n.dot(d);
      const Eigen::Vector3d truth = pose.C + t * d;
      for (const DemSurface* s : {&full, &coarse}) {
        const auto X = BackProjectToDem(k, pose, px, *s);
        ASSERT_TRUE(X.has_value()) << px.transpose();
        EXPECT_LT((*X - truth).norm(), 1e-3) << px.transpose();
      }
    }
  }
}

TEST(DemView, BackProjectionThenProjectionReturnsToThePixel) {
  const DemSurface s = DemSurface::FromGrid(SrtmGrid(3000), {}, Progress::Null());
  const Intrinsics k = Camera(true);
  const Pose pose = LookingNorth({0, -1500, 3200}, 15.0);
  double worst_dem = 0, worst_plane = 0;
  for (int i = 0; i <= 14; ++i) {
    for (int j = 0; j <= 14; ++j) {
      const Eigen::Vector2d px(i * 999.0 / 14, j * 799.0 / 14);
      const auto X = BackProjectToDem(k, pose, px, s);
      ASSERT_TRUE(X.has_value());
      const auto back = ProjectPoint(k, pose, *X);
      ASSERT_TRUE(back.has_value());
      worst_dem = std::max(worst_dem, (*back - px).norm());
      const auto P = BackProjectToPlane(k, pose, px, 500.0);
      ASSERT_TRUE(P.has_value());
      EXPECT_NEAR(P->z(), 500.0, 1e-9);
      worst_plane = std::max(worst_plane, (*ProjectPoint(k, pose, *P) - px).norm());
    }
  }
  EXPECT_LT(worst_dem, 0.01);
  EXPECT_LT(worst_plane, 0.01);
}

TEST(DemView, ObliqueCameraWithHorizonGivesAFiniteClippedRegion) {
  const Intrinsics k = Camera(false);
  // 80 deg from nadir with a +-24 deg vertical field of view: the horizon crosses the image.
  const Pose pose = LookingNorth({0, 0, 200}, 80.0);
  EXPECT_FALSE(BackProjectToPlane(k, pose, {500, 0}, 0.0).has_value());  // sky
  const auto ground = BackProjectToPlane(k, pose, {500, 799}, 0.0);
  ASSERT_TRUE(ground.has_value());
  EXPECT_GT(ground->y(), 0.0);  // in front (north), not behind the camera
  EXPECT_FALSE(BackProjectToPlane(k, pose, {500, 799}, 0.0, 100.0).has_value());  // too far

  ViewOptions opt;
  const SceneView v = ViewPlane(k, pose, 0.0, opt);
  ASSERT_TRUE(v.valid);
  ASSERT_EQ(v.pieces.size(), 1u);
  EXPECT_GT(v.visible_area, 0.05 * v.image_area);
  EXPECT_LT(v.visible_area, 0.9 * v.image_area);
  const double range = opt.horizon_range_factor * 200.0;
  for (const auto& p : v.pieces[0].xy) {
    ASSERT_TRUE(p.allFinite());
    EXPECT_LE(p.norm(), range + 1e-6);
    EXPECT_GT(p.y(), 0.0);
  }
  EXPECT_GT(v.box.max().y(), 0.5 * range);  // it does reach far out
  EXPECT_TRUE(IsConvex(v.pieces[0].xy));

  // The same on a flat DEM: finite, and no larger than the plane's region.
  const DemSurface flat = DemSurface::FromGrid(
      DemGrid::FromFunction(Box(5000), 100.0, [](double, double) { return 0.0; }), {},
      Progress::Null());
  const SceneView d = ViewDem(k, pose, flat, opt);
  ASSERT_TRUE(d.valid);
  EXPECT_NEAR(d.visible_area, v.visible_area, 1e-9 * v.image_area);
  // A camera looking straight up sees nothing.
  const Pose up = LookingNorth({0, 0, 200}, 180.0);
  EXPECT_FALSE(ViewPlane(k, up, 0.0).valid);
  EXPECT_FALSE(ViewDem(k, up, flat).valid);
}

TEST(DemView, HiddenRegionsAreRemovedExactlyOnce) {
  // A 400 m Gaussian hill on flat ground seen obliquely from the south: the hill hides ground
  // behind it and its own far side.
  const DemGrid grid = DemGrid::FromFunction(Box(4000), 50.0, [](double x, double y) {
    return 400.0 * std::exp(-(x * x + (y - 600) * (y - 600)) / (2 * 250.0 * 250.0));
  });
  const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
  const Intrinsics k = Camera(false);
  const Pose pose = LookingNorth({0, -300, 600}, 50.0);
  const SceneView v = ViewDem(k, pose, s);
  ASSERT_TRUE(v.valid);
  EXPECT_GT(v.occluded_faces, 10u);
  // Every ray of this image hits terrain, so the visible pieces tile the image exactly.
  EXPECT_NEAR(v.visible_area / v.image_area, 1.0, 1e-6);
  // The ray cast decides which face each pixel sees; exactly that face's piece must claim it.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(0, 999), uy(0, 799);
  int agree = 0, total = 0;
  for (int n = 0; n < 400; ++n) {
    const Eigen::Vector2d px(ux(rng), uy(rng));
    const auto hit = s.IntersectRay(pose.C, PixelRay(k, pose, px));
    ASSERT_TRUE(hit.has_value());
    const Eigen::Vector3d d = PixelRay(k, pose, px);
    int claims = 0, claimer = -1;
    for (const auto& piece : v.pieces) {
      const Eigen::Vector3d& pl = piece.plane;
      const double t = (pl[0] + pl[1] * pose.C.x() + pl[2] * pose.C.y() - pose.C.z()) /
                       (d.z() - pl[1] * d.x() - pl[2] * d.y());
      if (!(t > 0)) continue;
      if (InsidePiece(piece, (pose.C + t * d).head<2>())) {
        ++claims;
        claimer = piece.face;
      }
    }
    ++total;
    agree += claims == 1 && claimer == hit->face;
  }
  EXPECT_GE(agree, total * 99 / 100);
}

TEST(DemView, FrustumBoxContainsTheSeenTerrain) {
  const DemSurface s = DemSurface::FromGrid(SrtmGrid(4000), {}, Progress::Null());
  const Intrinsics k = Camera(true);
  ViewOptions opt;
  // Above the top plane, and inside the slab (camera below the summit, looking at it).
  for (const Pose& pose : {LookingNorth({-1000, -2000, s.top() + 800}, 25.0, -20.0),
                           LookingNorth({0, -3000, 0.5 * (s.top() + s.bottom())}, 85.0)}) {
    const auto box = FrustumBox(k, pose, s.bottom(), s.top(), s.extent(), opt);
    ASSERT_TRUE(box.has_value());
    int hits = 0;
    for (int i = 0; i <= 20; ++i)
      for (int j = 0; j <= 20; ++j) {
        const auto X = BackProjectToDem(k, pose, {i * 49.95, j * 39.95}, s);
        if (!X) continue;
        const double range = opt.horizon_range_factor * (pose.C.z() - s.bottom());
        if ((*X - pose.C).head<2>().norm() > range) continue;
        ++hits;
        EXPECT_TRUE(box->exteriorDistance(X->head<2>()) < 1e-6) << X->transpose();
      }
    EXPECT_GT(hits, 100);
  }
}
