// One geo::CrsTransform behind `aerotri-cli geo` and the importers (issue 15 item 6): the same
// EGM96 height at the same point, and the same area-of-use errors, named with the file's line
// and item by the importers.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/geo/crs.h"
#include "core/geo/geodesy.h"
#include "core/project/importers.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/strings.h"
#include "tests/support/run_cli.h"
#include "tests/support/temp_files.h"

namespace fs = std::filesystem;
using namespace aerotri;

namespace {

void Write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(GeoConsistency, GeoCliPoseAndControlImportersGiveTheSameEllipsoidalHeight) {
  const fs::path dir = test::FreshTempDir("aerotri_geo_consistency");
  // geo: EGM96 600 m at 47N 11E into UTM zone 32 (a 2D CRS: ellipsoidal heights).
  const test::CliOutput r = test::RunCli("geo --from egm96 --to EPSG:32632 47 11 600", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto f = SplitWhitespace(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  const double geo_h = std::stod(f[2]);
  // N = 49.611 m (the grid node of egm96_15.gtx; test_cli_geo reads it from the file).
  EXPECT_NEAR(geo_h, 649.611, 1e-3);

  Write(dir / "poses.csv", "name,lat,lon,h\nA,47,11,600\n");
  PoseCsvOptions po;
  po.crs = "egm96";
  PoseTable poses = ReadPoseCsv(dir / "poses.csv", po);
  TransformPoses(poses, "EPSG:32632");
  EXPECT_NEAR(poses.rows[0].gps.xyz.z(), geo_h, 1e-4);
  EXPECT_NEAR(poses.rows[0].gps.xyz.x(), std::stod(f[0]), 1e-4);

  Project project;
  project.crs = "EPSG:32632";
  Write(dir / "gcp.csv", "id,type,lon,lat,h\nG1,gcp,11,47,600\n");
  ControlImportOptions co;
  co.crs = "egm96";
  const std::vector<ControlPoint> cps = ReadControlCsv(dir / "gcp.csv", project, co);
  ASSERT_EQ(cps.size(), 1u);
  EXPECT_NEAR(cps[0].xyz.z(), geo_h, 1e-4);
  fs::remove_all(dir);
}

// Before, a pose at 170W imported into UTM zone 32 silently became northing 14,790,280.
TEST(GeoConsistency, ImportersRefusePointsFarOutsideTheProjectCrsNamingFileLineAndItem) {
  const fs::path dir = test::FreshTempDir("aerotri_geo_consistency_area");
  Write(dir / "poses.csv", "name,lat,lon,h\nA,47,11,600\nB,47,-170,600\n");
  PoseCsvOptions po;
  po.crs = "wgs84";
  PoseTable poses = ReadPoseCsv(dir / "poses.csv", po);
  const std::string e = ErrorOf([&] { TransformPoses(poses, "EPSG:32632"); });
  EXPECT_NE(e.find("poses.csv:3: image 'B'"), std::string::npos) << e;
  EXPECT_NE(e.find("outside the area of use of 'EPSG:32632'"), std::string::npos) << e;

  Project project;
  project.crs = "EPSG:32632";
  Write(dir / "gcp.csv", "id,type,lon,lat,h\nG1,gcp,11,47,600\nG2,gcp,-170,47,600\n");
  ControlImportOptions co;
  co.crs = "wgs84";
  const std::string c = ErrorOf([&] { ReadControlCsv(dir / "gcp.csv", project, co); });
  EXPECT_NE(c.find("gcp.csv:3: point 'G2'"), std::string::npos) << c;
  EXPECT_NE(c.find("outside the area of use of 'EPSG:32632'"), std::string::npos) << c;
  fs::remove_all(dir);
}
