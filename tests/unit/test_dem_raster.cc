// core/dem raster loading against independent truth:
//  - SRTM N44W072.hgt: the samples are read here straight from the file format (1201 x 1201
//    big-endian int16, NW corner first), not through GDAL, and bilinear interpolation in
//    latitude/longitude is written here; EGM96 undulations come from geo (tested against NGA's
//    published values in test_geo).
//  - SainteHelens.dem (UTM 10 on NAD27, a CRS without an EPSG code in the file): truth maps
//    the ENU nodes through EPSG:26710 (the EPSG definition of NAD27 / UTM 10N), i.e. an
//    independent statement of the CRS, including the NAD27 datum shift.
//  - n00_e006_3arc_v2.dt1: real voids, filled with a warning.
//  - GeoTIFFs written here with GDAL, as operators' tools write them: compound CRS with a
//    vertical part PROJ cannot transform here (EGM2008 height, or an unknown vertical datum in an
//    ESRI-style WKT), 3D geographic (ellipsoidal) CRS, tilted planes clipped to half the region.
//  - the real ODM DSM of the Miaoli block (UTM 51N, 0.8 m, a nodata collar): clipped DEM.

#include <gdal.h>
#include <gdal_priv.h>
#include <gtest/gtest.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/dem/raster.h"
#include "core/geo/crs.h"
#include "core/util/error.h"
#include "core/util/log.h"
#include "tests/unit/test_project_util.h"

using namespace aerotri;
using namespace aerotri::dem;

namespace {

const std::string kDemDir = std::string(AEROTRI_SHARED_DIR) + "/data/dem/";

// The SRTM3 tile read with nothing but the file format.
struct SrtmTile {
  std::vector<int16_t> h;  // 1201 x 1201, row 0 = 45 N, col 0 = 72 W
  explicit SrtmTile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<unsigned char> raw(1201 * 1201 * 2);
    in.read(reinterpret_cast<char*>(raw.data()), raw.size());
    EXPECT_TRUE(in.good());
    h.resize(1201 * 1201);
    for (size_t k = 0; k < h.size(); ++k)
      h[k] = static_cast<int16_t>((raw[2 * k] << 8) | raw[2 * k + 1]);
  }
  double At(int row, int col) const { return h[static_cast<size_t>(row) * 1201 + col]; }
  double Bilinear(double lat, double lon) const {
    const double row = (45.0 - lat) * 1200.0, col = (lon + 72.0) * 1200.0;
    const int i = static_cast<int>(std::floor(row)), j = static_cast<int>(std::floor(col));
    const double fr = row - i, fc = col - j;
    return (1 - fr) * ((1 - fc) * At(i, j) + fc * At(i, j + 1)) +
           fr * ((1 - fc) * At(i + 1, j) + fc * At(i + 1, j + 1));
  }
};

EnuBox Box(double half) {
  return EnuBox(Eigen::Vector2d(-half, -half), Eigen::Vector2d(half, half));
}

// Collects warnings for the duration of a test.
struct WarningCapture {
  std::vector<std::string> warnings;
  WarningCapture() {
    SetLogSink([this](LogLevel level, const std::string& m) {
      if (level == LogLevel::kWarning) warnings.push_back(m);
    });
  }
  ~WarningCapture() { SetLogSink(nullptr); }
};

// Writes a one-band Float64 GeoTIFF. gt: GDAL geotransform; srs: any definition
// OGRSpatialReference::SetFromUserInput reads; options: GTiff creation options.
void WriteGeoTiff(const std::string& path, int w, int h, const double gt[6],
                  const std::string& srs_def, const std::vector<double>& values,
                  std::optional<double> nodata = std::nullopt,
                  const std::vector<const char*>& options = {}) {
  GDALAllRegister();
  std::vector<const char*> opts = options;
  opts.push_back(nullptr);
  GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(
      path.c_str(), w, h, 1, GDT_Float64, const_cast<char**>(opts.data()));
  ASSERT_NE(ds, nullptr);
  ds->SetGeoTransform(const_cast<double*>(gt));
  OGRSpatialReference srs;
  ASSERT_EQ(srs.SetFromUserInput(srs_def.c_str()), OGRERR_NONE) << srs_def;
  ds->SetSpatialRef(&srs);
  if (nodata) ds->GetRasterBand(1)->SetNoDataValue(*nodata);
  ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, w, h, const_cast<double*>(values.data()),
                                           w, h, GDT_Float64, 0, 0, nullptr),
            CE_None);
  GDALClose(ds);
}

bool AnyWarningHas(const std::vector<std::string>& warnings,
                   const std::vector<std::string>& parts) {
  for (const auto& w : warnings) {
    bool all = true;
    for (const auto& p : parts) all &= w.find(p) != std::string::npos;
    if (all) return true;
  }
  return false;
}

// Max |h(node) - truth(lat, lon)| over every node of a grid.
template <typename F>
double MaxNodeError(const DemGrid& g, const geo::LocalFrame& frame, F&& truth) {
  double worst = 0.0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const geo::Geodetic p = frame.FromEnu(g.Node(c, r));
      worst = std::max(worst, std::abs(p.h - truth(p.lat_deg, p.lon_deg)));
    }
  return worst;
}

}  // namespace

TEST(DemRaster, ParseVerticalDatum) {
  EXPECT_EQ(ParseVerticalDatum("EGM96"), VerticalDatum::kEgm96);
  EXPECT_EQ(ParseVerticalDatum(" ellipsoidal"), VerticalDatum::kEllipsoidal);
  EXPECT_FALSE(ParseVerticalDatum("navd88").has_value());
  EXPECT_STREQ(VerticalDatumName(VerticalDatum::kEgm96), "egm96");
}

TEST(DemRaster, GridBilinearIsExactForPlanes) {
  const auto plane = [](double x, double y) { return 12.5 + 0.3 * x - 0.2 * y; };
  const DemGrid g = DemGrid::FromFunction(Box(100), 7.0, plane);
  EXPECT_GE(g.extent().max().x(), 100.0);
  for (double x : {-100.0, -33.3, 0.0, 41.7, 99.9})
    for (double y : {-100.0, -2.2, 57.1, 99.0}) {
      auto h = g.HeightAt(x, y);
      ASSERT_TRUE(h.has_value());
      EXPECT_NEAR(*h, plane(x, y), 1e-9);
    }
  EXPECT_FALSE(g.HeightAt(-100.5, 0).has_value());
  EXPECT_THROW(DemGrid(0, 0, 1, 3, 3, std::vector<double>(8)), InternalError);
}

TEST(DemRaster, ReadsInfo) {
  const DemInfo srtm = ReadDemInfo(kDemDir + "N44W072.hgt");
  EXPECT_EQ(srtm.driver, "SRTMHGT");
  EXPECT_EQ(srtm.width, 1201);
  EXPECT_TRUE(srtm.geographic);
  EXPECT_NEAR(srtm.spacing_x, 1.0 / 1200, 1e-12);
  const DemInfo dted = ReadDemInfo(kDemDir + "n00_e006_3arc_v2.dt1");
  EXPECT_EQ(dted.driver, "DTED");
  EXPECT_EQ(dted.vertical_hint, "E96");
  const DemInfo usgs = ReadDemInfo(kDemDir + "SainteHelens.dem");
  EXPECT_FALSE(usgs.geographic);
  EXPECT_NEAR(usgs.spacing_x, 30.0, 1e-9);
  try {
    ReadDemInfo("/nonexistent/dem.tif");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/dem.tif"), std::string::npos);
  }
}

TEST(DemRaster, SrtmNodesLieOnTheFileSurfaceWithEgm96) {
  const std::string path = kDemDir + "N44W072.hgt";
  const SrtmTile tile(path);
  // Origin near Mount Washington, 300 m above the ellipsoid.
  const geo::LocalFrame frame({44.27, -71.30, 300.0});
  DemLoadOptions options;
  options.margin_m = 300;
  DemLoadReport report;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(3000), options, Progress::Null(), &report);
  EXPECT_EQ(report.voids_filled, 0u);
  EXPECT_EQ(report.margin_nodes_outside, 0u);
  EXPECT_LT(report.undulation_max, -20.0);  // EGM96 N is about -28 m in New Hampshire
  EXPECT_GT(report.undulation_min, -35.0);
  // Native spacing: 3" of latitude is 92.6 m, of longitude at 44.3 N 66.3 m.
  EXPECT_NEAR(g.spacing(), 66.3, 0.5);
  EXPECT_LE(g.extent().min().x(), -3300 + 1e-6);
  EXPECT_GE(g.extent().max().y(), 3300 - 1e-6);
  // Every checked node, taken back to geodetic, has the ellipsoidal height H_file + N.
  int checked = 0;
  double max_err = 0;
  for (int r = 0; r < g.rows(); r += 7) {
    for (int c = 0; c < g.cols(); c += 5) {
      const geo::Geodetic p = frame.FromEnu(g.Node(c, r));
      const double truth =
          tile.Bilinear(p.lat_deg, p.lon_deg) + geo::Egm96Undulation(p.lat_deg, p.lon_deg);
      max_err = std::max(max_err, std::abs(p.h - truth));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_LT(max_err, 0.01);  // metres
  // Mount Washington (1917 m, 44.2706 N 71.3033 W) is in the box: the peak is ~1600 m above
  // the origin, seen in ENU.
  EXPECT_NEAR(g.max_z(), 1908 - 28 - 300, 20.0);

  // The same DEM labelled ellipsoidal sits higher by -N (about 28 m).
  const DemGrid e =
      LoadDem(path, VerticalDatum::kEllipsoidal, frame, Box(3000), options, Progress::Null());
  ASSERT_EQ(e.cols(), g.cols());
  const int c0 = g.cols() / 2, r0 = g.rows() / 2;
  const geo::Geodetic p0 = frame.FromEnu(g.Node(c0, r0));
  EXPECT_NEAR(g.z(c0, r0) - e.z(c0, r0), geo::Egm96Undulation(p0.lat_deg, p0.lon_deg), 0.01);
}

TEST(DemRaster, FailsClearlyOnlyWhenTheRegionDoesNotTouchTheDem) {
  const std::string path = kDemDir + "N44W072.hgt";
  // 43.9 N is 11 km south of the tile's southern edge: a 5 km box does not touch it.
  const geo::LocalFrame far({43.9, -71.5, 0.0});
  try {
    LoadDem(path, VerticalDatum::kEgm96, far, Box(5000), {}, Progress::Null());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("does not touch the DEM"), std::string::npos) << m;
    EXPECT_NE(m.find("the DEM spans lat 44.00"), std::string::npos) << m;
  }
  // 44.02 N is 2.2 km from the southern edge: a 5 km box leaves it. The part outside continues
  // as a plane; the fraction outside is (5000 - 2220) / 10000 of the box (rows south of 44 N).
  const geo::LocalFrame frame({44.02, -71.5, 0.0});
  WarningCapture capture;
  DemLoadOptions options;
  options.margin_m = 1000;
  DemLoadReport report;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(5000), options, Progress::Null(), &report);
  const double south_m = 0.02 * 111132.0;  // 44.02 N -> 44.00 N, metres
  EXPECT_NEAR(report.roi_fraction_outside, (5000.0 - south_m) / 10000.0, 0.01);
  EXPECT_GT(report.margin_nodes_outside, 0u);
  ASSERT_TRUE(report.plane.has_value());
  EXPECT_FALSE(capture.warnings.empty());
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const geo::Geodetic p = frame.FromEnu(g.Node(c, r));
      // South of the last sample row (44 N) nodes are plane continuation, north of it DEM;
      // one sample (3") further south the surface blends from the last row into the plane.
      if (p.lat_deg < 44.0 - 1e-6) {
        ASSERT_FALSE(g.Covered(c, r)) << c << " " << r;
        if (p.lat_deg < 44.0 - 1.0 / 1200 - 1e-6) {
          EXPECT_NEAR(p.h, report.plane->At({p.lon_deg, p.lat_deg}), 1e-4);
        }
      } else if (p.lat_deg > 44.0 + 1.0 / 1200) {
        ASSERT_TRUE(g.Covered(c, r)) << c << " " << r;
      }
    }
}

TEST(DemRaster, CoverageCheckForValidation) {
  const std::string path = kDemDir + "N44W072.hgt";
  const geo::LocalFrame frame({44.5, -71.5, 0.0});
  // 1 deg of latitude is 111 km: points 50 km out are inside, 60 km north are outside.
  const std::vector<Eigen::Vector3d> pts = {
      {0, 0, 0}, {30000, 50000, 200}, {0, 60000, 0}, {-45000, -20000, 0}};
  const DemCoverage cov = CheckDemCoverage(path, frame, pts, VerticalDatum::kEgm96);
  ASSERT_EQ(cov.outside.size(), 2u);
  EXPECT_EQ(cov.outside[0], 2u);  // 45.04 N
  EXPECT_EQ(cov.outside[1], 3u);  // 72.06 W
  EXPECT_FALSE(cov.covered());
  EXPECT_TRUE(cov.in_void.empty());
}

TEST(DemRaster, DtedVoidsAreFilledWithAWarning) {
  const std::string path = kDemDir + "n00_e006_3arc_v2.dt1";
  const geo::LocalFrame frame({0.28, 6.55, 0.0});
  WarningCapture capture;
  DemLoadReport report;
  DemLoadOptions options;
  options.margin_m = 0;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(4000), options, Progress::Null(), &report);
  EXPECT_GT(report.voids_filled, 50u);
  EXPECT_LT(report.void_fraction, 0.5);  // voids cluster here (0.28 % of the tile)
  bool named = false;
  for (const auto& w : capture.warnings)
    named |= w.find(std::to_string(report.voids_filled) + " void samples") != std::string::npos;
  EXPECT_TRUE(named);
  // Filled heights are plausible terrain of the island (-7..1979 m in the file, N ~ +8 m).
  for (double v : g.values()) {
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_GT(v, -50.0);
    EXPECT_LT(v, 2100.0);
  }
  // The voids check in the coverage function sees them as well.
  std::vector<Eigen::Vector3d> pts;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) pts.emplace_back(i * 150.0, j * 150.0, 0.0);
  const DemCoverage cov = CheckDemCoverage(path, frame, pts, VerticalDatum::kEgm96);
  EXPECT_TRUE(cov.covered());
  EXPECT_FALSE(cov.in_void.empty());
  // Labelled ellipsoidal although the file says E96: a warning, not an error.
  WarningCapture capture2;
  LoadDem(path, VerticalDatum::kEllipsoidal, frame, Box(200), options, Progress::Null());
  bool warned = false;
  for (const auto& w : capture2.warnings) warned |= w.find("E96") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(DemRaster, UsgsDemInUtmNad27) {
  const std::string path = kDemDir + "SainteHelens.dem";
  // Mount St. Helens crater, 1000 m above the ellipsoid.
  const geo::LocalFrame frame({46.20, -122.19, 1000.0});
  DemLoadOptions options;
  options.margin_m = 0;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEllipsoidal, frame, Box(2500), options, Progress::Null());
  EXPECT_NEAR(g.spacing(), 30.0, 1e-9);
  EXPECT_GT(g.max_z(), 2400 - 1000);  // the crater rim (2543 m max in the file)
  // Truth: the ENU nodes mapped through EPSG:26710 (the EPSG definition of NAD27 / UTM 10N;
  // the file carries an unnamed WKT) and a bilinear lookup written here on the raw samples
  // (GDAL only reads the values).
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  double gt[6];
  ASSERT_EQ(GDALGetGeoTransform(ds, gt), CE_None);
  const int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
  std::vector<double> raw(static_cast<size_t>(w) * h);
  ASSERT_EQ(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, raw.data(), w, h,
                         GDT_Float64, 0, 0),
            CE_None);
  GDALClose(ds);
  geo::CrsTransform to_utm(geo::kWgs84, "EPSG:26710");
  double max_err = 0;
  int checked = 0;
  for (int r = 0; r < g.rows(); r += 9) {
    for (int c = 0; c < g.cols(); c += 11) {
      const geo::Geodetic p = frame.FromEnu(g.Node(c, r));
      const Eigen::Vector3d utm = to_utm.Apply({p.lon_deg, p.lat_deg, 0});
      const double u = (utm.x() - gt[0]) / gt[1] - 0.5, v = (utm.y() - gt[3]) / gt[5] - 0.5;
      const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
      ASSERT_TRUE(i >= 0 && j >= 0 && i + 1 < w && j + 1 < h);
      const double fu = u - i, fv = v - j;
      auto at = [&](int a, int b) { return raw[static_cast<size_t>(b) * w + a]; };
      const double truth = (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i + 1, j)) +
                           fv * ((1 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
      max_err = std::max(max_err, std::abs(p.h - truth));
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(max_err, 0.01);
  // NAD27 -> WGS84 moves points by ~100 m here, so a loader that ignored the datum would be
  // off by far more than the tolerance above on this steep volcano.
  geo::CrsTransform nad27_geo("EPSG:26710", "EPSG:4267");
  const Eigen::Vector3d ll27 = nad27_geo.Apply(to_utm.Apply({-122.19, 46.20, 0}));
  const double shift_m = std::hypot((ll27.x() + 122.19) * 111320 * std::cos(46.2 * M_PI / 180),
                                    (ll27.y() - 46.20) * 111320);
  EXPECT_GT(shift_m, 50.0);
  EXPECT_LT(shift_m, 150.0);
}

// (a) A DEM in "WGS 84 / UTM zone 51N + EGM2008 height" (EPSG:32651+3855), constant orthometric
// height H. Without the EGM2008 grid PROJ has only a ballpark vertical transformation: with the
// operator's statement egm96 the horizontal CRS is used with EGM96 (h = H + N_egm96, logged);
// without a statement the error names the vertical CRS and the fix.
TEST(DemRasterVertical, CompoundWithUntransformableVerticalUsesTheStatement) {
  test::TempDir tmp;
  const std::string path = (tmp.path() / "dem_egm2008.tif").string();
  const double H = 100.0;
  const double gt[6] = {292000.0, 10.0, 0.0, 2732000.0, 0.0, -10.0};
  WriteGeoTiff(path, 200, 200, gt, "EPSG:32651+3855", std::vector<double>(200 * 200, H));
  EXPECT_NE(ReadDemInfo(path).vertical_crs.find("EGM2008"), std::string::npos);
  geo::CrsTransform to_utm(geo::kWgs84, "EPSG:32651");
  const Eigen::Vector3d c = to_utm.ApplyInverse({293000.0, 2731000.0, 0.0});
  const geo::LocalFrame frame({c.y(), c.x(), 50.0});
  // Is the EGM2008 grid installed on this machine? (It is not on the reference machine.)
  bool egm2008_exact = true;
  try {
    geo::CrsTransform(geo::kWgs84, "EPSG:32651+3855").Apply({c.x(), c.y(), 0.0});
  } catch (const InputError&) {
    egm2008_exact = false;
  }
  DemLoadOptions options;
  options.margin_m = 0;
  WarningCapture capture;
  DemLoadReport report;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(500), options, Progress::Null(), &report);
  if (egm2008_exact) {
    geo::CrsTransform to_file(geo::kWgs84, "EPSG:32651+3855");
    EXPECT_LT(MaxNodeError(g, frame,
                           [&](double lat, double lon) {
                             return H + (0.0 - to_file.Apply({lon, lat, 0.0}).z());
                           }),
              0.01);
    return;
  }
  EXPECT_TRUE(AnyWarningHas(capture.warnings, {path, "EGM2008 height", "egm96"}));
  EXPECT_NE(report.vertical_used.find("egm96"), std::string::npos) << report.vertical_used;
  EXPECT_LT(
      MaxNodeError(g, frame,
                   [&](double lat, double lon) { return H + geo::Egm96Undulation(lat, lon); }),
      0.01);
  EXPECT_NEAR(report.undulation_min, geo::Egm96Undulation(c.y(), c.x()), 0.5);  // ~ +19 m
  try {
    LoadDem(path, std::nullopt, frame, Box(500), options, Progress::Null());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("EGM2008 height"), std::string::npos) << m;
    EXPECT_NE(m.find("--dem-vertical egm96|ellipsoidal or dem.vertical in project.json"),
              std::string::npos)
        << m;
  }
  // The coverage check follows the same rule.
  const std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {5000, 0, 0}};
  EXPECT_EQ(CheckDemCoverage(path, frame, pts, VerticalDatum::kEgm96).outside,
            std::vector<size_t>{1});
  EXPECT_THROW(CheckDemCoverage(path, frame, pts, std::nullopt), InputError);
}

// (b) ESRI-style GeoTIFF (the WKT in the citation, as ArcGIS writes it) in "Lo25 WGS84 + EGM2008
// height": a transverse Mercator on WGS84 at 25 E and a vertical datum PROJ does not know.
TEST(DemRasterVertical, UnknownVerticalDatumInWktIsOverriddenByTheStatement) {
  test::TempDir tmp;
  const std::string path = (tmp.path() / "lo25.tif").string();
  const std::string wkt =
      R"(COMPD_CS["Lo25 WGS84 + EGM2008 height",PROJCS["Lo25 WGS84",GEOGCS["WGS 84",)"
      R"(DATUM["WGS_1984",SPHEROID["WGS 84",6378137,298.257223563]],PRIMEM["Greenwich",0],)"
      R"(UNIT["degree",0.0174532925199433]],PROJECTION["Transverse_Mercator"],)"
      R"(PARAMETER["latitude_of_origin",0],PARAMETER["central_meridian",25],)"
      R"(PARAMETER["scale_factor",1],PARAMETER["false_easting",0],PARAMETER["false_northing",0],)"
      R"(UNIT["metre",1]],VERT_CS["EGM2008 height",VERT_DATUM["EGM2008 geoid",2005],UNIT["metre",1]]])";
  // Terrain H = 1400 + 0.01 x - 0.02 y (x, y: Lo25 metres from the raster's NW corner) near
  // 26.2 S 25.4 E (about 40 km east of the central meridian).
  const int w = 150, h = 150;
  const double x0 = 40000.0, y0 = -2898000.0, step = 10.0;
  const double gt[6] = {x0, step, 0.0, y0, 0.0, -step};
  auto terrain = [&](double x, double y) { return 1400.0 + 0.01 * (x - x0) - 0.02 * (y - y0); };
  std::vector<double> v(w * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      v[r * w + c] = terrain(x0 + (c + 0.5) * step, y0 - (r + 0.5) * step);
  WriteGeoTiff(path, w, h, gt, wkt, v, std::nullopt, {"GEOTIFF_KEYS_FLAVOR=ESRI_PE"});
  const DemInfo info = ReadDemInfo(path);
  ASSERT_NE(info.vertical_crs.find("EGM2008"), std::string::npos) << info.vertical_crs;
  // Truth: the same TM written as a PROJ string, independently of the file.
  geo::CrsTransform to_lo25(geo::kWgs84,
                            "+proj=tmerc +lat_0=0 +lon_0=25 +k=1 +x_0=0 +y_0=0 +datum=WGS84 "
                            "+units=m +no_defs +type=crs");
  const Eigen::Vector3d c = to_lo25.ApplyInverse({x0 + 750.0, y0 - 750.0, 0.0});
  const geo::LocalFrame frame({c.y(), c.x(), 1400.0});
  DemLoadOptions options;
  options.margin_m = 0;
  WarningCapture capture;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(600), options, Progress::Null());
  EXPECT_TRUE(AnyWarningHas(capture.warnings, {"EGM2008 height", "egm96", "Lo25"}));
  EXPECT_LT(MaxNodeError(g, frame,
                         [&](double lat, double lon) {
                           const Eigen::Vector3d p = to_lo25.Apply({lon, lat, 0.0});
                           return terrain(p.x(), p.y()) + geo::Egm96Undulation(lat, lon);
                         }),
            0.01);
  EXPECT_THROW(LoadDem(path, std::nullopt, frame, Box(600), options, Progress::Null()), InputError);
}

// (c) A 3D geographic CRS (EPSG:4979: heights are ellipsoidal) labelled egm96 by the operator:
// the file's vertical CRS is exact, so it wins (h = the file's value), with a warning.
TEST(DemRasterVertical, ExactFileVerticalWinsOverAContradictingStatement) {
  test::TempDir tmp;
  const std::string path = (tmp.path() / "dem4979.tif").string();
  const double gt[6] = {120.90, 0.0005, 0.0, 24.72, 0.0, -0.0005};
  const double H = 75.0;
  WriteGeoTiff(path, 160, 160, gt, "EPSG:4979", std::vector<double>(160 * 160, H));
  EXPECT_EQ(ReadDemInfo(path).vertical_crs.rfind("ellipsoidal height", 0), 0u);
  const geo::LocalFrame frame({24.68, 120.94, 0.0});
  DemLoadOptions options;
  options.margin_m = 0;
  WarningCapture capture;
  DemLoadReport report;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEgm96, frame, Box(1500), options, Progress::Null(), &report);
  EXPECT_TRUE(AnyWarningHas(capture.warnings, {path, "ellipsoidal height", "egm96"}));
  EXPECT_LT(MaxNodeError(g, frame, [&](double, double) { return H; }), 1e-4);
  // N is ~ +20 m here: heights read as egm96 would be that far off.
  EXPECT_GT(geo::Egm96Undulation(24.68, 120.94), 15.0);
  // Not stated: the file's vertical CRS is used as it is.
  const DemGrid g2 = LoadDem(path, std::nullopt, frame, Box(1500), options, Progress::Null());
  EXPECT_LT(MaxNodeError(g2, frame, [&](double, double) { return H; }), 1e-4);
}

// (d) A compound CRS whose vertical part PROJ transforms exactly here (EGM96 height, EPSG:5773):
// no statement is needed.
TEST(DemRasterVertical, ExactCompoundNeedsNoStatement) {
  test::TempDir tmp;
  const std::string path = (tmp.path() / "dem5773.tif").string();
  const double gt[6] = {292000.0, 10.0, 0.0, 2732000.0, 0.0, -10.0};
  const double H = 60.0;
  WriteGeoTiff(path, 200, 200, gt, "EPSG:32651+5773", std::vector<double>(200 * 200, H));
  geo::CrsTransform to_utm(geo::kWgs84, "EPSG:32651");
  const Eigen::Vector3d c = to_utm.ApplyInverse({293000.0, 2731000.0, 0.0});
  const geo::LocalFrame frame({c.y(), c.x(), 50.0});
  DemLoadOptions options;
  options.margin_m = 0;
  DemLoadReport report;
  const DemGrid g =
      LoadDem(path, std::nullopt, frame, Box(500), options, Progress::Null(), &report);
  EXPECT_NE(report.vertical_used.find("the file's vertical CRS"), std::string::npos);
  EXPECT_LT(
      MaxNodeError(g, frame,
                   [&](double lat, double lon) { return H + geo::Egm96Undulation(lat, lon); }),
      0.01);
  // A horizontal-only CRS and no statement: the error says what to do.
  const std::string path2 = (tmp.path() / "dem2d.tif").string();
  WriteGeoTiff(path2, 200, 200, gt, "EPSG:32651", std::vector<double>(200 * 200, H));
  try {
    LoadDem(path2, std::nullopt, frame, Box(500), options, Progress::Null());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state the vertical datum"), std::string::npos)
        << e.what();
  }
}

// A DEM of the tilted plane h = a + b E + c N (UTM 33N, ellipsoidal) that covers only the west
// half of the region: the grid continues exactly as that plane in the east half.
TEST(DemRasterClipped, TiltedPlaneContinuesExactlyAsThePlane) {
  test::TempDir tmp;
  const std::string path = (tmp.path() / "plane.tif").string();
  const double E0 = 600000.0, N0 = 5340000.0;
  auto plane = [&](double e, double n) { return 300.0 + 0.05 * (e - E0) - 0.03 * (n - N0); };
  // Raster: E 599000..600000, N 5339000..5341000, 5 m pixels; region: 2 km box at (E0, N0).
  const int w = 200, h = 400;
  const double gt[6] = {E0 - 1000.0, 5.0, 0.0, N0 + 1000.0, 0.0, -5.0};
  std::vector<double> v(w * h);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      v[r * w + c] = plane(gt[0] + (c + 0.5) * 5.0, gt[3] - (r + 0.5) * 5.0);
  WriteGeoTiff(path, w, h, gt, "EPSG:32633", v);
  geo::CrsTransform to_utm(geo::kWgs84, "EPSG:32633");
  const Eigen::Vector3d o = to_utm.ApplyInverse({E0, N0, 0.0});
  const geo::LocalFrame frame({o.y(), o.x(), 300.0});
  DemLoadOptions options;
  options.margin_m = 100;
  DemLoadReport report;
  WarningCapture capture;
  const DemGrid g = LoadDem(path, VerticalDatum::kEllipsoidal, frame, Box(900), options,
                            Progress::Null(), &report);
  const double err = MaxNodeError(g, frame, [&](double lat, double lon) {
    const Eigen::Vector3d p = to_utm.Apply({lon, lat, 0.0});
    return plane(p.x(), p.y());
  });
  EXPECT_LT(err, 1e-6) << "spacing " << g.spacing();
  // The east half is plane continuation: the covered part ends at the last pixel centre,
  // E0 - 2.5 m (the grid's north is ~0.7 deg off UTM north here: a small tilt of the edge).
  EXPECT_NEAR(report.roi_fraction_outside, (900.0 + 2.5) / 1800.0, 0.01);
  ASSERT_TRUE(report.plane.has_value());
  EXPECT_NEAR(report.plane->gradient.x(), 0.05, 1e-9);
  EXPECT_NEAR(report.plane->gradient.y(), -0.03, 1e-9);
  EXPECT_NEAR(report.plane->slope, std::hypot(0.05, 0.03), 1e-9);
  EXPECT_LT(report.plane->rms_m, 1e-9);
  EXPECT_TRUE(AnyWarningHas(capture.warnings, {path, "plane"}));
  // Covered() agrees with the geometry away from the edge.
  EXPECT_TRUE(g.CoveredAt(-500, 0));
  EXPECT_FALSE(g.CoveredAt(500, 0));
  EXPECT_FALSE(g.CoveredAt(5000, 0));  // outside the grid
  const std::vector<Eigen::Vector2d> east = {{100, -800}, {800, -800}, {800, 800}, {100, 800}};
  const std::vector<Eigen::Vector2d> mid = {{-400, -400}, {400, -400}, {400, 400}, {-400, 400}};
  EXPECT_DOUBLE_EQ(g.FractionUncovered(east), 1.0);
  EXPECT_NEAR(g.FractionUncovered(mid), (400.0 + 2.5) / 800.0, 0.02);
  // A region that does not touch the raster at all is an error naming both extents.
  const Eigen::Vector3d far = to_utm.ApplyInverse({E0 + 5000.0, N0, 0.0});
  try {
    LoadDem(path, VerticalDatum::kEllipsoidal, geo::LocalFrame({far.y(), far.x(), 0.0}), Box(900),
            options, Progress::Null());
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("does not touch the DEM"), std::string::npos) << m;
    EXPECT_NE(m.find("the DEM spans lat"), std::string::npos) << m;
  }
}

// The real ODM DSM of the Miaoli block (UTM 51N, 0.8 m, 488 x 445 samples, a NaN collar around
// the reconstructed area: 90.2 % valid) loaded over a region twice its extent. Inside, the grid
// is the DSM (bilinear between its samples); outside, the reported plane; the fraction outside is
// the region's area minus the DSM's valid area.
TEST(DemRasterClipped, RealOdmDsmOverARegionTwiceItsExtent) {
  const std::string path =
      std::string(AEROTRI_SHARED_DIR) + "/data/real/uav_oblique_miaoli/dsm.tif";
  GDALAllRegister();
  GDALDatasetH ds = GDALOpen(path.c_str(), GA_ReadOnly);
  ASSERT_NE(ds, nullptr);
  double gt[6];
  ASSERT_EQ(GDALGetGeoTransform(ds, gt), CE_None);
  const int w = GDALGetRasterXSize(ds), h = GDALGetRasterYSize(ds);
  std::vector<double> raw(static_cast<size_t>(w) * h);
  ASSERT_EQ(GDALRasterIO(GDALGetRasterBand(ds, 1), GF_Read, 0, 0, w, h, raw.data(), w, h,
                         GDT_Float64, 0, 0),
            CE_None);
  GDALClose(ds);
  const size_t valid =
      std::count_if(raw.begin(), raw.end(), [](double v) { return std::isfinite(v); });
  EXPECT_NEAR(static_cast<double>(valid) / raw.size(), 0.9018, 0.001);  // the file's statistics

  geo::CrsTransform to_utm(geo::kWgs84, "EPSG:32651");
  const double ec = gt[0] + 0.5 * w * gt[1], nc = gt[3] + 0.5 * h * gt[5];
  const Eigen::Vector3d o = to_utm.ApplyInverse({ec, nc, 0.0});
  const geo::LocalFrame frame({o.y(), o.x(), 80.0});
  const double half_x = w * gt[1], half_y = h * -gt[5];  // region: twice the extent
  const EnuBox roi(Eigen::Vector2d(-half_x, -half_y), Eigen::Vector2d(half_x, half_y));
  DemLoadOptions options;
  options.margin_m = 0;
  DemLoadReport report;
  WarningCapture capture;
  const DemGrid g =
      LoadDem(path, VerticalDatum::kEllipsoidal, frame, roi, options, Progress::Null(), &report);
  ASSERT_TRUE(report.plane.has_value());
  const DemPlane& plane = *report.plane;
  std::printf(
      "fraction outside %.4f, plane %.2f m, slope %.2f %% to %.0f deg, rms %.2f m, %zu samples, "
      "holes %zu, exterior %zu\n",
      report.roi_fraction_outside, plane.height, 100 * plane.slope, plane.aspect_deg, plane.rms_m,
      plane.samples, report.voids_filled, report.exterior_voids);
  // Fraction: the valid DSM area (and its few enclosed holes) in the region, ~0.64 m2 a sample.
  const double area_in = (valid + report.voids_filled) * gt[1] * -gt[5];
  EXPECT_NEAR(report.roi_fraction_outside, 1.0 - area_in / roi.volume(), 0.005);
  EXPECT_GT(plane.height, 57.0);
  EXPECT_LT(plane.height, 113.0);
  int inside = 0, outside = 0;
  double err_in = 0, err_out = 0;
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const geo::Geodetic p = frame.FromEnu(g.Node(c, r));
      const Eigen::Vector3d utm = to_utm.Apply({p.lon_deg, p.lat_deg, 0.0});
      const double u = (utm.x() - gt[0]) / gt[1] - 0.5, v = (utm.y() - gt[3]) / gt[5] - 0.5;
      const int i = static_cast<int>(std::floor(u)), j = static_cast<int>(std::floor(v));
      const bool in_raster = i >= 0 && j >= 0 && i + 1 < w && j + 1 < h;
      auto at = [&](int a, int b) { return raw[static_cast<size_t>(b) * w + a]; };
      if (in_raster && std::isfinite(at(i, j)) && std::isfinite(at(i + 1, j)) &&
          std::isfinite(at(i, j + 1)) && std::isfinite(at(i + 1, j + 1))) {
        // Real DSM: the node is on the file's surface.
        // (A node within 1e-3 px of the raster's edge may be either: its z moves it by ~1e-5 px.)
        if (u > 1e-3 && v > 1e-3 && u < w - 1 - 1e-3 && v < h - 1 - 1e-3) {
          EXPECT_TRUE(g.Covered(c, r)) << c << " " << r;
        }
        const double fu = u - i, fv = v - j;
        const double truth = (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i + 1, j)) +
                             fv * ((1 - fu) * at(i, j + 1) + fu * at(i + 1, j + 1));
        err_in = std::max(err_in, std::abs(p.h - truth));
        ++inside;
      } else if (!in_raster && (u < -1 || v < -1 || u > w || v > h)) {
        // Beyond the raster: the plane.
        EXPECT_FALSE(g.Covered(c, r));
        err_out = std::max(err_out, std::abs(p.h - plane.At({utm.x(), utm.y()})));
        ++outside;
      }
    }
  EXPECT_GT(inside, 0.2 * g.cols() * g.rows());
  EXPECT_GT(outside, 0.7 * g.cols() * g.rows());
  EXPECT_LT(err_in, 1e-3);
  EXPECT_LT(err_out, 1e-3);
  EXPECT_TRUE(AnyWarningHas(capture.warnings, {path, "plane"}));
}
