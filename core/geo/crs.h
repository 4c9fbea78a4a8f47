#pragma once
// Coordinate reference systems through PROJ.
//
// Axis order: every Aerotri API takes and returns coordinates in "GIS order": x = easting or
// longitude, y = northing or latitude, z = height (PROJ's normalize-for-visualization order).
// Only the CLI prints geographic coordinates as latitude longitude height (DESIGN.md §5).
//
// Accuracy: a transformation that PROJ can only do as a "ballpark" (for example, a geoid model
// whose grid is missing, or a datum shift without parameters) throws InputError instead of
// silently returning heights or positions that are metres off.

#include <Eigen/Core>
#include <memory>
#include <string>

namespace aerotri::geo {

// Well-known definitions (shorthands of DESIGN.md §5).
inline constexpr const char* kWgs84 = "EPSG:4979";       // lat, lon, ellipsoidal height
inline constexpr const char* kEcef = "EPSG:4978";        // WGS84 geocentric
inline constexpr const char* kEgm96 = "EPSG:4326+5773";  // lat, lon, EGM96 orthometric height

// The one place where a CRS as an operator writes it becomes a definition PROJ reads as a CRS.
// Every CRS string that enters Aerotri (CLI arguments, CSV/gcp_list CRS, project.json "crs")
// passes through here; DescribeCrs and CrsTransform call it themselves. It
//  - expands the shorthands wgs84, ecef, egm96 and utmNN[n|s] ("utm33n") to EPSG codes;
//  - replaces the path of an existing file (a .prj or .wkt as GIS software writes next to a
//    block) by the file's content, itself normalised;
//  - appends "+type=crs" to a PROJ string that lacks it ("+proj=tmerc +lon_0=25 ... +no_defs",
//    as .prj files, ODM and users write them): PROJ reads a PROJ string as a CRS only with it;
//  - passes everything else (EPSG:xxxx, WKT1, ESRI WKT, WKT2, PROJJSON) through, trimmed.
// Idempotent. The bare shorthand "utm" needs a point (IsBareUtmShorthand; callers pick the zone).
// Throws InputError naming the path for a .prj/.wkt path that does not exist or cannot be read.
std::string NormalizeCrs(const std::string& crs);
// Same as NormalizeCrs (the older name, kept for its callers).
std::string ExpandCrsShorthand(const std::string& crs);
bool IsBareUtmShorthand(const std::string& crs);

enum class CrsKind { kGeographic, kProjected, kGeocentric, kOther };

struct CrsInfo {
  std::string definition;  // as given, after NormalizeCrs
  std::string name;        // PROJ's name, e.g. "WGS 84 / UTM zone 33N" ("unknown" for most
                           // PROJ strings)
  // "EPSG:32633": the CRS's own identifier, or the EPSG CRS PROJ identifies it with at 100 %
  // confidence (ESRI WKT of a UTM zone); empty when there is none.
  std::string id;
  // What PROJ understood, for the operator to check: name, id, kind, map projection method,
  // datum and vertical CRS, e.g. "WGS 84 / UTM zone 51N (EPSG:32651; projected, Transverse
  // Mercator, datum World Geodetic System 1984)".
  std::string summary;
  CrsKind kind = CrsKind::kOther;
  bool has_vertical = false;  // compound CRS or 3D geographic/geocentric
  // What the third coordinate is: "EGM96 height" (a compound CRS's vertical CRS), "ellipsoidal
  // height" (3D geographic or projected), "WGS 84 ellipsoidal height (2D CRS)" or "geocentric Z".
  std::string heights;
};

// Parses and describes a CRS. Throws InputError naming the definition if PROJ rejects it.
CrsInfo DescribeCrs(const std::string& crs);

// A transformation between two CRS. Not thread-safe (owns a PROJ context): use one per thread.
//
// Heights: a 2D CRS (EPSG:32633, EPSG:4326, a PROJ string) has no height axis; its heights are
// WGS 84 ellipsoidal heights (DESIGN.md §3). Between a 2D and a 3D CRS (a compound CRS such as
// EPSG:32633+5773 or egm96, or a 3D geographic/geocentric CRS) the transformation goes through
// EPSG:4979, so the vertical datum is applied in both directions: egm96 -> EPSG:32632 at
// 47°N 11°E adds the EGM96 undulation N = +49.61 m, EPSG:32632 -> egm96 subtracts it. (PROJ
// alone keeps the height unchanged whenever one side is 2D.)
//
// Area of use: every point is checked against both CRS's areas of use (proj_get_area_of_use)
// at its longitude/latitude, and a projected input must lie in the domain of its projection
// (its inverse maps back to it). Farther than kAreaMarginDeg (3°) outside an area, or outside
// the domain, Apply throws InputError naming the point, the CRS and its area; a point up to 3°
// outside (a block a little over a UTM zone's edge) is transformed and, when `warning` is given
// and empty, gets a message there. Costs two extra proj_trans calls per point for a projected
// input (a few microseconds), none for a geographic one.
class CrsTransform {
 public:
  // Throws InputError naming the CRS if either is unknown or no transformation exists.
  CrsTransform(const std::string& from, const std::string& to);
  ~CrsTransform();
  CrsTransform(CrsTransform&&) noexcept;
  CrsTransform& operator=(CrsTransform&&) noexcept;

  // Transforms one point (GIS order). Throws InputError if the point is not finite, outside
  // the areas of use (see above) or the domain of the transformation, or only a ballpark
  // transformation is available. The InputError's item is the point; callers add the file
  // and the item it belongs to.
  Eigen::Vector3d Apply(const Eigen::Vector3d& p, std::string* warning = nullptr) const;
  // Inverse direction (to -> from).
  Eigen::Vector3d ApplyInverse(const Eigen::Vector3d& p, std::string* warning = nullptr) const;

  const std::string& from() const;
  const std::string& to() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// EGM96 geoid undulation N (metres) at a point: ellipsoidal height = orthometric height + N.
// Uses PROJ with egm96_15.gtx (Debian package proj-data).
double Egm96Undulation(double lat_deg, double lon_deg);

}  // namespace aerotri::geo
