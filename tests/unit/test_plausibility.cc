// Plausibility checks and the gate of issue 15 (core/project/validation.h: control points far
// from the block and the CRS that fits them; core/pipeline/checks.h: which problems stop `new`
// and `run`, the failed-run rule, the thread-count warning).

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "core/adjust/bundle_adjuster.h"
#include "core/geo/crs.h"
#include "core/pipeline/checks.h"
#include "core/pipeline/run.h"
#include "core/project/validation.h"

using namespace aerotri;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A 3 x 3 block of nadir cameras 400 m x 400 m around 11.0 E 47.0 N in UTM 32N, 500 m above
// control points at 200 m; 1000 x 750 px sensor, f = 1000 px: the nadir footprint's diagonal
// is 500 m * 1250 / 1000 = 625 m. GCP "G" at the block's centre, seen in two images.
struct Block {
  Project p;
  Eigen::Vector3d centre;  // UTM 32N
  Block() {
    p.crs = "EPSG:32632";
    p.file = "/nonexistent/project.json";
    p.sensors.push_back({"cam", Intrinsics::Ideal(1000, 750, 1000.0)});
    geo::CrsTransform utm(geo::kWgs84, "EPSG:32632");
    centre = utm.Apply({11.0, 47.0, 700.0});
    int k = 0;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j) {
        Image im;
        im.name = "IMG_" + std::to_string(k++);
        im.path = im.name + ".tif";
        im.sensor = "cam";
        im.gps = GpsFix{centre + Eigen::Vector3d(200.0 * i, 200.0 * j, 0.0)};
        AttitudeFix a;
        a.rph = RollPitchHeading{0.0, 0.0, 0.0};
        im.attitude = a;
        p.images.push_back(im);
      }
    p.ground_plane_height = 200.0;
    ControlPoint g;
    g.id = "G";
    g.xyz = {centre.x(), centre.y(), 200.0};
    g.observations = {{"IMG_0", {500.0, 375.0}, 0.5}, {"IMG_1", {500.0, 375.0}, 0.5}};
    p.control_points.push_back(g);
  }
  std::vector<Problem> Problems() const {
    ValidationOptions o;
    o.check_image_files = false;
    return ValidateProject(p, o);
  }
};

std::vector<Problem> Of(const std::vector<Problem>& all, const std::string& id) {
  std::vector<Problem> out;
  for (const Problem& p : all)
    if (p.id == id) out.push_back(p);
  return out;
}

std::string Dump(const std::vector<Problem>& problems) {
  std::string s;
  for (const Problem& p : problems) s += p.ToString() + "\n";
  return s;
}

}  // namespace

TEST(ControlPlausibility, APointInsideTheBlockIsFine) {
  const Block b;
  EXPECT_TRUE(b.Problems().empty()) << Dump(b.Problems());
}

// The GCP's coordinates are its zone-33N numbers, taken as zone 32N: 6 degrees of longitude
// west of the truth at the same latitude (UTM is the same projection about each zone's
// meridian). On the sphere: 6371.0 km * cos(47 deg) * 6 deg * pi / 180 = 455.0 km, less the
// 200 m from the block's centre to its west edge = 454.8 km; the UTM grid's scale (k = 1.0007
// at 4 deg from the meridian) and the parallel's curvature in the grid (northing +5.8 km) keep
// the grid distance within 0.3 % of it.
TEST(ControlPlausibility, WrongUtmZoneIsAnErrorNamingZone33AndTheDistance) {
  Block b;
  geo::CrsTransform to33("EPSG:32632", "EPSG:32633");
  b.p.control_points[0].xyz = to33.Apply(b.p.control_points[0].xyz);
  const auto problems = Of(b.Problems(), "G");
  ASSERT_EQ(problems.size(), 1u) << Dump(b.Problems());
  const Problem& p = problems[0];
  EXPECT_TRUE(p.IsError());
  EXPECT_FALSE(p.run_readiness);  // bad input: stops `new` too
  const double expected_km = 6371.0088 * std::cos(47.0 * kPi / 180) * 6.0 * kPi / 180 - 0.2;
  EXPECT_NEAR(expected_km, 454.8, 0.05);
  ASSERT_GE(p.args.size(), 6u) << p.ToString();
  EXPECT_NEAR(std::stod(p.args[0]), expected_km, 0.003 * expected_km) << p.ToString();
  EXPECT_NEAR(std::stod(p.args[1]), expected_km * 1000 / 625.0, 3.0) << p.ToString();
  EXPECT_EQ(p.args[2], "625");  // the footprint, metres
  // Read as zone 33N the point is back at the block's centre (inside the box: 0 m off).
  EXPECT_EQ(p.args[3], "0");
  EXPECT_EQ(p.args[4], "EPSG:32633 (WGS 84 / UTM zone 33N)") << p.ToString();
  EXPECT_EQ(p.args[5], "EPSG:32632 (WGS 84 / UTM zone 32N)") << p.ToString();
  EXPECT_NE(p.message.find("lies 45"), std::string::npos) << p.message;
}

// Without observations the same point is unused: a warning, not an error.
TEST(ControlPlausibility, AFarPointWithoutObservationsIsAWarning) {
  Block b;
  geo::CrsTransform to33("EPSG:32632", "EPSG:32633");
  b.p.control_points[0].xyz = to33.Apply(b.p.control_points[0].xyz);
  b.p.control_points[0].observations.clear();
  const auto problems = Of(b.Problems(), "G");
  ASSERT_EQ(problems.size(), 2u) << Dump(problems);  // far + "GCP has no observations"
  for (const Problem& p : problems) EXPECT_FALSE(p.IsError()) << p.ToString();
}

// 3 and 10 footprints (1875 m, 6250 m) from the box: 2 km east of the east edge is a warning
// (an oblique image may see it), 7 km an error; no CRS puts either at the block.
TEST(ControlPlausibility, DistanceThresholdsInFootprints) {
  for (const auto& [offset_m, error] : {std::pair{1700.0, false}, std::pair{2200.0, false},
                                        std::pair{6000.0, false}, std::pair{7200.0, true}}) {
    SCOPED_TRACE(offset_m);
    Block b;
    b.p.control_points[0].xyz.x() += offset_m;  // 200 m of it inside the box
    const auto problems = Of(b.Problems(), "G");
    if (offset_m - 200 <= 3 * 625) {
      EXPECT_TRUE(problems.empty()) << Dump(problems);
      continue;
    }
    ASSERT_EQ(problems.size(), 1u) << Dump(problems);
    EXPECT_EQ(problems[0].IsError(), error) << problems[0].ToString();
    // kCpFar: no CRS fits it.
    EXPECT_EQ(problems[0].text,
              "lies %1 km from the block of camera positions (%2 footprints of %3 m): its "
              "coordinates or their CRS are wrong");
    char km[16];
    std::snprintf(km, sizeof km, "%.1f", (offset_m - 200) / 1000);
    EXPECT_EQ(problems[0].args[0], km);
  }
}

// WGS84 degrees in a UTM project: the fit names EPSG:4326.
TEST(ControlPlausibility, LongitudeLatitudeInAUtmProjectAreNamed) {
  Block b;
  b.p.control_points[0].xyz = {11.0, 47.0, 200.0};
  const auto problems = Of(b.Problems(), "G");
  ASSERT_EQ(problems.size(), 1u) << Dump(problems);
  EXPECT_TRUE(problems[0].IsError());
  EXPECT_NE(problems[0].message.find("as EPSG:4326"), std::string::npos) << problems[0].message;
}

TEST(Gate, RunReadinessErrorsStopARunButNotANewProject) {
  Block b;
  ControlPoint cp;
  cp.id = "C";
  cp.type = PointType::kCp;
  cp.xyz = {b.centre.x(), b.centre.y(), 200.0};
  b.p.control_points.push_back(cp);  // no observations yet
  const auto problems = Of(b.Problems(), "C");
  ASSERT_EQ(problems.size(), 1u) << Dump(problems);
  EXPECT_TRUE(problems[0].IsError());
  EXPECT_TRUE(problems[0].run_readiness);
  EXPECT_TRUE(pipeline::Blocks(problems[0], pipeline::GateFor::kRun));
  EXPECT_FALSE(pipeline::Blocks(problems[0], pipeline::GateFor::kNewProject));
  EXPECT_NO_THROW(pipeline::ThrowIfBlocked(b.p, problems, pipeline::GateFor::kNewProject));
  try {
    pipeline::ThrowIfBlocked(b.p, problems, pipeline::GateFor::kRun);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/nonexistent/project.json"), std::string::npos) << m;
    EXPECT_NE(m.find("1 error; nothing was run or stored"), std::string::npos) << m;
    EXPECT_NE(m.find("error: control point 'C': check point has 0 observations"), std::string::npos)
        << m;
  }
  // An input error stops both.
  b.p.images[0].gps->sigma.x() = 0;
  const auto all = b.Problems();
  EXPECT_THROW(pipeline::ThrowIfBlocked(b.p, all, pipeline::GateFor::kNewProject), InputError);
}

TEST(Gate, ThreadCountsHaveARangeAndAWarningAboveTheHardware) {
  adjust::AdjustOptions a;
  a.num_threads = 100000;  // issue 15: passed check, then run grew to 20 GB
  EXPECT_FALSE(a.Check().empty());
  a.num_threads = 0;
  EXPECT_FALSE(a.Check().empty());
  a.num_threads = 256;
  EXPECT_TRUE(a.Check().empty());

  const unsigned hardware = std::thread::hardware_concurrency();
  ASSERT_GT(hardware, 0u);
  ASSERT_LT(hardware, 256u);  // else the warning cannot be reached below the error
  Block b;
  pipeline::RunOptions o;
  o.adjustment.adjust.num_threads = int(hardware);
  pipeline::GateOptions g;
  g.run = &o;
  g.check_image_files = false;
  EXPECT_TRUE(Of(pipeline::ProjectProblems(b.p, g), "settings").empty());
  o.adjustment.adjust.num_threads = int(hardware) + 1;
  const auto problems = Of(pipeline::ProjectProblems(b.p, g), "settings");
  ASSERT_EQ(problems.size(), 1u) << Dump(problems);
  EXPECT_FALSE(problems[0].IsError());
  EXPECT_EQ(problems[0].args[1], std::to_string(hardware + 1));
  EXPECT_EQ(problems[0].args[2], std::to_string(hardware));
  o.adjustment.adjust.num_threads = 100000;
  EXPECT_THROW(pipeline::GateBeforeRun(b.p, o), InputError);
}

// issue 15: "0 points, 8643 outliers removed, reprojection rms 0.000 px" was stored as a run.
TEST(Gate, ARunWithAlmostNoPointsOrAlmostAllOutliersFailed) {
  pipeline::RunReport r;
  r.images = 21;
  r.adjustment.points = 0;
  r.adjustment.loop.removed_total = 8643;
  const auto none = pipeline::FailedRunReason(r);
  ASSERT_TRUE(none.has_value());
  EXPECT_NE(none->find("0 tie points for 21 images (fewer than 63) and 8643 outliers removed"),
            std::string::npos)
      << *none;
  // 63 = 3 per image is the floor; 62 fails, 63 passes.
  r.adjustment.loop.removed_total = 0;
  r.adjustment.points = 62;
  EXPECT_TRUE(pipeline::FailedRunReason(r).has_value());
  r.adjustment.points = 63;
  EXPECT_FALSE(pipeline::FailedRunReason(r).has_value());
  // 8650 points with 30 removed (the demo) is a result; 900 kept of 10000 (91 % removed) not.
  r.adjustment.points = 8650;
  r.adjustment.loop.removed_total = 30;
  EXPECT_FALSE(pipeline::FailedRunReason(r).has_value());
  r.adjustment.points = 900;
  r.adjustment.loop.removed_total = 9100;
  const auto outliers = pipeline::FailedRunReason(r);
  ASSERT_TRUE(outliers.has_value());
  EXPECT_NE(outliers->find("removed 9100 of 10000 tie points (91 %, more than 90 %)"),
            std::string::npos)
      << *outliers;
  r.adjustment.points = 1000;
  r.adjustment.loop.removed_total = 9000;  // exactly 90 %: still a result
  EXPECT_FALSE(pipeline::FailedRunReason(r).has_value());
}

// A block flown 1.5 deg east of zone 32's edge (12 E) but kept in EPSG:32632: PROJ transforms
// it (the warning zone of core/geo/crs.h), and `check` says so once for the block, naming the
// first image, instead of nothing (issue 15: "a warning for UTM zones slightly exceeded").
TEST(CrsPlausibility, ABlockALittleOutsideItsUtmZoneIsOneWarning) {
  Block b;
  const geo::CrsTransform utm(geo::kWgs84, "EPSG:32632");
  const Eigen::Vector3d east = utm.Apply({13.5, 47.0, 700.0}, nullptr);
  for (Image& im : b.p.images) im.gps->xyz += east - b.centre;
  b.p.control_points[0].xyz += east - b.centre;
  const auto problems = b.Problems();
  int near = 0;
  for (const Problem& p : problems) {
    if (p.text.find("a little outside the area of use") == std::string::npos) continue;
    ++near;
    EXPECT_FALSE(p.IsError()) << p.ToString();
    EXPECT_EQ(p.kind, "project");
    ASSERT_EQ(p.args.size(), 4u);
    EXPECT_EQ(p.args[0], "9");  // every image of the block
    EXPECT_EQ(p.args[2], "IMG_0");
    EXPECT_NE(p.args[3].find("outside the area of use of 'EPSG:32632'"), std::string::npos)
        << p.args[3];
  }
  EXPECT_EQ(near, 1) << Dump(problems);
  // Inside the zone: no such warning (the fixture's block at 11 E).
  for (const Problem& p : Block().Problems())
    EXPECT_EQ(p.text.find("a little outside the area of use"), std::string::npos) << p.ToString();
}
