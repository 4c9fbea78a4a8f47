// core/geo against independent truth: closed-form WGS84 values, a meridian-arc series written
// here from the textbook formula, GeographicLib's GeoConvert documentation example, and NGA's
// published EGM96 test values.

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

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
