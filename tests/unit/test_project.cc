// core/project: the project file (round trip, errors naming file + JSON path, atomic save,
// relative paths) and the computation frame / measured poses.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "core/geo/geodesy.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "tests/unit/test_project_util.h"

using namespace aerotri;
namespace fs = std::filesystem;
using aerotri::test::TempDir;
using aerotri::test::WriteText;

namespace {

// A small but complete project touching every field.
Project SampleProject() {
  Project p;
  p.crs = "EPSG:32633";
  p.origin = geo::Geodetic{48.2, 16.37, 180.5};
  Sensor s;
  s.id = "cam0";
  s.intrinsics = Intrinsics::Ideal(64, 48, 70.123456789);
  s.intrinsics.k1 = -0.0123;
  s.intrinsics.p2 = 1e-5;
  s.intrinsics.skew = 0.25;
  s.calibration = "exif";
  p.sensors.push_back(s);
  p.mounting.lever_arm_gps_ins = {0.1, -0.2, -1.3};
  p.mounting.boresight_deg = {0.01, -0.02, 0.5};
  for (int i = 0; i < 3; ++i) {
    Image im;
    im.name = "IMG_" + std::to_string(i) + ".tif";
    im.path = "images/" + im.name;
    im.sensor = "cam0";
    im.group = "strip1";
    im.time = 1000.0 + 0.1 * i;
    im.gps = GpsFix{{601234.5678 + 10 * i, 5340123.4567, 750.25}, {0.05, 0.05, 0.1}};
    AttitudeFix a;
    if (i == 1)
      a.opk = OmegaPhiKappa{0.5, -0.25, 91.0};
    else
      a.rph = RollPitchHeading{1.5, -2.5, 179.75};
    a.sigma_deg = {0.01, 0.01, 0.05};
    im.attitude = a;
    p.images.push_back(im);
  }
  p.images.push_back(Image{"no_pose.tif", "images/no_pose.tif", "cam0", "", {}, {}, {}});
  ControlPoint g{"G1", PointType::kGcp, {601240.0, 5340100.0, 181.0}, {0.01, 0.01, 0.02}, {}};
  g.observations.push_back(Observation{"IMG_0.tif", {12.25, 30.5}, 0.5});
  g.observations.push_back(Observation{"IMG_1.tif", {13.0, 31.0}, 1.0});
  g.observations.push_back(Observation{"IMG_2.tif", {14.125, 32.0}, 0.03, "auto-lsm"});
  p.control_points.push_back(g);
  p.control_points.push_back(
      ControlPoint{"C1", PointType::kCp, {601250.0, 5340110.0, 182.0}, {0.02, 0.02, 0.03}, {}});
  p.dem = DemRef{"dem/srtm.tif", DemRef::Vertical::kEgm96};
  p.ground_plane_height = 180.0;
  p.settings = {{"features", {{"max_features", 8000}, {"tile_px", 2048}}}};
  p.truth = "truth.json";
  return p;
}

}  // namespace

TEST(ProjectFile, SaveLoadRoundTripIsEqual) {
  TempDir tmp;
  const Project p = SampleProject();
  const fs::path file = tmp.path() / "project.json";
  SaveProject(p, file);
  const Project q = LoadProject(file);
  EXPECT_EQ(q.file, file);
  EXPECT_TRUE(q == p);
  // Exact doubles (shortest round-trip representation in the file).
  EXPECT_EQ(q.sensors[0].intrinsics.f, 70.123456789);
  EXPECT_EQ(q.images[0].gps->xyz.x(), 601234.5678);
  ASSERT_TRUE(q.images[1].attitude->opk.has_value());
  EXPECT_FALSE(q.images[1].attitude->rph.has_value());
  EXPECT_EQ(q.settings.at("features").at("tile_px"), 2048);
  // The observation's source tag survives; observations without one load with "" (older files).
  EXPECT_EQ(q.control_points[0].observations[2].source, "auto-lsm");
  EXPECT_EQ(q.control_points[0].observations[0].source, "");
  // Saving what was loaded gives the identical file.
  const fs::path again = tmp.path() / "again.json";
  SaveProject(q, again);
  std::ifstream a(file), b(again);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}),
            std::string(std::istreambuf_iterator<char>(b), {}));
  // Nothing but the two files remains (the temporary file was renamed away).
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path())) ++n;
  EXPECT_EQ(n, 2);
}

TEST(ProjectFile, ChangesTheFieldWhenTheModelDiffers) {
  // The equality the round trip relies on is not vacuous.
  Project a = SampleProject(), b = SampleProject();
  EXPECT_TRUE(a == b);
  b.images[2].attitude->rph->heading_deg += 1e-9;
  EXPECT_FALSE(a == b);
  b = a;
  b.control_points[0].observations[1].sigma_px = 2.0;
  EXPECT_FALSE(a == b);
  b = a;
  b.control_points[0].observations[2].source = "manual";
  EXPECT_FALSE(a == b);
  b = a;
  b.mounting.boresight_deg.z() = 0;
  EXPECT_FALSE(a == b);
  b = a;
  b.sensors[0].calibration.clear();
  EXPECT_FALSE(a == b);
}

TEST(ProjectFile, NullAndNanCoordinatesLoadAsNan) {
  TempDir tmp;
  Project p = SampleProject();
  p.images[0].gps->xyz.y() = std::numeric_limits<double>::quiet_NaN();
  const fs::path file = tmp.path() / "p.json";
  SaveProject(p, file);
  const Project q = LoadProject(file);  // must not throw: validation reports it
  EXPECT_TRUE(std::isnan(q.images[0].gps->xyz.y()));
  EXPECT_FALSE(q.images[0].gps->IsFinite());
  EXPECT_TRUE(q == p);

  std::ifstream in(file);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(text.find("\"y\": null"), std::string::npos);
}

TEST(ProjectFile, BareNanAndInfinityTokensLoadAsNan) {
  // As Python's json.dump writes them; strings containing the words are left alone.
  const Project p = ParseProject(
      R"({"version":1,"crs":"EPSG:32633","images":[
          {"name":"NaN Infinity","gps":{"x":NaN,"y":-Infinity,"z":Infinity}}]})",
      "p.json");
  EXPECT_EQ(p.images[0].name, "NaN Infinity");
  EXPECT_TRUE(std::isnan(p.images[0].gps->xyz.x()));
  EXPECT_TRUE(std::isnan(p.images[0].gps->xyz.y()));
  EXPECT_TRUE(std::isnan(p.images[0].gps->xyz.z()));
  // Parse errors after a replacement still point at the right line.
  try {
    ParseProject("{\"crs\": NaN,\n\"images\": [,]}", "q.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("q.json:2:"), std::string::npos) << e.what();
  }
}

TEST(ProjectFile, PathsAreRelativeAndRebasedOnSaveAs) {
  TempDir tmp;
  Project p = SampleProject();
  p.file = tmp.path() / "a" / "project.json";
  fs::create_directories(tmp.path() / "a");
  fs::create_directories(tmp.path() / "b" / "deep");
  EXPECT_EQ(p.Resolve("images/IMG_0.tif"), tmp.path() / "a" / "images/IMG_0.tif");
  EXPECT_EQ(p.Resolve("/abs/x.tif"), fs::path("/abs/x.tif"));

  SaveProject(p, tmp.path() / "b" / "deep" / "p.json");
  const Project q = LoadProject(tmp.path() / "b" / "deep" / "p.json");
  EXPECT_EQ(q.images[0].path, "../../a/images/IMG_0.tif");
  EXPECT_EQ(q.dem->path, "../../a/dem/srtm.tif");
  // Both resolve to the same file on disk.
  EXPECT_EQ(fs::weakly_canonical(q.Resolve(q.images[0].path)),
            fs::weakly_canonical(p.Resolve(p.images[0].path)));
}

TEST(ProjectFile, ErrorsNameFileAndJsonPath) {
  TempDir tmp;
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const fs::path f = tmp.path() / "bad.json";
    WriteText(f, text);
    try {
      LoadProject(f);
      ADD_FAILURE() << "no error for: " << text;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(f.string()), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << "expected '" << needle << "' in: " << what;
    }
  };
  expect_error(R"({"crs":"EPSG:32633", "images":[{"name":"a","gps":{"x":"1","y":2,"z":3}}]})",
               "images[0].gps.x: expected a number, got string");
  expect_error(R"({"crs":"EPSG:32633", "images":[{"name":"a"},{"name":"b","gps":{"x":1,"z":3}}]})",
               "images[1].gps.y: missing");
  expect_error("{\"crs\":\"EPSG:32633\",\n \"images\": [\n {\"name\": }]}", "bad.json:3:");
  expect_error(
      R"({"crs":"EPSG:32633", "control_points":[{"id":"G","type":"gpc","x":1,"y":2,"z":3}]})",
      "control_points[0].type: expected \"gcp\" or \"cp\"");
  expect_error(R"({"crs":"EPSG:32633", "version": 7})", "newer Aerotri");
  expect_error(R"({"format":"something-else","crs":"EPSG:32633"})", "not an Aerotri project");
  expect_error(
      R"({"crs":"EPSG:32633","images":[{"name":"a","attitude":{"roll":1,"pitch":2,"heading":3,"omega":0}}]})",
      "images[0].attitude: mixes");
  expect_error(R"({"crs":"EPSG:32633","dem":{"path":"d.tif"}})", "dem.vertical: missing");
  expect_error(R"({"images":[]})", "crs: missing");
  expect_error(
      R"({"crs":"EPSG:32633","sensors":[{"id":"c","width":9,"height":9,"f_px":9,"calibration":"exf"}]})",
      "sensors[0].calibration: 'exf': expected \"exif\"");
  try {
    LoadProject(tmp.path() / "missing.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.json"), std::string::npos);
  }
  // A folder (an operator's `aerotri-cli run survey/`) is named as such, with the file to give.
  const auto folder_error = [](const fs::path& dir) {
    try {
      LoadProject(dir);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  fs::create_directories(tmp.path() / "survey");
  EXPECT_NE(folder_error(tmp.path() / "survey").find("no project.json"), std::string::npos);
  WriteText(tmp.path() / "survey" / "project.json", "{}");
  EXPECT_NE(folder_error(tmp.path() / "survey")
                .find("give " + (tmp.path() / "survey" / "project.json").string()),
            std::string::npos)
      << folder_error(tmp.path() / "survey");
}

TEST(ProjectFile, UnknownKeysWarnWithSuggestionAndNeverFail) {
  std::vector<std::string> warnings;
  SetLogSink([&](LogLevel level, const std::string& m) {
    if (level == LogLevel::kWarning) warnings.push_back(m);
  });
  const Project p = ParseProject(
      R"({"format":"aerotri-project","version":1,"crs":"EPSG:32633","future_key":1,
          "images":[{"name":"a","snesor":"cam0"}]})",
      "p.json");
  SetLogSink(nullptr);
  EXPECT_EQ(p.images.size(), 1u);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("future_key"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("images[0].snesor"), std::string::npos) << warnings[1];
  EXPECT_NE(warnings[1].find("did you mean 'sensor'"), std::string::npos) << warnings[1];
}

TEST(ProjectFrame, OriginIsTheBlockCentreOnTheEllipsoid) {
  Project p = SampleProject();
  p.origin.reset();
  const geo::Geodetic o = ProjectOrigin(p);
  // Mean of the three finite GPS positions, through PROJ back to lat/lon; check against
  // GeographicLib's UTM of that lat/lon.
  const geo::UtmResult u = geo::ToUtm(o.lat_deg, o.lon_deg);
  EXPECT_EQ(u.zone, 33);
  EXPECT_NEAR(u.easting, 601244.5678, 1e-3);
  EXPECT_NEAR(u.northing, 5340123.4567, 1e-3);
  EXPECT_EQ(o.h, 0.0);
  p.origin = geo::Geodetic{48.0, 16.0, 100.0};
  EXPECT_EQ(ProjectOrigin(p).lat_deg, 48.0);
  Project empty;
  empty.crs = "EPSG:32633";
  EXPECT_THROW(ProjectOrigin(empty), InputError);
}

TEST(ProjectFrame, MeasuredPoseNadirRphAndOpk) {
  Project p;
  p.crs = "EPSG:32633";
  const geo::UtmResult u = geo::ToUtm(48.2, 16.37);
  p.origin = geo::Geodetic{48.2, 16.37, 0.0};
  // Antenna 1.3 m above the INS (INS z is down), camera at the INS centre.
  p.mounting.lever_arm_gps_ins = {0.0, 0.0, -1.3};
  Image im;
  im.name = "a";
  im.gps = GpsFix{};
  im.gps->xyz = {u.easting, u.northing, 1000.0};
  im.attitude = AttitudeFix{};
  im.attitude->rph = RollPitchHeading{0, 0, 0};
  const geo::Georeference georef = MakeGeoreference(p);
  const auto pose = MeasuredPose(p, im, georef);
  ASSERT_TRUE(pose.has_value());
  // Level INS heading north, default mount: camera x = east, y = south, z = down.
  Eigen::Matrix3d expected;
  expected << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  EXPECT_LT(RotationAngleDeg(pose->R_cam_from_world, expected), 1e-6);
  EXPECT_NEAR(pose->C.x(), 0.0, 1e-3);
  EXPECT_NEAR(pose->C.y(), 0.0, 1e-3);
  EXPECT_NEAR(pose->C.z(), 1000.0 - 1.3, 1e-3);

  // omega = phi = kappa = 0: image top to GRID north, which is rotated from true north by the
  // meridian convergence (GeographicLib's value, independent of PROJ).
  im.attitude = AttitudeFix{};
  im.attitude->opk = OmegaPhiKappa{0, 0, 0};
  const auto pose_opk = MeasuredPose(p, im, georef);
  ASSERT_TRUE(pose_opk.has_value());
  EXPECT_NEAR(RotationAngleDeg(pose_opk->R_cam_from_world, expected), std::abs(u.convergence_deg),
              1e-5);
  EXPECT_GT(std::abs(u.convergence_deg), 0.5);
  EXPECT_NEAR(pose_opk->C.z(), 1000.0 - 1.3, 1e-3);

  im.gps->xyz.x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(MeasuredPose(p, im, georef).has_value());
  im.gps.reset();
  EXPECT_FALSE(MeasuredPose(p, im, georef).has_value());
}
