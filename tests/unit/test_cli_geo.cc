// aerotri-cli geo: the acceptance command of the foundation issue, through the real binary;
// and geo::CrsTransform's heights and areas of use, which geo prints.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/geo/crs.h"
#include "core/geo/geodesy.h"
#include "core/util/error.h"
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

namespace {

// EGM96 undulation at a node of the 15' grid, read from the grid file itself (big-endian GTX:
// lat0, lon0, dlat, dlon as doubles, rows and columns as int32, then float32 rows from the
// south), so the expected heights do not come from PROJ's vgridshift.
double Egm96NodeFromGtx(double lat, double lon) {
  std::ifstream in("/usr/share/proj/egm96_15.gtx", std::ios::binary);
  EXPECT_TRUE(in) << "egm96_15.gtx (Debian package proj-data) is needed";
  auto be = [&](auto* v) {
    unsigned char b[8];
    in.read(reinterpret_cast<char*>(b), sizeof *v);
    unsigned char r[8];
    for (size_t i = 0; i < sizeof *v; ++i) r[i] = b[sizeof *v - 1 - i];
    std::memcpy(v, r, sizeof *v);
  };
  double lat0 = 0, lon0 = 0, dlat = 0, dlon = 0;
  int32_t rows = 0, cols = 0;
  be(&lat0), be(&lon0), be(&dlat), be(&dlon), be(&rows), be(&cols);
  const long r = std::lround((lat - lat0) / dlat);
  const long c = std::lround(std::fmod(lon - lon0 + 360.0, 360.0) / dlon);
  EXPECT_NEAR(lat0 + r * dlat, lat, 1e-9) << "not a grid node";
  in.seekg(40 + 4 * (r * cols + c));
  float n = 0;
  be(&n);
  return n;
}

std::vector<std::string> Fields(const std::string& line) {
  return aerotri::SplitWhitespace(line);
}

}  // namespace

// Issue 15: "--to utm" printed the EGM96 height unchanged (600.0000) while "--to wgs84" printed
// 649.6110. A 2D CRS's heights are WGS 84 ellipsoidal (DESIGN.md §3), so both add N.
TEST(CliGeo, Egm96HeightsAreConvertedToEveryTarget) {
  const double N = Egm96NodeFromGtx(47.0, 11.0);  // 49.6110 m (grid node: no interpolation)
  EXPECT_NEAR(N, 49.611, 0.001);
  const aerotri::geo::UtmResult ref = aerotri::geo::ToUtm(47.0, 11.0);
  char expected_h[32];
  std::snprintf(expected_h, sizeof expected_h, "%.4f", 600.0 + N);

  CliOutput r = RunCli("geo --from egm96 --to utm 47 11 600", false);
  ASSERT_EQ(r.status, 0) << r.out;
  auto f = Fields(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  EXPECT_NEAR(std::stod(f[0]), ref.easting, 1e-3) << r.out;
  EXPECT_NEAR(std::stod(f[1]), ref.northing, 1e-3) << r.out;
  EXPECT_EQ(f[2], expected_h) << r.out;
  // The same height through a 3D target and an explicit zone.
  for (const char* to : {"wgs84", "EPSG:32632", "utm32n"}) {
    r = RunCli(std::string("geo --from egm96 --to ") + to + " 47 11 600", false);
    ASSERT_EQ(r.status, 0) << to << ": " << r.out;
    f = Fields(r.out);
    ASSERT_EQ(f.size(), 3u) << r.out;
    EXPECT_EQ(f[2], expected_h) << to << ": " << r.out;
  }
  // And back: UTM (ellipsoidal) -> EGM96 subtracts N.
  r = RunCli("geo --from EPSG:32632 --to egm96 " + std::to_string(ref.easting) + " " +
                 std::to_string(ref.northing) + " " + expected_h,
             false);
  ASSERT_EQ(r.status, 0) << r.out;
  f = Fields(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  EXPECT_NEAR(std::stod(f[0]), 47.0, 1e-8);
  EXPECT_NEAR(std::stod(f[1]), 11.0, 1e-8);
  EXPECT_NEAR(std::stod(f[2]), 600.0, 1e-4) << r.out;
  // UTM -> UTM with EGM96 heights (a compound target).
  r = RunCli("geo --from EPSG:32632 --to EPSG:32632+5773 " + std::to_string(ref.easting) + " " +
                 std::to_string(ref.northing) + " " + expected_h,
             false);
  ASSERT_EQ(r.status, 0) << r.out;
  f = Fields(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  EXPECT_NEAR(std::stod(f[2]), 600.0, 1e-4) << r.out;

  // stderr says which height each side has.
  r = RunCli("geo --from egm96 --to utm 47 11 600");
  EXPECT_NE(r.out.find("geo: height: EGM96 height -> WGS 84 ellipsoidal height (2D CRS)"),
            std::string::npos)
      << r.out;
}

TEST(CrsTransformHeights, TwoDimensionalCrsHeightsAreWgs84EllipsoidalBothWays) {
  using aerotri::geo::CrsTransform;
  const double N = Egm96NodeFromGtx(47.0, 11.0);
  const aerotri::geo::UtmResult ref = aerotri::geo::ToUtm(47.0, 11.0);
  const Eigen::Vector3d utm(ref.easting, ref.northing, 600.0 + N);
  // Geographic 2D + EGM96 <-> projected 2D, both directions.
  const CrsTransform egm_to_utm("egm96", "EPSG:32632");
  EXPECT_NEAR(egm_to_utm.Apply({11.0, 47.0, 600.0}).z(), 600.0 + N, 1e-4);
  EXPECT_NEAR(egm_to_utm.ApplyInverse(utm).z(), 600.0, 1e-4);
  const CrsTransform utm_to_egm("EPSG:32632", "egm96");
  EXPECT_NEAR(utm_to_egm.Apply(utm).z(), 600.0, 1e-4);
  // A 2D geographic CRS is ellipsoidal too.
  EXPECT_NEAR(CrsTransform("EPSG:4326", "egm96").Apply({11.0, 47.0, 600.0 + N}).z(), 600.0, 1e-4);
  EXPECT_NEAR(CrsTransform("egm96", "EPSG:4326").Apply({11.0, 47.0, 600.0}).z(), 600.0 + N, 1e-4);
  // 2D -> 2D and 3D -> 3D keep what they kept.
  EXPECT_NEAR(CrsTransform("EPSG:4326", "EPSG:32632").Apply({11.0, 47.0, 600.0}).z(), 600.0, 1e-9);
  EXPECT_NEAR(CrsTransform("wgs84", "EPSG:32632+5773").Apply({11.0, 47.0, 600.0 + N}).z(), 600.0,
              1e-4);
}

// Issue 15: 47N 170W "in" UTM zone 32 printed northing 14,790,280 with exit 0.
TEST(CliGeo, PointsFarOutsideTheCrsAreaOfUseAreErrors) {
  CliOutput r = RunCli("geo --from wgs84 --to EPSG:32632 47 -170 0");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("outside the area of use of 'EPSG:32632' (WGS 84 / UTM zone 32N)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("6°E to 12°E, 0°N to 84°N"), std::string::npos) << r.out;  // its area
  EXPECT_NE(r.out.find("longitude -170°, latitude 47°"), std::string::npos) << r.out;
  // The same from the other side: that northing is no point of zone 32.
  r = RunCli("geo --from EPSG:32632 --to wgs84 423974.6879 14790280.5383 0");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("area of use of 'EPSG:32632'"), std::string::npos) << r.out;

  // Web Mercator at 1e10 m is no point on earth (PROJ says latitude 90).
  r = RunCli("geo --from EPSG:3857 --to wgs84 1e10 1e10 0");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("point (1e+10, 1e+10, 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("outside the domain of the map projection of 'EPSG:3857'"),
            std::string::npos)
      << r.out;
  // x = 1e9 m wraps around the world (PROJ says longitude -16.8).
  r = RunCli("geo --from EPSG:3857 --to wgs84 1e9 0 0");
  EXPECT_EQ(r.status, 1) << r.out;
  // Latitude beyond 90.
  r = RunCli("geo --from wgs84 --to utm32n 95 11 0");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("latitude 95 is beyond ±90°"), std::string::npos) << r.out;
}

TEST(CliGeo, PointsALittleOutsideAUtmZoneAreAWarning) {
  // 14E is 2 degrees east of zone 32 (6E-12E): transformed, with a warning on stderr.
  CliOutput r = RunCli("geo --from wgs84 --to EPSG:32632 47 14 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("warning: geo: point (14, 47, 0): at longitude 14°, latitude 47°, 2° "
                       "outside the area of use of 'EPSG:32632'"),
            std::string::npos)
      << r.out;
  r = RunCli("geo --from wgs84 --to EPSG:32632 47 14 0", false);
  const auto f = Fields(r.out);
  ASSERT_EQ(f.size(), 3u) << r.out;
  // Back to 47N 14E (the projection holds beyond the zone edge).
  r = RunCli("geo --from EPSG:32632 --to wgs84 " + f[0] + " " + f[1] + " 0", false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto g = Fields(r.out);
  ASSERT_EQ(g.size(), 3u) << r.out;
  EXPECT_NEAR(std::stod(g[0]), 47.0, 1e-8);
  EXPECT_NEAR(std::stod(g[1]), 14.0, 1e-8);
  // Inside the zone: no warning.
  r = RunCli("geo --from wgs84 --to EPSG:32632 47 11 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
}

TEST(CrsTransformArea, ErrorsNameThePointAndTheCrsAndTheCheckIsCheap) {
  using aerotri::geo::CrsTransform;
  const CrsTransform to_wgs84("EPSG:32632", "wgs84");
  try {
    to_wgs84.Apply({std::nan(""), 5207105.0, 600.0});
    ADD_FAILURE() << "NaN was transformed";
  } catch (const aerotri::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("point (nan, 5207105, 600) in 'EPSG:32632'"),
              std::string::npos)
        << e.what();
  }
  std::string warning;
  to_wgs84.Apply({652049.0, 5207105.0, 600.0}, &warning);
  EXPECT_EQ(warning, "");
  // A UTM -> WGS84 transform per point (the project CRS to the ENU frame) stays in
  // microseconds with the area check (two extra proj_trans calls).
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 20000;
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += to_wgs84.Apply({600000.0 + i, 5207105.0, 600.0}).x();
  const double us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
  EXPECT_GT(sum, 0);
  std::printf("UTM -> WGS84 with the area check: %.2f us per point\n", us);
  EXPECT_LT(us, 50.0);  // ~5 us measured; the per-point exactness check alone was ~150 us
}
