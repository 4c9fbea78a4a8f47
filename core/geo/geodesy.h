#pragma once
// WGS84 geodesy through GeographicLib: geodetic <-> ECEF <-> local ENU, UTM zones, convergence.
//
// Conventions (DESIGN.md §3):
//  - Geodetic coordinates are latitude, longitude in degrees and ellipsoidal height in metres
//    on WGS84.
//  - ENU is a topocentric Cartesian frame at an origin: x east, y north, z up (ellipsoid normal).
//  - NED at a point: x north, y east, z down.

#include <Eigen/Core>
#include <string>

namespace aerotri::geo {

struct Geodetic {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double h = 0.0;  // ellipsoidal height, metres
};

Eigen::Vector3d GeodeticToEcef(const Geodetic& g);
Geodetic EcefToGeodetic(const Eigen::Vector3d& ecef);

// Rotation taking vectors in the ENU axes at (lat, lon) to ECEF axes.
Eigen::Matrix3d R_ecef_from_enu(double lat_deg, double lon_deg);

// A local ENU frame around a fixed origin. Immutable after construction; thread-safe.
class LocalFrame {
 public:
  explicit LocalFrame(const Geodetic& origin);

  const Geodetic& origin() const { return origin_; }
  Eigen::Vector3d ToEnu(const Geodetic& g) const;
  Geodetic FromEnu(const Eigen::Vector3d& enu) const;
  Eigen::Vector3d EcefToEnu(const Eigen::Vector3d& ecef) const;
  Eigen::Vector3d EnuToEcef(const Eigen::Vector3d& enu) const;

  // The rigid motion taking coordinates of another local frame into this one:
  // x_this = offset + R * x_other (both frames are Cartesian, so this is exact).
  struct Transform {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d Apply(const Eigen::Vector3d& x) const { return offset + R * x; }
  };
  Transform FromFrame(const LocalFrame& other) const;

  // Rotation taking vectors in the local ENU axes at point g into this frame's axes. Identity at
  // the origin; about 0.009 degrees per kilometre away from it.
  Eigen::Matrix3d R_frame_from_local_enu(const Geodetic& g) const;
  // The same for the local NED axes at g (INS navigation frame).
  Eigen::Matrix3d R_frame_from_local_ned(const Geodetic& g) const;

 private:
  Geodetic origin_;
  Eigen::Matrix3d R_ecef_from_frame_;
  Eigen::Vector3d origin_ecef_;
};

// Rotation taking NED vectors to ENU vectors at the same point (a fixed axis permutation).
Eigen::Matrix3d R_enu_from_ned();

// Standard UTM zone for a point (1..60), including the Norway and Svalbard exceptions.
// Throws InputError for latitudes outside [-80, 84] (UPS, not supported as "utm").
int UtmZone(double lat_deg, double lon_deg);
// EPSG code string of the WGS84 UTM zone of a point, e.g. "EPSG:32633".
std::string UtmEpsgFor(double lat_deg, double lon_deg);

// UTM projection of a point in its standard zone (GeographicLib), for checks and tests.
struct UtmResult {
  int zone = 0;
  bool north = true;
  double easting = 0.0, northing = 0.0;
  double convergence_deg = 0.0;  // bearing of grid north clockwise from true north
  double scale = 1.0;            // point scale factor k
};
UtmResult ToUtm(double lat_deg, double lon_deg);

}  // namespace aerotri::geo
