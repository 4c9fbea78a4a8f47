// core/geo against independent truth: closed-form WGS84 values, a meridian-arc series written
// here from the textbook formula, GeographicLib's GeoConvert documentation example, and NGA's
// published EGM96 test values.

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/LU>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/geo/crs.h"
#include "core/geo/geodesy.h"
#include "core/geo/georeference.h"
#include "core/util/error.h"

using namespace aerotri;
using namespace aerotri::geo;

namespace {
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kB = kA * (1 - kF);  // 6356752.314245179

// Meridian arc length from the equator (Helmert's series in n, e.g. Deakin & Hunter).
double MeridianArc(double lat_deg) {
  const double n = kF / (2 - kF), phi = lat_deg * M_PI / 180.0;
  const double n2 = n * n, n3 = n2 * n, n4 = n3 * n;
  const double A = kA / (1 + n) * (1 + n2 / 4 + n4 / 64);
  return A * (phi - (3 * n / 2 - 9 * n3 / 16) * std::sin(2 * phi) +
              (15 * n2 / 16 - 15 * n4 / 32) * std::sin(4 * phi) -
              (35 * n3 / 48) * std::sin(6 * phi) + (315 * n4 / 512) * std::sin(8 * phi));
}
}  // namespace

TEST(Geodesy, EcefClosedForm) {
  const Eigen::Vector3d eq = GeodeticToEcef({0, 0, 0});
  EXPECT_NEAR(eq.x(), kA, 1e-6);
  EXPECT_NEAR(eq.y(), 0, 1e-6);
  const Eigen::Vector3d pole = GeodeticToEcef({90, 0, 100});
  EXPECT_NEAR(pole.z(), kB + 100, 1e-6);
  // At 45 deg: N = a / sqrt(1 - e2 sin^2), X = (N + h) cos^2 (lon = 0), Z = (N(1-e2) + h) sin.
  const double e2 = kF * (2 - kF), s = std::sqrt(0.5);
  const double N = kA / std::sqrt(1 - e2 * 0.5);
  const Eigen::Vector3d p = GeodeticToEcef({45, 90, 1000});
  EXPECT_NEAR(p.x(), 0, 1e-6);
  EXPECT_NEAR(p.y(), (N + 1000) * s, 1e-6);
  EXPECT_NEAR(p.z(), (N * (1 - e2) + 1000) * s, 1e-6);
}

TEST(Geodesy, EcefRoundTrip) {
  for (double lat : {-89.0, -45.5, 0.0, 12.3, 48.2082, 89.9})
    for (double lon : {-179.0, -71.5, 0.0, 16.3738})
      for (double h : {-100.0, 0.0, 8848.0}) {
        const Geodetic g = EcefToGeodetic(GeodeticToEcef({lat, lon, h}));
        EXPECT_NEAR(g.lat_deg, lat, 1e-11);
        EXPECT_NEAR(g.lon_deg, lon, 1e-11);
        EXPECT_NEAR(g.h, h, 1e-6);
      }
}

TEST(Geodesy, EnuRoundTripAndAxes) {
  const LocalFrame frame({44.27, -71.30, 1200});
  // 1 km north of the origin along the meridian: ENU y ~ 1000, x ~ 0, z slightly negative
  // (Earth curvature: d^2 / 2R ~ 7.9 cm).
  const double dlat = 1000.0 / 6367000.0 * 180.0 / M_PI;
  const Eigen::Vector3d north = frame.ToEnu({44.27 + dlat, -71.30, 1200});
  EXPECT_NEAR(north.x(), 0.0, 1e-6);
  EXPECT_NEAR(north.y(), 1000.0, 5.0);
  EXPECT_NEAR(north.z(), -0.0785, 0.01);
  for (const Eigen::Vector3d& enu :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(12345.6, -2345.1, 800),
        Eigen::Vector3d(-5e4, 3e4, -200)}) {
    EXPECT_LT((frame.ToEnu(frame.FromEnu(enu)) - enu).norm(), 1e-7);
  }
  EXPECT_LT((frame.R_frame_from_local_enu(frame.origin()) - Eigen::Matrix3d::Identity()).norm(),
            1e-15);
}

// Carrying coordinates between two ENU frames 20 km apart: the same geodetic points, a proper
// rotation whose angle is the angle between the two verticals (~0.18 deg for 20 km).
TEST(Geodesy, FrameToFrameTransformKeepsGeodeticPoints) {
  const LocalFrame a({44.27, -71.30, 300}), b({44.40, -71.12, 0});
  const LocalFrame::Transform a_from_b = a.FromFrame(b);
  for (const Geodetic& g : {Geodetic{44.30, -71.20, 1500}, Geodetic{44.45, -71.05, 200},
                            Geodetic{44.27, -71.30, 300}}) {
    EXPECT_LT((a_from_b.Apply(b.ToEnu(g)) - a.ToEnu(g)).norm(), 1e-6);
  }
  EXPECT_LT((a_from_b.R * a_from_b.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(a_from_b.R.determinant(), 1.0, 1e-14);
  const Eigen::Vector3d up_b_in_a = a_from_b.R * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d up_b = b.R_frame_from_local_enu(b.origin()) * Eigen::Vector3d::UnitZ();
  EXPECT_LT((up_b_in_a - a.R_frame_from_local_enu(b.origin()) * up_b).norm(), 1e-12);
  const double dist_m = (a.ToEnu(b.origin())).head<2>().norm();
  EXPECT_NEAR(std::acos(up_b_in_a.z()), dist_m / 6.37e6, 0.01 * dist_m / 6.37e6);
}

TEST(Geodesy, UtmZones) {
  EXPECT_EQ(UtmZone(48.2082, 16.3738), 33);
  EXPECT_EQ(UtmZone(44.5, -71.5), 19);
  EXPECT_EQ(UtmZone(60.0, 5.0), 32);   // Norway exception
  EXPECT_EQ(UtmZone(78.0, 10.0), 33);  // Svalbard exception
  EXPECT_EQ(UtmEpsgFor(-33.9, 18.4), "EPSG:32734");
  EXPECT_THROW(UtmZone(85.0, 0.0), InputError);
}

TEST(Geodesy, UtmAgainstMeridianArcAndGeoConvertExample) {
  // On the central meridian: E = 500000, N = k0 * M(lat).
  for (double lat : {0.0, 10.0, 45.0, 70.0}) {
    const UtmResult r = ToUtm(lat, 15.0);
    EXPECT_EQ(r.zone, 33);
    EXPECT_NEAR(r.easting, 500000.0, 1e-6);
    EXPECT_NEAR(r.northing, 0.9996 * MeridianArc(lat), 1e-3) << lat;
    EXPECT_NEAR(r.convergence_deg, 0.0, 1e-12);
  }
  // GeographicLib's GeoConvert manual: 33.3 44.4 -> 38n 444140.54 3684706.36.
  const UtmResult r = ToUtm(33.3, 44.4);
  EXPECT_EQ(r.zone, 38);
  EXPECT_NEAR(r.easting, 444140.54, 0.01);
  EXPECT_NEAR(r.northing, 3684706.36, 0.01);
}

TEST(Crs, ProjMatchesGeographicLibToOneMillimetre) {
  // Vienna (acceptance point), UTM 33N and ECEF, PROJ vs GeographicLib.
  CrsTransform to_utm(kWgs84, "EPSG:32633");
  const Eigen::Vector3d utm = to_utm.Apply({16.3738, 48.2082, 200});
  const UtmResult ref = ToUtm(48.2082, 16.3738);
  EXPECT_NEAR(utm.x(), ref.easting, 1e-3);
  EXPECT_NEAR(utm.y(), ref.northing, 1e-3);
  EXPECT_NEAR(utm.z(), 200.0, 1e-9);
  CrsTransform to_ecef("wgs84", "ecef");
  for (const Geodetic g :
       {Geodetic{48.2082, 16.3738, 200}, Geodetic{-33.9, 18.4, 20}, Geodetic{44.3, -71.3, 1900}}) {
    const Eigen::Vector3d e = to_ecef.Apply({g.lon_deg, g.lat_deg, g.h});
    EXPECT_LT((e - GeodeticToEcef(g)).norm(), 1e-3);
    const Eigen::Vector3d back = to_ecef.ApplyInverse(e);
    EXPECT_NEAR(back.y(), g.lat_deg, 1e-10);
  }
}

TEST(Crs, Egm96MatchesNgaTestValues) {
  // NGA's EGM96 test values (outintpt.dat of the INTPT program), metres. NGA evaluates them with
  // spline interpolation of the 15' grid; PROJ interpolates the same grid (egm96_15.gtx)
  // bilinearly, which differs by up to ~6 cm in rough geoid areas.
  struct Case {
    double lat, lon, N;
  };
  const Case cases[] = {
      {38.6281550, 269.7791550 - 360, -31.628}, {-14.6212170, 305.0211140 - 360, -2.969},
      {46.8743190, 102.4487290, -43.575},       {-23.6174460, 133.8747120, 15.871},
      {38.6254730, 359.9995000 - 360, 50.066},  {-0.4667440, 0.0023000, 17.329}};
  for (const auto& c : cases)
    EXPECT_NEAR(Egm96Undulation(c.lat, c.lon), c.N, 0.06) << c.lat << " " << c.lon;
  // On a grid node both interpolations return the node: N(0, 0) = 17.16 m (NGA).
  EXPECT_NEAR(Egm96Undulation(0.0, 0.0), 17.16, 0.01);
  // Through a compound CRS: orthometric = ellipsoidal - N, to 1 cm.
  CrsTransform to_egm96("wgs84", "egm96");
  const Eigen::Vector3d r = to_egm96.Apply({0.0023, -0.4667440, 100.0});
  EXPECT_NEAR(r.z(), 100.0 - Egm96Undulation(-0.4667440, 0.0023), 0.01);
  // A projected compound CRS with EGM96 heights applies the same undulation.
  CrsTransform utm_egm96("wgs84", "EPSG:32633+5773");
  EXPECT_NEAR(utm_egm96.Apply({16.3738, 48.2082, 200.0}).z(),
              200.0 - Egm96Undulation(48.2082, 16.3738), 0.01);
}

TEST(Crs, Shorthands) {
  EXPECT_EQ(ExpandCrsShorthand("WGS84"), "EPSG:4979");
  EXPECT_EQ(ExpandCrsShorthand("utm33n"), "EPSG:32633");
  EXPECT_EQ(ExpandCrsShorthand("utm19s"), "EPSG:32719");
  EXPECT_EQ(NormalizeCrs(" egm96 "), "EPSG:4326+5773");
  EXPECT_EQ(NormalizeCrs("ecef"), "EPSG:4978");
  EXPECT_TRUE(IsBareUtmShorthand(" utm "));
  EXPECT_EQ(DescribeCrs("EPSG:32633").kind, CrsKind::kProjected);
  EXPECT_EQ(DescribeCrs("wgs84").kind, CrsKind::kGeographic);
  EXPECT_EQ(DescribeCrs("ecef").kind, CrsKind::kGeocentric);
  EXPECT_EQ(DescribeCrs("EPSG:32633+5773").kind, CrsKind::kProjected);
}

TEST(Crs, UnknownCrsIsNamed) {
  try {
    CrsTransform t("EPSG:999999", "wgs84");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("EPSG:999999"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------ CRS as operators write them

namespace {

// The .prj content of a block in a custom Transverse Mercator (central meridian 25 E, k = 1,
// no false easting), as GDAL writes a PROJ-string .prj: no "+type=crs".
const char* kTmercProj =
    "+proj=tmerc +lat_0=0 +lon_0=25 +k=1 +x_0=0 +y_0=0 +datum=WGS84 +units=m +no_defs";

// UTM zone 51N as ArcGIS writes it in a .prj (ESRI WKT1, one line).
const char* kEsriUtm51 =
    "PROJCS[\"WGS_1984_UTM_Zone_51N\",GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\","
    "SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],"
    "UNIT[\"Degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],"
    "PARAMETER[\"False_Easting\",500000.0],PARAMETER[\"False_Northing\",0.0],"
    "PARAMETER[\"Central_Meridian\",123.0],PARAMETER[\"Scale_Factor\",0.9996],"
    "PARAMETER[\"Latitude_Of_Origin\",0.0],UNIT[\"Meter\",1.0]]";

// The same CRS in WKT2 (ISO 19162:2019), as QGIS and gdalsrsinfo -o wkt2 write it.
const char* kWkt2Utm51 = R"(PROJCRS["WGS 84 / UTM zone 51N",
    BASEGEOGCRS["WGS 84",
        DATUM["World Geodetic System 1984",
            ELLIPSOID["WGS 84",6378137,298.257223563,LENGTHUNIT["metre",1]]],
        PRIMEM["Greenwich",0,ANGLEUNIT["degree",0.0174532925199433]]],
    CONVERSION["UTM zone 51N",
        METHOD["Transverse Mercator",ID["EPSG",9807]],
        PARAMETER["Latitude of natural origin",0,ANGLEUNIT["degree",0.0174532925199433]],
        PARAMETER["Longitude of natural origin",123,ANGLEUNIT["degree",0.0174532925199433]],
        PARAMETER["Scale factor at natural origin",0.9996,SCALEUNIT["unity",1]],
        PARAMETER["False easting",500000,LENGTHUNIT["metre",1]],
        PARAMETER["False northing",0,LENGTHUNIT["metre",1]]],
    CS[Cartesian,2],
        AXIS["easting",east,ORDER[1],LENGTHUNIT["metre",1]],
        AXIS["northing",north,ORDER[2],LENGTHUNIT["metre",1]]])";

class TempFolder {
 public:
  TempFolder() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "aerotri-geo-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return path_ / name;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace

TEST(Crs, ProjStringWithoutTypeCrsIsACrs) {
  // PROJ alone reads this as a coordinate operation; the pose CSV of a block was rejected with
  // "unknown or invalid coordinate reference system".
  const CrsInfo info = DescribeCrs(kTmercProj);
  EXPECT_EQ(info.kind, CrsKind::kProjected);
  EXPECT_EQ(info.definition, std::string(kTmercProj) + " +type=crs");
  EXPECT_EQ(NormalizeCrs(info.definition), info.definition);  // idempotent
  EXPECT_NE(info.summary.find("Transverse Mercator"), std::string::npos) << info.summary;
  EXPECT_NE(info.summary.find("World Geodetic System 1984"), std::string::npos) << info.summary;
  // On the central meridian with k = 1: x = 0, y = the meridian arc (Helmert's series above).
  CrsTransform t(kWgs84, kTmercProj);
  for (double lat : {0.0, 35.0, 60.0}) {
    const Eigen::Vector3d p = t.Apply({25.0, lat, 100.0});
    EXPECT_NEAR(p.x(), 0.0, 1e-6) << lat;
    EXPECT_NEAR(p.y(), MeridianArc(lat), 1e-3) << lat;
    EXPECT_NEAR(p.z(), 100.0, 1e-9);
  }
}

TEST(Crs, PrjAndWktFilesAndEsriWkt) {
  TempFolder dir;
  // The Miaoli block (Taiwan): zone 51N; GeographicLib's UTM is the reference.
  const double lat = 24.68027804, lon = 120.9517016;
  const UtmResult ref = ToUtm(lat, lon);
  ASSERT_EQ(ref.zone, 51);
  const std::string esri_prj = dir.Write("block.prj", kEsriUtm51).string();
  const std::string wkt2_file = dir.Write("block.wkt", kWkt2Utm51).string();
  for (const std::string& crs : {std::string(kEsriUtm51), esri_prj, std::string(kWkt2Utm51),
                                 wkt2_file, std::string("EPSG:32651"), std::string("utm51n")}) {
    const CrsInfo info = DescribeCrs(crs);
    EXPECT_EQ(info.kind, CrsKind::kProjected) << crs;
    EXPECT_EQ(info.name, "WGS 84 / UTM zone 51N") << crs;
    EXPECT_EQ(info.id, "EPSG:32651") << crs;  // identified even where the WKT has no ID
    const Eigen::Vector3d p = CrsTransform(kWgs84, crs).Apply({lon, lat, 186.57});
    EXPECT_NEAR(p.x(), ref.easting, 1e-3) << crs;
    EXPECT_NEAR(p.y(), ref.northing, 1e-3) << crs;
  }
  // A .prj holding a PROJ string (GDAL's ESRI-less form) with a byte-order mark and newline.
  const std::string tmerc_prj =
      dir.Write("tmerc.prj", "\xEF\xBB\xBF" + std::string(kTmercProj) + "\n").string();
  EXPECT_EQ(NormalizeCrs(tmerc_prj), std::string(kTmercProj) + " +type=crs");
  EXPECT_NEAR(CrsTransform(kWgs84, tmerc_prj).Apply({25.0, 60.0, 0.0}).y(), MeridianArc(60.0),
              1e-3);

  // A .prj that is not there is named, not read as a CRS definition.
  try {
    DescribeCrs((dir.path() / "missing.prj").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.prj"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  try {
    DescribeCrs(dir.Write("empty.prj", "\n").string());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.prj"), std::string::npos) << e.what();
  }
}

TEST(Georeference, ConvergenceMatchesGeographicLib) {
  // A point 3 degrees east of the zone 33 central meridian at 20 N: convergence ~ 1.03 deg.
  const UtmResult east = ToUtm(20.0, 17.9);
  const Georeference geo =
      Georeference::AtMapPoint("EPSG:32633", {east.easting, east.northing, 300.0});
  for (double lon : {12.1, 15.0, 17.9}) {
    const UtmResult r = ToUtm(20.0, lon);
    const Eigen::Vector3d map(r.easting, r.northing, 300.0);
    EXPECT_NEAR(geo.GridConvergenceDeg(map), r.convergence_deg, 1e-6) << lon;
  }
  EXPECT_GT(ToUtm(20.0, 17.9).convergence_deg, 0.9);
}

TEST(Georeference, MapEnuRoundTrip) {
  const Georeference geo = Georeference::AtMapPoint("EPSG:32633", {600000, 5340000, 250});
  const Eigen::Vector3d origin_enu = geo.MapToEnu({600000, 5340000, 250});
  EXPECT_LT(origin_enu.norm(), 1e-6);
  const Eigen::Vector3d p(603210.5, 5337001.25, 1234.5);
  EXPECT_LT((geo.EnuToMap(geo.MapToEnu(p)) - p).norm(), 1e-6);
  // Heights: the ENU z of a point at the origin's position but 100 m higher is 100 m.
  EXPECT_NEAR(geo.MapToEnu({600000, 5340000, 350}).z(), 100.0, 1e-6);
}
