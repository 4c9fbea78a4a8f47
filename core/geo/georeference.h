#pragma once
// The link between a project's map CRS and the computation frame.
//
// The pipeline computes in a local ENU frame (metres, double) around the project origin
// (DESIGN.md §3); map coordinates appear only at I/O. Georeference converts between the two and
// provides the rotations needed for attitudes:
//  - R_enu_from_grid: map grid axes (grid east, grid north, up) at a point -> project ENU. It
//    contains the meridian convergence of the map projection and the tilt between the local
//    level at the point and at the origin. omega/phi/kappa are given against these axes.
//  - R_enu_from_local_ned: the INS navigation frame (local NED at the point) -> project ENU.
//    roll/pitch/heading are given against these axes.
// Thread-safe (the PROJ transform is guarded by a mutex).

#include <Eigen/Core>
#include <memory>
#include <mutex>
#include <string>

#include "core/geo/crs.h"
#include "core/geo/geodesy.h"

namespace aerotri::geo {

class Georeference {
 public:
  // crs: any PROJ definition or shorthand; its heights are ellipsoidal unless it is a compound
  // CRS naming a vertical datum (e.g. EPSG:32633+5773 for EGM96 heights).
  // origin: the ENU origin (usually the block centre on the ellipsoid).
  // Throws InputError if the CRS is unknown.
  Georeference(const std::string& crs, const Geodetic& origin);
  // Origin at the given map coordinates.
  static Georeference AtMapPoint(const std::string& crs, const Eigen::Vector3d& map_origin);

  const std::string& crs() const { return crs_; }
  const CrsInfo& crs_info() const { return info_; }
  const LocalFrame& frame() const { return frame_; }

  Geodetic MapToGeodetic(const Eigen::Vector3d& map) const;
  Eigen::Vector3d GeodeticToMap(const Geodetic& g) const;
  Eigen::Vector3d MapToEnu(const Eigen::Vector3d& map) const;
  Eigen::Vector3d EnuToMap(const Eigen::Vector3d& enu) const;

  Eigen::Matrix3d R_enu_from_grid(const Eigen::Vector3d& map) const;
  Eigen::Matrix3d R_enu_from_local_ned(const Eigen::Vector3d& enu) const;
  // Bearing of grid north clockwise from true north at a map point (degrees).
  double GridConvergenceDeg(const Eigen::Vector3d& map) const;

 private:
  std::string crs_;
  CrsInfo info_;
  LocalFrame frame_;
  mutable std::mutex mutex_;
  std::unique_ptr<CrsTransform> to_wgs84_;  // map -> EPSG:4979 (lon, lat, h)
};

}  // namespace aerotri::geo
