#pragma once
// Internal to core/project: CRS transforms for imported coordinates that keep heights right.
//
// PROJ drops the vertical part when one side is 2D: EPSG:4326+5773 -> EPSG:32633 would return
// the EGM96 height unchanged. Aerotri defines the heights of a 2D CRS as ellipsoidal (DESIGN.md
// §3, like geo::Georeference), so imports go through EPSG:4979 (3D, ellipsoidal): a compound
// source is converted to ellipsoidal heights there, and a compound target converts them back.

#include <Eigen/Core>
#include <string>

#include "core/geo/crs.h"
#include "core/util/error.h"

namespace aerotri::internal {

class MapTransform {
 public:
  // Throws InputError naming the CRS (at `where`) if either is unknown.
  MapTransform(const std::string& from, const std::string& to, const Location& where);
  // Throws InputError at `where` if the point cannot be transformed (or the result is not finite).
  Eigen::Vector3d Apply(const Eigen::Vector3d& p, const Location& where) const;
  bool identity() const { return identity_; }

 private:
  static geo::CrsTransform Make(const std::string& a, const std::string& b, const Location& where);
  bool identity_;
  geo::CrsTransform to_wgs84_, from_wgs84_;
};

}  // namespace aerotri::internal
