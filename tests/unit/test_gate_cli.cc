// The gate of issue 15 through the real aerotri-cli binary: `run` stops on what `check` reports
// as an error, before any stage, and stores nothing; `new` exits 1 and writes nothing when it
// finds an input error.

#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "core/geo/crs.h"
#include "tests/support/run_cli.h"
#include "tests/unit/test_project_util.h"

namespace fs = std::filesystem;
using aerotri::test::RunCli;
using aerotri::test::TempDir;
using aerotri::test::WriteText;
using json = nlohmann::json;

namespace {

std::string Q(const fs::path& p) {
  std::string s(1, '\'');
  s += p.string();
  s += '\'';
  return s;
}

json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

void WriteJson(const fs::path& p, const json& j) {
  std::ofstream out(p);
  out << j.dump(1);
}

// Lines of `aerotri-cli runs` that list a stored run (they start with its id).
int StoredRuns(const fs::path& project) {
  const auto r = RunCli("runs " + Q(project));
  int n = 0;
  std::istringstream in(r.out);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) ++n;
  return n;
}

// One synthetic survey (demo preset at scale 0.05, no images: runs use correspondences from
// truth) per test process, copied for each case.
const fs::path& Survey() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("aerotri-gate-" + std::to_string(::getpid()));
    fs::remove_all(d);
    const auto r = RunCli("synth --preset demo --scale 0.05 --no-images --out " + Q(d / "survey"));
    EXPECT_EQ(r.status, 0) << r.out;
    return d / "survey";
  }();
  return dir;
}

struct Case {
  const char* name;
  std::function<void(json&, const fs::path& dir)> edit;
  const char* check_says;  // a piece of the error line `check` prints
};

}  // namespace

// Every reproduction of issue 15's "run does not apply the checks that check applies": `check`
// exits 1, and `run` now exits 1 too, naming the same error, with no run stored. (On the code
// before the gate `run` exited 0 and stored the run for each of these; checked.)
TEST(CliGate, RunStopsOnEveryErrorCheckReportsAndStoresNothing) {
  const std::vector<Case> cases = {
      {"negative focal length", [](json& j, const fs::path&) { j["sensors"][0]["f_px"] = -694.4; },
       "sensor 'frame'"},
      {"principal point far outside",
       [](json& j, const fs::path&) { j["sensors"][0]["cx"] = -5000; },
       "principal point (-5000, 235) lies outside the 722x471 image"},
      {"heading 1e300",
       [](json& j, const fs::path&) { j["images"][0]["attitude"]["heading"] = 1e300; },
       "attitude heading = 1e+300 deg is outside"},
      {"control observation x = 1e6",
       [](json& j, const fs::path&) { j["control_points"][0]["observations"][0]["x"] = 1e6; },
       "is outside the 722x471 image"},
      {"width 0", [](json& j, const fs::path&) { j["sensors"][0]["width"] = 0; }, "sensor 'frame'"},
      {"GPS sigma 0",
       [](json& j, const fs::path&) {
         j["images"][0]["gps"]["sigma"] = {0.0, 0.08, 0.15};
       },
       "GPS sigma[0] must be a positive number (got 0)"},
      {"GPS sigma negative",
       [](json& j, const fs::path&) {
         j["images"][1]["gps"]["sigma"] = {0.08, -1.0, 0.15};
       },
       "GPS sigma[1] must be a positive number (got -1)"},
      {"sensor-size mismatch",
       [](json& j, const fs::path& dir) {
         // One real image file, 64 x 48 px, where the sensor says 722 x 471.
         const fs::path f = dir / "images" / "s01_001.png";
         fs::create_directories(f.parent_path());
         ASSERT_TRUE(cv::imwrite(f.string(), cv::Mat(48, 64, CV_8UC1, cv::Scalar(7))));
         j["images"][0]["path"] = "images/s01_001.png";
       },
       "is 64x48 px but sensor 'frame' is 722x471"},
      {"duplicate sensor id",
       [](json& j, const fs::path&) { j["sensors"].push_back(j["sensors"][0]); },
       "duplicate sensor id"},
      {"duplicate control id",
       [](json& j, const fs::path&) {
         j["control_points"][1]["id"] = j["control_points"][0]["id"];
       },
       "duplicate point id"},
      {"num_threads 100000",
       [](json& j, const fs::path&) { j["settings"]["adjustment"]["num_threads"] = 100000; },
       "num_threads must be in [1, 256] (got 100000)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir tmp;
    fs::copy(Survey(), tmp.path() / "s", fs::copy_options::recursive);
    const fs::path project = tmp.path() / "s" / "project.json";
    json j = ReadJson(project);
    c.edit(j, tmp.path() / "s");
    WriteJson(project, j);

    const auto check = RunCli("check " + Q(project));
    EXPECT_EQ(check.status, 1) << check.out;
    EXPECT_NE(check.out.find(c.check_says), std::string::npos) << check.out;

    const auto run =
        RunCli("run " + Q(project) + " --correspondences-from-truth --out " + Q(tmp.path() / "r"));
    EXPECT_EQ(run.status, 1) << run.out;
    EXPECT_NE(run.out.find(c.check_says), std::string::npos) << run.out;
    EXPECT_FALSE(fs::exists(tmp.path() / "r" / "report.json"));
    EXPECT_EQ(StoredRuns(project), 0);
  }
}

// The unchanged survey passes the gate: `check` exits 0 (a run from truth does not need the
// image files, so their absence is no error for it; `check` does list them).
TEST(CliGate, MissingImageFilesStopOnlyRunsThatOpenThem) {
  const fs::path project = Survey() / "project.json";
  const auto check = RunCli("check " + Q(project));
  EXPECT_EQ(check.status, 1) << check.out;  // 21 images not rendered: file not found
  EXPECT_NE(check.out.find("file not found: images/s01_001.tif"), std::string::npos) << check.out;
  // A run that matches the images stops on them; the run from truth passes the gate (it fails
  // later only if the adjustment does, not here: --rounds -1 is refused after the gate).
  TempDir tmp;
  const auto run = RunCli("run " + Q(project) + " --out " + Q(tmp.path() / "r"));
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_NE(run.out.find("file not found: images/s01_001.tif"), std::string::npos) << run.out;
  const auto truth =
      RunCli("run " + Q(project) + " --correspondences-from-truth --rounds -1 --out " +
             Q(tmp.path() / "r"));
  EXPECT_EQ(truth.status, 1) << truth.out;
  EXPECT_EQ(truth.out.find("file not found"), std::string::npos) << truth.out;
  EXPECT_NE(truth.out.find("outlier rounds must be in [0, 100] (got -1)"), std::string::npos)
      << truth.out;
  EXPECT_EQ(StoredRuns(project), 0);
}

// GCPs in a gcp_list.txt with the wrong UTM zone (issue 15: 456 km from the block, then "0
// points, 8643 outliers removed"): `check` names the distance and the zone that fits, and `run`
// stops. The coordinates are the zone-33N numbers of the true positions, read as the project's
// zone 32N: 6 degrees of longitude west at 47.0 N, R cos(phi) 6 deg = 455 km minus the offset
// from the block's edge.
TEST(CliGate, ControlPointsInTheWrongUtmZoneAreNamedWithTheZoneThatFits) {
  TempDir tmp;
  fs::copy(Survey(), tmp.path() / "s", fs::copy_options::recursive);
  const fs::path project = tmp.path() / "s" / "project.json";
  json j = ReadJson(project);
  ASSERT_EQ(j["crs"], "EPSG:32632");
  aerotri::geo::CrsTransform to33("EPSG:32632", "EPSG:32633");
  for (json& cp : j["control_points"]) {
    const Eigen::Vector3d p = to33.Apply({cp["x"].get<double>(), cp["y"].get<double>(), 0.0});
    cp["x"] = p.x();
    cp["y"] = p.y();
  }
  WriteJson(project, j);
  const auto check = RunCli("check " + Q(project));
  EXPECT_EQ(check.status, 1) << check.out;
  // Every control point has observations: one error each.
  size_t far = 0;
  for (size_t pos = 0; (pos = check.out.find("km from the block", pos)) != std::string::npos; ++pos)
    ++far;
  EXPECT_EQ(far, j["control_points"].size()) << check.out;
  const std::string gcp =
      "error: control point '" + j["control_points"][0]["id"].get<std::string>() + "': lies ";
  const size_t at = check.out.find(gcp);
  ASSERT_NE(at, std::string::npos) << check.out;
  const double km = std::stod(check.out.substr(at + gcp.size()));
  // The block lies around 11.0 E 47.0 N (the demo preset); the GCPs inside it, moved 6 deg west:
  // 6371 km * cos(47.0 deg) * 6 deg * pi / 180 = 455.0 km, less the distance from the block's
  // edge (< 2 km at this scale), measured in the UTM grid (scale 1.0007 4 deg from the central
  // meridian, the parallel curving 6 km north): up to 0.4 % more.
  EXPECT_GT(km, 450.0);
  EXPECT_LT(km, 457.0);
  EXPECT_NE(check.out.find("as EPSG:32633 (WGS 84 / UTM zone 33N) coordinates read as "
                           "EPSG:32632 (WGS 84 / UTM zone 32N)"),
            std::string::npos)
      << check.out;
  const auto run =
      RunCli("run " + Q(project) + " --correspondences-from-truth --out " + Q(tmp.path() / "r"));
  EXPECT_EQ(run.status, 1) << run.out;
  EXPECT_EQ(StoredRuns(project), 0);
}

// issue 15: "run then exits 0 with 0 points, 8643 outliers removed, reprojection rms 0.000 px".
// A run whose adjustment keeps almost no tie points is reported as failed (exit 1), writes no
// report and stores nothing; the same survey with clean correspondences is stored. 97 % of the
// synthetic keypoints displaced by 10..40 px leave 28 of ~1100 points, fewer than 3 per image.
TEST(CliGate, ARunThatKeepsAlmostNoPointsFailsAndIsNotStored) {
  TempDir tmp;
  fs::copy(Survey(), tmp.path() / "s", fs::copy_options::recursive);
  const fs::path project = tmp.path() / "s" / "project.json";
  const auto bad =
      RunCli("run " + Q(project) + " --correspondences-from-truth --truth-outliers 0.97 --out " +
             Q(tmp.path() / "bad"));
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("error: run failed: the adjustment ended with "), std::string::npos)
      << bad.out;
  EXPECT_NE(bad.out.find("tie points for 21 images (fewer than 63)"), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(tmp.path() / "bad" / "report.json"));
  EXPECT_EQ(StoredRuns(project), 0);

  const auto good =
      RunCli("run " + Q(project) + " --correspondences-from-truth --out " + Q(tmp.path() / "good"));
  EXPECT_EQ(good.status, 0) << good.out;
  EXPECT_TRUE(fs::exists(tmp.path() / "good" / "report.json"));
  EXPECT_EQ(StoredRuns(project), 1);
}

namespace {

// Three 64x48 images, lat/lon poses (1000 m ellipsoidal, ground ~180 m) around 48.2 N 16.37 E.
void WriteSmallBlock(const fs::path& dir, const std::string& third_altitude = "1000") {
  fs::create_directories(dir / "images");
  for (int i = 1; i <= 3; ++i)
    cv::imwrite((dir / "images" / ("IMG_" + std::to_string(i) + ".tif")).string(),
                cv::Mat(48, 64, CV_8UC1, cv::Scalar(10 * i)));
  WriteText(dir / "poses.csv",
            "name,lat,lon,alt,omega,phi,kappa\n"
            "IMG_1,48.2000,16.3700,1000,0,0,0\n"
            "IMG_2,48.2005,16.3700,1000,1,2,3\n"
            "IMG_3,48.2010,16.3700," +
                third_altitude + ",0,0,180\n");
}

std::string NewCommand(const fs::path& dir) {
  return "new " + Q(dir / "p" / "project.json") + " --images " + Q(dir / "images") + " --poses " +
         Q(dir / "poses.csv") + " --poses-crs EPSG:4326 --sensor f_px=60";
}

// A 100 x 100 DEM of 10 m cells at 180 m; `georeferenced`: in UTM 33N with its corner at
// (e0, n0); `nodata`: every cell is the nodata value.
void WriteDem(const fs::path& file, bool georeferenced, double e0, double n0, bool nodata) {
  GDALAllRegister();
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
      file.c_str(), 100, 100, 1, GDT_Float32, nullptr);
  ASSERT_NE(ds, nullptr);
  if (georeferenced) {
    double gt[6] = {e0, 10.0, 0.0, n0 + 1000.0, 0.0, -10.0};
    ds->SetGeoTransform(gt);
    OGRSpatialReference srs;
    srs.importFromEPSG(32633);
    ds->SetSpatialRef(&srs);
  }
  std::vector<float> z(100 * 100, nodata ? -9999.0f : 180.0f);
  if (nodata) ds->GetRasterBand(1)->SetNoDataValue(-9999.0);
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 100, 100, z.data(), 100, 100,
                                           GDT_Float32, 0, 0),
            CE_None);
  GDALClose(ds);
}

}  // namespace

// issue 15: "`new` exits 0 after printing error:" (pose height 1e308, a GCP pixel outside the
// image) "and accepts DEMs that do not cover the block, have no georeferencing, or are all
// nodata". Each exits 1 now and writes nothing (checked to exit 0 and write the project before).
TEST(CliGate, NewExitsOneOnInputErrorsAndWritesNothing) {
  // The block's UTM 33N position, for DEMs under it or 50 km away.
  aerotri::geo::CrsTransform utm(aerotri::geo::kWgs84, "EPSG:32633");
  const Eigen::Vector3d centre = utm.Apply({16.37, 48.2005, 0.0});
  struct NewCase {
    const char* name;
    std::string third_altitude;
    std::function<std::string(const fs::path&)> extra;  // more arguments for `new`
    const char* says;
  };
  const std::vector<NewCase> cases = {
      {"pose height 1e308", "1e308", [](const fs::path&) { return std::string(); },
       "GPS height 1e+308 m is outside the plausible range"},
      {"GCP pixel outside the image", "1000",
       [](const fs::path& dir) {
         WriteText(dir / "gcp_list.txt",
                   "EPSG:4326\n16.3701 48.2003 180 1000 10 IMG_1.tif\n"
                   "16.3701 48.2003 180 30 20 IMG_2.tif\n");
         return " --control " + Q(dir / "gcp_list.txt");
       },
       "pixel (999.5, 9.5) is outside the 64x48 image"},  // gcp_list: pixel corner origin
      {"DEM 50 km away", "1000",
       [&](const fs::path& dir) {
         WriteDem(dir / "dem.tif", true, centre.x() + 50000, centre.y(), false);
         return " --dem " + Q(dir / "dem.tif") + " --dem-vertical ellipsoidal";
       },
       "footprint not covered by the DEM"},
      {"DEM without georeferencing", "1000",
       [&](const fs::path& dir) {
         WriteDem(dir / "dem.tif", false, 0, 0, false);
         return " --dem " + Q(dir / "dem.tif") + " --dem-vertical ellipsoidal";
       },
       "the DEM has no geotransform (it is not georeferenced)"},
      {"DEM all nodata", "1000",
       [&](const fs::path& dir) {
         WriteDem(dir / "dem.tif", true, centre.x() - 500, centre.y() - 500, true);
         return " --dem " + Q(dir / "dem.tif") + " --dem-vertical ellipsoidal";
       },
       "footprint not covered by the DEM"}  // voids outside the data = outside,
  };
  for (const NewCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir tmp;
    WriteSmallBlock(tmp.path(), c.third_altitude);
    const auto r = RunCli(NewCommand(tmp.path()) + c.extra(tmp.path()));
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the project was not written"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(tmp.path() / "p" / "project.json"));
    EXPECT_FALSE(fs::exists(tmp.path() / "p"));
  }
  // The same block with a DEM under it is a project (exit 0), and a check point without
  // observations, which only a run needs, is printed but does not stop `new`.
  TempDir tmp;
  WriteSmallBlock(tmp.path());
  WriteDem(tmp.path() / "dem.tif", true, centre.x() - 500, centre.y() - 500, false);
  WriteText(tmp.path() / "control.csv",
            "id;type;lat;lon;h;sigma\nC1;cp;48.2007;16.3699;181;0.03\n");
  const auto ok = RunCli(NewCommand(tmp.path()) + " --dem " + Q(tmp.path() / "dem.tif") +
                         " --dem-vertical ellipsoidal --control " + Q(tmp.path() / "control.csv") +
                         " --control-crs EPSG:4326");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("error: control point 'C1': check point has 0 observations"),
            std::string::npos)
      << ok.out;
  EXPECT_TRUE(fs::exists(tmp.path() / "p" / "project.json"));
}
