#include "core/geo/georeference.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aerotri::geo {

Georeference::Georeference(const std::string& crs, const Geodetic& origin)
    : crs_(ExpandCrsShorthand(crs)),
      info_(DescribeCrs(crs_)),
      frame_(origin),
      to_wgs84_(std::make_unique<CrsTransform>(crs_, kWgs84)) {}

Georeference Georeference::AtMapPoint(const std::string& crs, const Eigen::Vector3d& map_origin) {
  CrsTransform t(crs, kWgs84);
  const Eigen::Vector3d g = t.Apply(map_origin);
  return Georeference(crs, Geodetic{g.y(), g.x(), g.z()});
}

Geodetic Georeference::MapToGeodetic(const Eigen::Vector3d& map) const {
  std::lock_guard lock(mutex_);
  const Eigen::Vector3d g = to_wgs84_->Apply(map);
  return Geodetic{g.y(), g.x(), g.z()};
}

Eigen::Vector3d Georeference::GeodeticToMap(const Geodetic& g) const {
  std::lock_guard lock(mutex_);
  return to_wgs84_->ApplyInverse({g.lon_deg, g.lat_deg, g.h});
}

Eigen::Vector3d Georeference::MapToEnu(const Eigen::Vector3d& map) const {
  return frame_.ToEnu(MapToGeodetic(map));
}

Eigen::Vector3d Georeference::EnuToMap(const Eigen::Vector3d& enu) const {
  return GeodeticToMap(frame_.FromEnu(enu));
}

Eigen::Matrix3d Georeference::R_enu_from_grid(const Eigen::Vector3d& map) const {
  // Grid directions by central differences through the full map -> ENU chain. This works for
  // any CRS PROJ knows (conformal or not) without per-projection formulas. Step sizes keep the
  // truncation error (O(step^2) times curvature) far below 1e-9 rad.
  // Evaluated at the foot point (map height 0): convergence is defined on the surface, and the
  // normal at the foot point is the normal at the camera.
  const Eigen::Vector3d foot(map.x(), map.y(), 0.0);
  const double step = info_.kind == CrsKind::kGeographic ? 1e-5 : 1.0;
  const Eigen::Vector3d dy(0, step, 0);
  const Eigen::Vector3d north = (MapToEnu(foot + dy) - MapToEnu(foot - dy)).normalized();
  const Eigen::Vector3d up = frame_.R_frame_from_local_enu(MapToGeodetic(foot)).col(2);
  // Grid north, levelled; grid east completes the right-handed triad. (In a non-conformal
  // projection grid east may deviate slightly from orthogonal; north defines kappa's reference.)
  const Eigen::Vector3d n = (north - north.dot(up) * up).normalized();
  const Eigen::Vector3d e = n.cross(up);
  Eigen::Matrix3d R;
  R.col(0) = e;
  R.col(1) = n;
  R.col(2) = up;
  return R;
}

Eigen::Matrix3d Georeference::R_enu_from_local_ned(const Eigen::Vector3d& enu) const {
  return frame_.R_frame_from_local_ned(frame_.FromEnu(enu));
}

double Georeference::GridConvergenceDeg(const Eigen::Vector3d& map) const {
  // Grid north expressed in the local ENU at the point: angle from true north, clockwise.
  const Geodetic g = MapToGeodetic(map);
  const Eigen::Matrix3d R_local_from_grid =
      frame_.R_frame_from_local_enu(g).transpose() * R_enu_from_grid(map);
  const Eigen::Vector3d grid_north = R_local_from_grid.col(1);
  return std::atan2(grid_north.x(), grid_north.y()) * 180.0 / M_PI;
}

}  // namespace aerotri::geo
