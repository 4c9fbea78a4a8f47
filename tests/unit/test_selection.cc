// core/selection against independent truth: analytic rectangle intersections of nadir
// footprints, brute-force pair enumeration (for the box-index pruning), and the terrain of a
// real SRTM tile, whose effect on footprint size is known in sign (terrain above the ground
// plane shrinks footprints, so overlaps drop; below, they grow).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <tuple>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/pipeline/project_selection.h"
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

// The thresholds alone (the selection before the connectivity rule).
SelectionOptions ThresholdsOnly() {
  SelectionOptions o;
  o.min_partners = 0;
  o.connect_components = false;
  return o;
}

// Camera at C looking along heading_deg (clockwise from north), tilted from nadir towards the
// heading by tilt_deg; image top towards the heading.
Pose Heading(const Eigen::Vector3d& C, double heading_deg, double tilt_deg) {
  const double h = heading_deg * M_PI / 180.0, t = tilt_deg * M_PI / 180.0;
  const Eigen::Vector3d f(std::sin(h), std::cos(h), 0.0), right(std::cos(h), -std::sin(h), 0.0);
  const Eigen::Vector3d z = std::sin(t) * f - std::cos(t) * Eigen::Vector3d::UnitZ();
  Pose p;
  p.C = C;
  p.R_cam_from_world.row(0) = right.transpose();
  p.R_cam_from_world.row(1) = z.cross(right).transpose();
  p.R_cam_from_world.row(2) = z.transpose();
  return p;
}

// Partners per camera and the pair (i, j) if selected.
std::vector<int> Degrees(const SelectionResult& r) {
  std::vector<int> d(r.cameras, 0);
  for (const auto& p : r.pairs) ++d[p.i], ++d[p.j];
  return d;
}
const ViewPair* Find(const SelectionResult& r, int i, int j) {
  for (const auto& p : r.pairs)
    if (p.i == std::min(i, j) && p.j == std::max(i, j)) return &p;
  return nullptr;
}

// Nadir footprint at H = 1000 m over z = 0 (kCam): 1111.1 m east-west, 888.9 m north-south.
constexpr double kW = 1000 * 1000 / 900.0, kL = 800 * 1000 / 900.0;
SelectionCamera Nadir(double x, double y) {
  return {kCam, Tilted({x, y, 1000}, 0)};
}
double NadirOverlap(const SelectionCamera& a, const SelectionCamera& b) {
  return RectOverlap(kW, kL, a.pose.C.head<2>(), kW, kL, b.pose.C.head<2>()) / (kW * kL);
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
  SelectionOptions opt = ThresholdsOnly();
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
  SelectionOptions opt = ThresholdsOnly();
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

  // With the connectivity rule (defaults): every threshold pair is kept with its reason, and
  // every added pair is a brute-force pool pair (O > floor, angle <= the relaxed limit).
  const SelectionOptions def;
  const SelectionResult full = SelectViews(cams, Scene::Plane(0), def, Progress::Null());
  for (const auto& [i, j] : brute) {
    const ViewPair* p = Find(full, i, j);
    ASSERT_TRUE(p) << i << "-" << j;
    EXPECT_EQ(p->reason, PairReason::kThresholds);
  }
  EXPECT_EQ(full.pairs.size(), brute.size() + full.AddedForConnectivity());
  for (const auto& p : full.pairs) {
    if (!p.added_for_connectivity()) continue;
    const auto [x, y] = PairOverlap(cams[p.i], views[p.i], cams[p.j], views[p.j]);
    EXPECT_GT(std::min(x, y), def.floor_overlap);
    EXPECT_LE(p.angle_deg, def.connect_max_angle_deg + 1e-9);
  }
  for (int d : Degrees(full)) EXPECT_GE(d, def.min_partners);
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
  // (Thresholds alone: the connectivity rule would give images that lost partners over the
  // summit their best pairs back, below 0.6.)
  SelectionOptions opt = ThresholdsOnly();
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

TEST(SelectionConnectivity, TwoStripsAt27PercentSideOverlapGetTheirCrossAndDiagonalPairs) {
  // Two strips of two nadir images (the shape of the real 4-frame block): 44 % forward overlap
  // along the strips, 27 % side overlap between them, so (rectangles) the cross-strip pairs
  // overlap 0.27 and the diagonal pairs 0.44 * 0.27 = 0.119.
  const double base = 0.56 * kL, side = 0.73 * kW;
  const std::vector<SelectionCamera> cams = {Nadir(0, 0), Nadir(0, base), Nadir(side, 0),
                                             Nadir(side, base)};
  EXPECT_NEAR(NadirOverlap(cams[0], cams[1]), 0.44, 1e-9);
  EXPECT_NEAR(NadirOverlap(cams[0], cams[2]), 0.27, 1e-9);
  EXPECT_NEAR(NadirOverlap(cams[0], cams[3]), 0.1188, 1e-9);

  // The thresholds alone keep the two along-strip pairs: two components, one partner each.
  const SelectionResult old =
      SelectViews(cams, Scene::Plane(0), ThresholdsOnly(), Progress::Null());
  ASSERT_EQ(old.pairs.size(), 2u);
  int components = 0;
  old.Components(&components);
  EXPECT_EQ(components, 2);

  // Defaults: each image keeps 2 partners, so both cross-strip pairs (0.27) are added; the
  // diagonals are not needed for that.
  const SelectionResult r = SelectViews(cams, Scene::Plane(0), {}, Progress::Null());
  ASSERT_EQ(r.pairs.size(), 4u);
  for (const auto& [i, j, reason] :
       {std::tuple{0, 1, PairReason::kThresholds}, std::tuple{2, 3, PairReason::kThresholds},
        std::tuple{0, 2, PairReason::kMinPartners}, std::tuple{1, 3, PairReason::kMinPartners}}) {
    const ViewPair* p = Find(r, i, j);
    ASSERT_TRUE(p) << i << "-" << j;
    EXPECT_EQ(p->reason, reason) << i << "-" << j;
    EXPECT_NEAR(p->overlap, NadirOverlap(cams[i], cams[j]), 1e-3);
  }
  EXPECT_EQ(r.added_min_partners, 2u);
  EXPECT_EQ(r.AddedForConnectivity(), 2u);
  for (int d : Degrees(r)) EXPECT_GE(d, 2);
  r.Components(&components);
  EXPECT_EQ(components, 1);

  // Three partners each: the diagonals (0.119 > floor 0.1) come in too.
  SelectionOptions three;
  three.min_partners = 3;
  const SelectionResult r3 = SelectViews(cams, Scene::Plane(0), three, Progress::Null());
  ASSERT_EQ(r3.pairs.size(), 6u);
  for (const auto& [i, j] : {std::pair{0, 3}, std::pair{1, 2}}) {
    const ViewPair* p = Find(r3, i, j);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->reason, PairReason::kMinPartners);
    EXPECT_NEAR(p->overlap, 0.1188, 1e-3);
  }
  // ...but not below the floor.
  three.floor_overlap = 0.15;
  EXPECT_EQ(SelectViews(cams, Scene::Plane(0), three, Progress::Null()).pairs.size(), 4u);
}

TEST(SelectionConnectivity, ComponentsAreJoinedByTheirBestPair) {
  // The same two strips, the second strip's north image 60 m farther east: its cross pair
  // overlaps 0.216 < 0.27. With only the component rule exactly one pair joins the strips:
  // the best one, 0-2.
  const double base = 0.56 * kL, side = 0.73 * kW;
  const std::vector<SelectionCamera> cams = {Nadir(0, 0), Nadir(0, base), Nadir(side, 0),
                                             Nadir(side + 60, base)};
  SelectionOptions opt;
  opt.min_partners = 0;
  const SelectionResult r = SelectViews(cams, Scene::Plane(0), opt, Progress::Null());
  ASSERT_EQ(r.pairs.size(), 3u);
  const ViewPair* p = Find(r, 0, 2);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->reason, PairReason::kComponents);
  EXPECT_NEAR(p->overlap, 0.27, 1e-3);
  EXPECT_FALSE(Find(r, 1, 3));
  EXPECT_EQ(r.added_components, 1u);
  int components = 0;
  r.Components(&components);
  EXPECT_EQ(components, 1);
}

TEST(SelectionConnectivity, ObliqueCrossOverOneAreaIsSelectedAndConnected) {
  // The real DJI block's geometry: four frames tilted 30 deg at headings 93, -176, -90, -2 deg,
  // 100 m above the ground, all aimed at one point. Their optical axes differ by
  // acos(cos^2 t + sin^2 t cos dh): 41-60 deg, so the 30-deg test drops every pair.
  const double tilt = 30, height = 100;
  const std::vector<double> headings = {93, -176, -90, -2};
  std::vector<SelectionCamera> cams;
  for (double h : headings) {
    const double r = height * std::tan(tilt * M_PI / 180), a = h * M_PI / 180;
    cams.push_back({kCam, Heading({-r * std::sin(a), -r * std::cos(a), height}, h, tilt)});
  }
  const SelectionResult old =
      SelectViews(cams, Scene::Plane(0), ThresholdsOnly(), Progress::Null());
  EXPECT_TRUE(old.pairs.empty());

  const SelectionResult r = SelectViews(cams, Scene::Plane(0), {}, Progress::Null());
  const double t = tilt * M_PI / 180;
  for (const auto& p : r.pairs) {
    const double dh = (headings[p.i] - headings[p.j]) * M_PI / 180;
    const double truth =
        std::acos(std::cos(t) * std::cos(t) + std::sin(t) * std::sin(t) * std::cos(dh));
    EXPECT_NEAR(p.angle_deg, truth * 180 / M_PI, 1e-6);
    EXPECT_TRUE(p.added_for_connectivity());
    EXPECT_GT(p.overlap, 0.1);
    std::printf("oblique cross: %d-%d  O = %.3f  alpha = %.1f deg  (%s)\n", p.i, p.j, p.overlap,
                p.angle_deg, PairReasonName(p.reason));
  }
  for (int d : Degrees(r)) EXPECT_GE(d, 2);
  int components = 0;
  r.Components(&components);
  EXPECT_EQ(components, 1);
  EXPECT_EQ(r.AddedForConnectivity(), r.pairs.size());

  // The relaxed angle is what admits them: at the thesis' 30 deg nothing is selected.
  SelectionOptions strict;
  strict.connect_max_angle_deg = 30;
  EXPECT_TRUE(SelectViews(cams, Scene::Plane(0), strict, Progress::Null()).pairs.empty());
}

TEST(SelectionConnectivity, BlocksWhoseFootprintsDoNotTouchStaySeparate) {
  // Two 2 x 2 nadir blocks 5 km apart (footprints 1.1 km): nothing joins them.
  const double base = 0.4 * kL, side = 0.6 * kW;
  std::vector<SelectionCamera> cams;
  for (double x0 : {0.0, 5000.0})
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 2; ++k) cams.push_back(Nadir(x0 + s * side, k * base));
  const SelectionResult r = SelectViews(cams, Scene::Plane(0), {}, Progress::Null());
  int components = 0;
  const auto comp = r.Components(&components);
  EXPECT_EQ(components, 2);
  for (const auto& p : r.pairs) EXPECT_EQ(p.i / 4, p.j / 4) << p.i << "-" << p.j;
  for (int k = 0; k < 8; ++k) EXPECT_EQ(comp[k], comp[k / 4 * 4]);
  EXPECT_EQ(r.added_components, 0u);

  // Footprints that touch by less than the floor (5 %) are not joined either.
  std::vector<SelectionCamera> near = {Nadir(0, 0), Nadir(0.95 * kW, 0)};
  EXPECT_NEAR(NadirOverlap(near[0], near[1]), 0.05, 1e-9);
  EXPECT_TRUE(SelectViews(near, Scene::Plane(0), {}, Progress::Null()).pairs.empty());
}

TEST(SelectionConnectivity, OptionsAreValidatedWithMessagesNamingTheKey) {
  auto message = [](SelectionOptions o) {
    const auto p = o.Check();
    return p.empty() ? std::string() : p.front();
  };
  EXPECT_TRUE(SelectionOptions{}.Check().empty());
  SelectionOptions o;
  o.min_partners = -1;
  EXPECT_EQ(message(o), "selection.min_partners must be >= 0 (got -1)");
  o = {};
  o.floor_overlap = 1.0;
  EXPECT_EQ(message(o), "selection.floor_overlap must be in [0, 1) (got 1.000000)");
  o = {};
  o.floor_overlap = -0.1;
  EXPECT_NE(message(o).find("selection.floor_overlap"), std::string::npos);
  o = {};
  o.connect_max_angle_deg = 0;
  EXPECT_EQ(message(o), "selection.connect_max_angle_deg must be in (0, 180] (got 0.000000)");
  o.connect_max_angle_deg = 200;
  EXPECT_NE(message(o).find("selection.connect_max_angle_deg"), std::string::npos);
  const std::vector<SelectionCamera> cams = {Nadir(0, 0), Nadir(0, 300)};
  try {
    SelectViews(cams, Scene::Plane(0), o, Progress::Null());
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("connect_max_angle_deg"), std::string::npos) << e.what();
  }

  // From the project's settings "selection".
  Project project;
  project.file = "/data/block/project.json";
  project.settings["selection"] = {{"min_partners", 3},
                                   {"floor_overlap", 0.05},
                                   {"connect_max_angle_deg", 50.0},
                                   {"connect_components", false}};
  const pipeline::ProjectSelectionOptions po =
      pipeline::ProjectSelectionOptions::FromProject(project);
  EXPECT_EQ(po.selection.min_partners, 3);
  EXPECT_DOUBLE_EQ(po.selection.floor_overlap, 0.05);
  EXPECT_DOUBLE_EQ(po.selection.connect_max_angle_deg, 50.0);
  EXPECT_FALSE(po.selection.connect_components);
  project.settings["selection"]["min_partners"] = -2;
  EXPECT_NE(
      pipeline::ProjectSelectionOptions::FromProject(project).Check().front().find("min_partners"),
      std::string::npos);
  for (const auto& [key, bad] : {std::pair<std::string, nlohmann::json>{"connect_components", 1},
                                 {"floor_overlap", "0.1"}}) {
    Project q = project;
    q.settings["selection"] = {{key, bad}};
    try {
      pipeline::ProjectSelectionOptions::FromProject(q);
      ADD_FAILURE() << key;
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_NE(w.find("settings.selection." + key), std::string::npos) << w;
      EXPECT_NE(w.find("project.json"), std::string::npos) << w;
    }
  }
}
