// core/selection against independent truth: analytic rectangle intersections of nadir
// footprints, brute-force pair enumeration (for the box-index pruning), and the terrain of a
// real SRTM tile, whose effect on footprint size is known in sign (terrain above the ground
// plane shrinks footprints, so overlaps drop; below, they grow).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/selection/selection.h"
#include "core/util/error.h"

using namespace aerotri;
using namespace aerotri::selection;

namespace {

dem::EnuBox Box(double half) {
  return dem::EnuBox(Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, half));
}

// Camera at C, tilted from nadir towards north by tilt_deg (about the camera x axis = east).
Pose Tilted(const Eigen::Vector3d& C, double tilt_deg) {
  const double t = tilt_deg * M_PI / 180.0;
  Pose p;
  p.C = C;
  p.R_cam_from_world.row(0) << 1, 0, 0;
  p.R_cam_from_world.row(1) << 0, -std::cos(t), -std::sin(t);
  p.R_cam_from_world.row(2) << 0, std::sin(t), -std::cos(t);
  return p;
}

// 1000 x 800 px, f = 900 px: a nadir footprint at height H is (1000 H / 900) x (800 H / 900).
const Intrinsics kCam = Intrinsics::Ideal(1000, 800, 900.0);

double RectOverlap(double w1, double l1, const Eigen::Vector2d& c1, double w2, double l2,
                   const Eigen::Vector2d& c2) {
  const double ox = std::max(
      0.0, std::min(c1.x() + w1 / 2, c2.x() + w2 / 2) - std::max(c1.x() - w1 / 2, c2.x() - w2 / 2));
  const double oy = std::max(
      0.0, std::min(c1.y() + l1 / 2, c2.y() + l2 / 2) - std::max(c1.y() - l1 / 2, c2.y() - l2 / 2));
  return ox * oy;
}

}  // namespace

TEST(Selection, NadirOverlapMatchesTheAnalyticRectangleIntersection) {
  const double ground = 35.0;
  const dem::DemSurface flat = dem::DemSurface::FromGrid(
      dem::DemGrid::FromFunction(Box(4000), 100.0, [&](double, double) { return ground; }), {},
      Progress::Null());
  struct Case {
    Eigen::Vector3d a, b;
  };
  for (const Case& c : {Case{{0, 0, 1035}, {300, 0, 1035}}, Case{{0, 0, 1035}, {120, -410, 1035}},
                        Case{{10, 20, 935}, {-250, 380, 1235}}}) {
    const SelectionCamera ca{kCam, Tilted(c.a, 0)}, cb{kCam, Tilted(c.b, 0)};
    const double ha = c.a.z() - ground, hb = c.b.z() - ground;
    const double wa = 1000 * ha / 900, la = 800 * ha / 900, wb = 1000 * hb / 900,
                 lb = 800 * hb / 900;
    const double inter = RectOverlap(wa, la, c.a.head<2>(), wb, lb, c.b.head<2>());
    const double truth_ab = inter / (wa * la), truth_ba = inter / (wb * lb);
    for (const Scene& scene : {Scene::Plane(ground), Scene::Dem(flat)}) {
      const auto va = ViewOf(ca, scene, {}), vb = ViewOf(cb, scene, {});
      const auto [oab, oba] = PairOverlap(ca, va, cb, vb);
      EXPECT_NEAR(oab / truth_ab, 1.0, 1e-3) << SceneKindName(scene.kind);
      EXPECT_NEAR(oba / truth_ba, 1.0, 1e-3) << SceneKindName(scene.kind);
    }
  }
}

TEST(Selection, AngleAndOverlapThresholds) {
  // Two cameras over the same spot, tilted +-t: angle 2t.
  std::vector<SelectionCamera> cams = {{kCam, Tilted({0, -180, 1000}, 10)},
                                       {kCam, Tilted({0, 180, 1000}, -10)},
                                       {kCam, Tilted({0, -400, 1000}, 20)},
                                       {kCam, Tilted({0, 400, 1000}, -20)}};
  SelectionOptions opt;
  const SelectionResult r = SelectViews(cams, Scene::Plane(0), opt, Progress::Null());
  bool have01 = false, have23 = false;
  for (const auto& p : r.pairs) {
    have01 |= p.i == 0 && p.j == 1;
    have23 |= p.i == 2 && p.j == 3;
    EXPECT_LE(p.angle_deg, 30.0);
    EXPECT_GT(p.overlap, 0.3);
  }
  EXPECT_TRUE(have01);   // 20 deg apart, same ground
  EXPECT_FALSE(have23);  // 40 deg apart
  ASSERT_FALSE(r.pairs.empty());
  EXPECT_NEAR(r.pairs.front().angle_deg, 20.0, 1e-9);
  opt.max_angle_deg = 45;
  const SelectionResult wide = SelectViews(cams, Scene::Plane(0), opt, Progress::Null());
  EXPECT_GT(wide.pairs.size(), r.pairs.size());
  opt.min_overlap = 1.5;
  EXPECT_FALSE(opt.Check().empty());
  EXPECT_THROW(SelectViews(cams, Scene::Plane(0), opt, Progress::Null()), InputError);
}

TEST(Selection, BoxPruningLosesNoPair) {
  // A jittered block with random tilts: the pruned selection equals brute force over all pairs.
  std::mt19937 rng(5);
  std::normal_distribution<double> jitter(0, 30), tilt(0, 6);
  std::vector<SelectionCamera> cams;
  for (int s = 0; s < 6; ++s)
    for (int k = 0; k < 12; ++k)
      cams.push_back(
          {kCam, Tilted({s * 450.0 + jitter(rng), k * 180.0 + jitter(rng), 1000}, tilt(rng))});
  SelectionOptions opt;
  const SelectionResult r = SelectViews(cams, Scene::Plane(0), opt, Progress::Null());
  std::vector<dem::SceneView> views;
  for (const auto& c : cams) views.push_back(ViewOf(c, Scene::Plane(0), opt.view));
  std::vector<std::pair<int, int>> brute;
  for (size_t i = 0; i < cams.size(); ++i)
    for (size_t j = i + 1; j < cams.size(); ++j) {
      const double a = std::acos(std::clamp(views[i].view_dir.dot(views[j].view_dir), -1.0, 1.0));
      if (a * 180 / M_PI > opt.max_angle_deg) continue;
      const auto [x, y] = PairOverlap(cams[i], views[i], cams[j], views[j]);
      if (std::min(x, y) > opt.min_overlap) brute.emplace_back(i, j);
    }
  ASSERT_EQ(r.pairs.size(), brute.size());
  for (size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(r.pairs[k].i, brute[k].first);
    EXPECT_EQ(r.pairs[k].j, brute[k].second);
  }
  EXPECT_LT(r.candidates, cams.size() * (cams.size() - 1) / 2 / 2);  // pruning prunes
  int components = 0;
  const auto comp = r.Components(&components);
  EXPECT_EQ(components, 1);
  const auto nb = r.Neighbours();
  EXPECT_EQ(nb.size(), cams.size());
  const auto m = r.AdjacencyMatrix();
  for (const auto& p : r.pairs) EXPECT_EQ(m[p.j][p.i], 1);
}

TEST(Selection, CancelStopsTheSelection) {
  std::vector<SelectionCamera> cams;
  for (int k = 0; k < 400; ++k) cams.push_back({kCam, Tilted({0, k * 100.0, 1000}, 0)});
  Progress p;
  p.RequestCancel();
  EXPECT_THROW(SelectViews(cams, Scene::Plane(0), {}, p), Cancelled);
}

TEST(Selection, SrtmTerrainChangesOverlapsInTheDirectionItExplains) {
  const geo::LocalFrame frame({44.27, -71.30, 0.0});
  dem::DemLoadOptions lo;
  lo.margin_m = 0;
  const dem::DemGrid grid =
      dem::LoadDem(std::string(AEROTRI_SHARED_DIR) + "/data/dem/N44W072.hgt",
                   dem::VerticalDatum::kEgm96, frame, Box(6000), lo, Progress::Null());
  const dem::DemSurface surface = dem::DemSurface::FromGrid(grid, {}, Progress::Null());
  // The ground plane at the mean terrain height; 3 strips at 1500 m above it, 400 m apart
  // along track (70 % forward overlap on the plane).
  double mean = 0;
  for (double z : grid.values()) mean += z;
  mean /= static_cast<double>(grid.values().size());
  std::vector<SelectionCamera> cams;
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k < 21; ++k)
      cams.push_back({kCam, Tilted({-1500.0 + 1500 * s, -4000.0 + 400 * k, mean + 1500}, 0)});
  // Pair by pair: DEM overlap below the plane's where the terrain under the pair is above the
  // plane, and above it where the terrain is lower.
  int agree = 0, decided = 0;
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k + 1 < 21; ++k) {
      const SelectionCamera& a = cams[s * 21 + k];
      const SelectionCamera& b = cams[s * 21 + k + 1];
      const auto [pa, pb] =
          PairOverlap(a, ViewOf(a, Scene::Plane(mean), {}), b, ViewOf(b, Scene::Plane(mean), {}));
      const auto [da, db] =
          PairOverlap(a, ViewOf(a, Scene::Dem(surface), {}), b, ViewOf(b, Scene::Dem(surface), {}));
      const Eigen::Vector3d mid = 0.5 * (a.pose.C + b.pose.C);
      const double dz = *surface.HeightAt(mid.x(), mid.y()) - mean;
      if (std::abs(dz) < 150) continue;
      ++decided;
      agree += (dz > 0) == (std::min(da, db) < std::min(pa, pb));
    }
  std::printf(
      "SRTM strip: %d of %d neighbour pairs over terrain >150 m off the plane move in the "
      "terrain's direction\n",
      agree, decided);
  EXPECT_GT(decided, 15);
  EXPECT_GE(agree, decided * 9 / 10);
  // Whole selections: with a 0.6 threshold the plane keeps every neighbour pair (0.70); over
  // the summit the DEM drops pairs, and the dropped pairs lie over high terrain.
  SelectionOptions opt;
  opt.min_overlap = 0.6;
  const SelectionResult plane = SelectViews(cams, Scene::Plane(mean), opt, Progress::Null());
  const SelectionResult dem = SelectViews(cams, Scene::Dem(surface), opt, Progress::Null());
  EXPECT_NE(plane.pairs.size(), dem.pairs.size());
  std::set<std::pair<int, int>> in_dem;
  for (const auto& p : dem.pairs) in_dem.insert({p.i, p.j});
  int dropped = 0;
  double dropped_dz = 0;
  for (const auto& p : plane.pairs) {
    if (in_dem.count({p.i, p.j})) continue;
    const Eigen::Vector3d mid = 0.5 * (cams[p.i].pose.C + cams[p.j].pose.C);
    dropped_dz += *surface.HeightAt(mid.x(), mid.y()) - mean;
    ++dropped;
  }
  std::printf(
      "SRTM strip: plane %zu pairs, DEM %zu pairs; %d dropped, terrain under them %.0f m "
      "above the plane on average\n",
      plane.pairs.size(), dem.pairs.size(), dropped, dropped ? dropped_dz / dropped : 0.0);
  ASSERT_GT(dropped, 0);
  EXPECT_GT(dropped_dz / dropped, 200.0);
}
