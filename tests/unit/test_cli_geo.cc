// aerotri-cli geo: the acceptance command of the foundation issue, through the real binary.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/geo/geodesy.h"
#include "core/util/strings.h"
#include "tests/support/run_cli.h"

using aerotri::test::CliOutput;
using aerotri::test::RunCli;

TEST(CliGeo, ViennaToUtm33) {
  const CliOutput r = RunCli("geo --from wgs84 --to utm 48.2082 16.3738 200", false);  // stdout
  ASSERT_EQ(r.status, 0) << r.out;
  const auto f = aerotri::SplitWhitespace(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  // Four decimals, as DESIGN.md §5 fixes.
  EXPECT_EQ(f[0].size() - f[0].find('.') - 1, 4u);
  // The CLI goes through PROJ; GeographicLib's Krueger series is the independent reference.
  const aerotri::geo::UtmResult ref = aerotri::geo::ToUtm(48.2082, 16.3738);
  EXPECT_EQ(ref.zone, 33);
  EXPECT_NEAR(std::stod(f[0]), ref.easting, 1e-3) << r.out;
  EXPECT_NEAR(std::stod(f[1]), ref.northing, 1e-3) << r.out;
  EXPECT_EQ(f[2], "200.0000");
}

TEST(CliGeo, GeographicIsPrintedLatLonWithNineDecimals) {
  // stdout only: which CRS PROJ understood goes to stderr.
  const CliOutput r = RunCli("geo --from ecef --to wgs84 6378137 0 0", false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, "0.000000000 0.000000000 0.0000\n");
}

TEST(CliGeo, BadInputExitsOneAndNamesIt) {
  CliOutput r = RunCli("geo --from EPSG:123456789 --to wgs84 1 2 3");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("EPSG:123456789"), std::string::npos) << r.out;
  r = RunCli("geo --from wgs84 --to utm 48.2 nan 200");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("'nan'"), std::string::npos) << r.out;
}

TEST(CliGeo, PrjFileAndProjStringWithoutTypeCrsAndTheNamesOnStderr) {
  std::string tmpl = (std::filesystem::temp_directory_path() / "aerotri-cli-geo-XXXXXX").string();
  ASSERT_NE(::mkdtemp(tmpl.data()), nullptr);
  const std::filesystem::path dir = tmpl;
  // An ArcGIS .prj of UTM 51N (ESRI WKT) and the Miaoli block's first frame (EXIF position).
  const std::filesystem::path prj = dir / "block.prj";
  std::ofstream(prj) << "PROJCS[\"WGS_1984_UTM_Zone_51N\",GEOGCS[\"GCS_WGS_1984\","
                        "DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],"
                        "PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]],"
                        "PROJECTION[\"Transverse_Mercator\"],PARAMETER[\"False_Easting\",500000.0],"
                        "PARAMETER[\"False_Northing\",0.0],PARAMETER[\"Central_Meridian\",123.0],"
                        "PARAMETER[\"Scale_Factor\",0.9996],PARAMETER[\"Latitude_Of_Origin\",0.0],"
                        "UNIT[\"Meter\",1.0]]\n";
  const std::string args =
      "geo --from wgs84 --to '" + prj.string() + "' 24.68027804 120.9517016 186.57";
  CliOutput r = RunCli(args, false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto f = aerotri::SplitWhitespace(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;  // stdout: just "A' B' C'"
  const aerotri::geo::UtmResult ref = aerotri::geo::ToUtm(24.68027804, 120.9517016);
  EXPECT_NEAR(std::stod(f[0]), ref.easting, 1e-3) << r.out;
  EXPECT_NEAR(std::stod(f[1]), ref.northing, 1e-3) << r.out;
  // stderr names both CRS as PROJ understood them.
  r = RunCli(args);
  EXPECT_NE(r.out.find("geo: from WGS 84 (EPSG:4979"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("geo: to WGS 84 / UTM zone 51N (EPSG:32651; projected, Transverse Mercator"),
            std::string::npos)
      << r.out;

  // A PROJ string as users write it (no +type=crs): lon 25 is its central meridian, x = 0.
  r = RunCli(
      "geo --from wgs84 --to '+proj=tmerc +lat_0=0 +lon_0=25 +k=1 +x_0=0 +y_0=0 +datum=WGS84 "
      "+units=m +no_defs' 60 25 10");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\n0.0000 "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("geo: to unnamed CRS (projected, Transverse Mercator"), std::string::npos)
      << r.out;

  // A missing .prj is named.
  r = RunCli("geo --from wgs84 --to '" + (dir / "nope.prj").string() + "' 60 25 10");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("nope.prj"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}
