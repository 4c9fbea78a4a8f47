// core/dem TIN queries against analytic surfaces (planes, where ray intersections, heights and
// distances have closed forms) and simplification on real SRTM terrain.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <thread>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/util/error.h"

using namespace aerotri;
using namespace aerotri::dem;

namespace {

// The plane z = z0 + tan(10 deg) * x, i.e. tilted 10 degrees about the y axis.
struct TiltedPlane {
  double z0 = 120.0, slope = std::tan(10.0 * M_PI / 180.0);
  double Z(double x, double) const { return z0 + slope * x; }
  Eigen::Vector3d Normal() const { return Eigen::Vector3d(-slope, 0, 1).normalized(); }
  // Analytic ray-plane intersection parameter (unit dir).
  double RayT(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const Eigen::Vector3d n(-slope, 0, 1);
    return (z0 - n.dot(o)) / n.dot(d);
  }
};

EnuBox Box(double half) {
  return EnuBox(Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, half));
}

}  // namespace

TEST(DemSurface, TiltedPlaneQueriesMatchTheAnalyticPlane) {
  const TiltedPlane plane;
  const DemGrid grid =
      DemGrid::FromFunction(Box(1000), 50.0, [&](double x, double y) { return plane.Z(x, y); });
  const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
  EXPECT_EQ(s.num_faces(), 2u * 40 * 40);
  EXPECT_NEAR(s.bottom(), plane.Z(-1000, 0), 1e-9);
  EXPECT_NEAR(s.top(), plane.Z(1000, 0), 1e-9);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(s.FaceNormal(k).dot(plane.Normal()), 1.0, 1e-12);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-900, 900), a(-0.3, 0.3);
  for (int i = 0; i < 200; ++i) {
    const double x = u(rng), y = u(rng);
    EXPECT_NEAR(*s.HeightAt(x, y), plane.Z(x, y), 1e-9);
    // A point 30 m above the plane (vertically) is 30 cos(10) m from it.
    const Eigen::Vector3d p(x, y, plane.Z(x, y) + 30.0);
    EXPECT_NEAR(*s.SignedVerticalDistance(p), 30.0, 1e-9);
    EXPECT_NEAR(s.SignedDistance(p), 30.0 * std::cos(10.0 * M_PI / 180.0), 1e-6);
    const Eigen::Vector3d below(x, y, plane.Z(x, y) - 5.0);
    EXPECT_NEAR(s.SignedDistance(below), -5.0 * std::cos(10.0 * M_PI / 180.0), 1e-6);
    // Oblique rays from 1500 m above.
    const Eigen::Vector3d o(u(rng) * 0.5, u(rng) * 0.5, 1500.0);
    const Eigen::Vector3d d = Eigen::Vector3d(a(rng), a(rng), -1.0).normalized();
    const auto hit = s.IntersectRay(o, d);
    ASSERT_TRUE(hit.has_value());
    const double t = plane.RayT(o, d);
    EXPECT_NEAR(hit->t, t, 1e-6);
    EXPECT_NEAR((hit->point - (o + t * d)).norm(), 0.0, 1e-6);
  }
  // Rays pointing away or passing beside the TIN miss.
  EXPECT_FALSE(s.IntersectRay({0, 0, 1500}, {0, 0, 1}).has_value());
  EXPECT_FALSE(s.IntersectRay({5000, 0, 1500}, {0, 0, -1}).has_value());
  EXPECT_FALSE(s.HeightAt(1001, 0).has_value());
}

// Rays through the TIN's vertices and along its edges (grid lines and cell diagonals, vertical
// and oblique), where a ray touches two or more triangles only at their shared border: every
// one must hit, at the analytic point. With inexact predicates such rays slipped between the
// triangles (the selection's footprints and single-ray suggestions then had no ground point).
TEST(DemSurface, RaysThroughVerticesAndEdgesHit) {
  // Terrain (the height at a border point is the TIN's, HeightAt) and a flat plane, where every
  // orientation test along a border is exactly zero.
  for (const auto& terrain : std::vector<std::function<double(double, double)>>{
           [](double x, double y) {
             return 300 + 0.13 * x - 0.07 * y + 20 * std::sin(x / 170) * std::cos(y / 130);
           },
           [](double, double) { return 250.0; }}) {
    const DemGrid grid = DemGrid::FromFunction(Box(1000), 50.0, terrain);
    const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
    int rays = 0;
    for (double x = -950; x <= 950; x += 50.0 * 7)
      for (double y = -950; y <= 950; y += 50.0 * 5)
        for (const Eigen::Vector2d& along :
             {Eigen::Vector2d(0, 0), Eigen::Vector2d(25, 0), Eigen::Vector2d(0, 25),
              Eigen::Vector2d(25, 25), Eigen::Vector2d(25, -25), Eigen::Vector2d(1.0 / 3, 0)})
          for (const Eigen::Vector3d& dir :
               {Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(0.1, 0.1, -1),
                Eigen::Vector3d(0.2, 0, -1), Eigen::Vector3d(0, -0.3, -1)}) {
            // The ray passes the ground point (x, y) + along: a vertex, an edge's midpoint or a
            // point on a grid line, from 1500 m above it.
            const double gx = x + along.x(), gy = y + along.y();
            const Eigen::Vector3d g(gx, gy, *s.HeightAt(gx, gy));
            const Eigen::Vector3d d = dir.normalized();
            const Eigen::Vector3d o = g - 1500.0 * d;
            const auto hit = s.IntersectRay(o, d);
            ++rays;
            ASSERT_TRUE(hit.has_value())
                << "ray through (" << g.transpose() << ") along (" << d.transpose() << ")";
            EXPECT_NEAR((hit->point - g).norm(), 0.0, 1e-6);
            EXPECT_NEAR(hit->t, 1500.0, 1e-6);
          }
    EXPECT_GT(rays, 500);
  }
}

TEST(DemSurface, RayTakesTheNearestOfSeveralHits) {
  // A ridge: z = 100 - |x| / 2. A ray skimming from the left at low height hits the near slope.
  const DemGrid grid = DemGrid::FromFunction(
      Box(500), 10.0, [](double x, double) { return 100.0 - std::abs(x) / 2; });
  const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
  const Eigen::Vector3d o(-400, 0, 0);  // under the left slope (z = -100 there)...
  // ...looking right and slightly up: first hit on the left slope above o, not the right one.
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0, 0.05).normalized();
  const auto hit = s.IntersectRay(o, d);
  ASSERT_TRUE(hit.has_value());
  // Solve -400 + t cx ... analytically: z = 0.05 s, x = -400 + s, z = 100 - |x| / 2 -> s on the
  // left (x < 0): 0.05 s = 100 + (-400 + s) / 2 -> s (0.05 - 0.5) = -100 -> s = 222.2
  EXPECT_NEAR(hit->point.x(), -400 + 100 / 0.45, 1e-6);
  EXPECT_LT(hit->point.x(), 0);
}

TEST(DemSurface, FacesInBoxReturnsOverlappingFacesOnce) {
  const DemGrid grid = DemGrid::FromFunction(Box(100), 10.0, [](double, double) { return 0.0; });
  const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
  std::vector<int> faces;
  const EnuBox q(Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5));
  s.FacesInBox(q, &faces);
  // The cells [-10,0]x[-10,0] ... [0,10]x[0,10]: 4 cells, 8 faces, each touching the box.
  EXPECT_EQ(faces.size(), 8u);
  EXPECT_TRUE(std::is_sorted(faces.begin(), faces.end()));
  // Brute force agrees.
  size_t brute = 0;
  for (size_t k = 0; k < s.num_faces(); ++k) {
    EnuBox b;
    for (int i : s.faces()[k]) b.extend(s.vertices()[i].head<2>());
    brute += b.intersects(q);
  }
  EXPECT_EQ(brute, faces.size());
  faces.clear();
  s.FacesInBox(EnuBox(Eigen::Vector2d(300, 300), Eigen::Vector2d(400, 400)), &faces);
  EXPECT_TRUE(faces.empty());
}

TEST(DemSurface, SimplifiesAPlaneToAFewFacesWithoutError) {
  const TiltedPlane plane;
  const DemGrid grid =
      DemGrid::FromFunction(Box(1000), 50.0, [&](double x, double y) { return plane.Z(x, y); });
  TinOptions opt;
  opt.max_error_m = 0.01;
  const DemSurface s = DemSurface::FromGrid(grid, opt, Progress::Null());
  // Only the fixed border (4 * 40 edges) keeps vertices; the interior collapses.
  EXPECT_LT(s.num_faces(), 2u * 40 * 40 / 8);
  EXPECT_LT(s.max_vertical_error(), 1e-6);
  for (double x : {-777.0, 0.0, 512.0}) EXPECT_NEAR(*s.HeightAt(x, 33.0), plane.Z(x, 33), 1e-6);
}

TEST(DemSurface, SimplifiesRealTerrainToAFaceTarget) {
  const geo::LocalFrame frame({44.27, -71.30, 300.0});
  DemLoadOptions lo;
  lo.margin_m = 0;
  const DemGrid grid = LoadDem(std::string(AEROTRI_SHARED_DIR) + "/data/dem/N44W072.hgt",
                               VerticalDatum::kEgm96, frame, Box(3000), lo, Progress::Null());
  const size_t full = 2u * (grid.cols() - 1) * (grid.rows() - 1);
  TinOptions opt;
  opt.max_faces = full / 10;
  const DemSurface s = DemSurface::FromGrid(grid, opt, Progress::Null());
  EXPECT_LE(s.num_faces(), opt.max_faces * 11 / 10);
  EXPECT_GT(s.num_faces(), opt.max_faces / 2);
  // Mountain terrain (1300 m relief) at a tenth of the faces stays within tens of metres.
  EXPECT_GT(s.max_vertical_error(), 0.0);
  EXPECT_LT(s.max_vertical_error(), 60.0);
  // Independent check of the reported error on random points between the nodes: TIN vs grid.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2900, 2900);
  for (int i = 0; i < 500; ++i) {
    const double x = u(rng), y = u(rng);
    ASSERT_TRUE(s.HeightAt(x, y).has_value());
    EXPECT_LT(std::abs(*s.HeightAt(x, y) - *grid.HeightAt(x, y)), s.max_vertical_error() + 40);
  }
  // Still a height field: every face counter-clockwise from above.
  for (size_t k = 0; k < s.num_faces(); ++k) ASSERT_GT(s.FaceNormal(k).z(), 0.09);
  EXPECT_NEAR(s.top(), grid.max_z(), s.max_vertical_error() + 1e-9);
  EXPECT_THROW(DemSurface::FromGrid(grid, TinOptions{0, -1.0}, Progress::Null()), InputError);
}

TEST(DemSurface, ConstQueriesAreThreadSafe) {
  const DemGrid grid = DemGrid::FromFunction(Box(2000), 40.0, [](double x, double y) {
    return 80.0 * std::sin(x / 300.0) * std::cos(y / 250.0);
  });
  const DemSurface s = DemSurface::FromGrid(grid, {}, Progress::Null());
  std::vector<Eigen::Vector3d> pts;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1900, 1900), h(-200, 400);
  for (int i = 0; i < 4000; ++i) pts.emplace_back(u(rng), u(rng), h(rng));
  // Serial reference, then the same queries from two threads at once.
  std::vector<double> ref(pts.size()), a(pts.size()), b(pts.size());
  auto run = [&](std::vector<double>* out, size_t begin, size_t step) {
    for (size_t k = begin; k < pts.size(); k += step) {
      const auto hit = s.IntersectRay(pts[k] + Eigen::Vector3d(0, 0, 1000), {0.1, 0.0, -1.0});
      (*out)[k] =
          s.SignedDistance(pts[k]) + *s.HeightAt(pts[k].x(), pts[k].y()) + (hit ? hit->t : -1.0);
    }
  };
  run(&ref, 0, 1);
  std::thread t1(run, &a, 0, 1), t2(run, &b, 0, 1);
  t1.join();
  t2.join();
  EXPECT_EQ(ref, a);
  EXPECT_EQ(ref, b);
}
