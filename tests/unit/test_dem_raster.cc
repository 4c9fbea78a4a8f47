// core/dem raster loading against independent truth:
//  - SRTM N44W072.hgt: the samples are read here straight from the file format (1201 x 1201
//    big-endian int16, NW corner first), not through GDAL, and bilinear interpolation in
//    latitude/longitude is written here; EGM96 undulations come from geo (tested against NGA's
//    published values in test_geo).
//  - SainteHelens.dem (UTM 10 on NAD27, a CRS without an EPSG code in the file): truth maps
//    the ENU nodes through EPSG:26710 (the EPSG definition of NAD27 / UTM 10N), i.e. an
//    independent statement of the CRS, including the NAD27 datum shift.
//  - n00_e006_3arc_v2.dt1: real voids, filled with a warning.

#include <gdal.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/dem/raster.h"
#include "core/geo/crs.h"
#include "core/util/error.h"
#include "core/util/log.h"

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
      // South of the last sample row (44 N) nodes are plane continuation, north of it DEM.
      if (p.lat_deg < 44.0 - 1e-6) {
        ASSERT_FALSE(g.Covered(c, r)) << c << " " << r;
        EXPECT_NEAR(p.h, report.plane->At({p.lon_deg, p.lat_deg}), 1e-4);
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
