#include "core/geo/geodesy.h"

#include <Eigen/Geometry>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <cmath>
#include <string>

#include "core/util/error.h"

namespace aerotri::geo {
namespace {
const GeographicLib::Geocentric& Wgs84() {
  return GeographicLib::Geocentric::WGS84();
}
}  // namespace

Eigen::Vector3d GeodeticToEcef(const Geodetic& g) {
  Eigen::Vector3d x;
  Wgs84().Forward(g.lat_deg, g.lon_deg, g.h, x.x(), x.y(), x.z());
  return x;
}

Geodetic EcefToGeodetic(const Eigen::Vector3d& ecef) {
  Geodetic g;
  Wgs84().Reverse(ecef.x(), ecef.y(), ecef.z(), g.lat_deg, g.lon_deg, g.h);
  return g;
}

Eigen::Matrix3d R_ecef_from_enu(double lat_deg, double lon_deg) {
  const double lat = lat_deg * M_PI / 180.0, lon = lon_deg * M_PI / 180.0;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  Eigen::Matrix3d R;
  // Columns: east, north, up expressed in ECEF.
  R << -so, -sl * co, cl * co,  //
      co, -sl * so, cl * so,    //
      0.0, cl, sl;
  return R;
}

Eigen::Matrix3d R_enu_from_ned() {
  Eigen::Matrix3d R;
  R << 0, 1, 0,  //
      1, 0, 0,   //
      0, 0, -1;
  return R;
}

LocalFrame::LocalFrame(const Geodetic& origin)
    : origin_(origin),
      R_ecef_from_frame_(R_ecef_from_enu(origin.lat_deg, origin.lon_deg)),
      origin_ecef_(GeodeticToEcef(origin)) {}

Eigen::Vector3d LocalFrame::EcefToEnu(const Eigen::Vector3d& ecef) const {
  return R_ecef_from_frame_.transpose() * (ecef - origin_ecef_);
}

Eigen::Vector3d LocalFrame::EnuToEcef(const Eigen::Vector3d& enu) const {
  return origin_ecef_ + R_ecef_from_frame_ * enu;
}

LocalFrame::Transform LocalFrame::FromFrame(const LocalFrame& other) const {
  Transform t;
  t.R = R_ecef_from_frame_.transpose() * other.R_ecef_from_frame_;
  t.offset = R_ecef_from_frame_.transpose() * (other.origin_ecef_ - origin_ecef_);
  return t;
}

Eigen::Vector3d LocalFrame::ToEnu(const Geodetic& g) const {
  return EcefToEnu(GeodeticToEcef(g));
}

Geodetic LocalFrame::FromEnu(const Eigen::Vector3d& enu) const {
  return EcefToGeodetic(EnuToEcef(enu));
}

Eigen::Matrix3d LocalFrame::R_frame_from_local_enu(const Geodetic& g) const {
  return R_ecef_from_frame_.transpose() * R_ecef_from_enu(g.lat_deg, g.lon_deg);
}

Eigen::Matrix3d LocalFrame::R_frame_from_local_ned(const Geodetic& g) const {
  return R_frame_from_local_enu(g) * R_enu_from_ned();
}

int UtmZone(double lat_deg, double lon_deg) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg) || lat_deg < -80.0 || lat_deg > 84.0)
    throw InputError("latitude " + std::to_string(lat_deg) +
                     " is outside the UTM range [-80, 84] degrees");
  return GeographicLib::UTMUPS::StandardZone(lat_deg, lon_deg);
}

std::string UtmEpsgFor(double lat_deg, double lon_deg) {
  const int zone = UtmZone(lat_deg, lon_deg);
  return "EPSG:" + std::to_string((lat_deg >= 0 ? 32600 : 32700) + zone);
}

UtmResult ToUtm(double lat_deg, double lon_deg) {
  UtmResult r;
  r.zone = UtmZone(lat_deg, lon_deg);
  GeographicLib::UTMUPS::Forward(lat_deg, lon_deg, r.zone, r.north, r.easting, r.northing,
                                 r.convergence_deg, r.scale, r.zone);
  return r;
}

}  // namespace aerotri::geo
