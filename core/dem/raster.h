#pragma once
// DEM rasters read with GDAL and resampled into the computation frame.
//
// Input: any raster GDAL reads that carries a CRS (SRTM .hgt, GeoTIFF, DTED, USGS ASCII DEM,
// ...), in any horizontal CRS PROJ can transform to WGS84.
//
// Vertical datum. The heights' reference comes from the file's own CRS or from the operator's
// statement (the project's "dem.vertical", `--dem-vertical`): orthometric on EGM96 or
// ellipsoidal on WGS84. The rule (ResolveVertical in raster.cc):
//  - the file's CRS has a vertical part (compound CRS, or 3D geographic/projected: ellipsoidal
//    heights) that PROJ transforms to WGS84 ellipsoidal heights exactly (no ballpark operation,
//    grids installed): it is used; a statement that contradicts it is warned about;
//  - otherwise, when the vertical datum is stated, the DEM's horizontal CRS (sub-CRS 0 of a
//    compound CRS, the 2D part of a 3D CRS) is used with the stated datum, and a file vertical
//    CRS that was overridden is logged, naming both;
//  - otherwise (not stated, and no usable vertical CRS in the file) LoadDem / CheckDemCoverage
//    throw InputError naming the file's vertical CRS, the problem and the fix.
// A DTED/metadata hint ("E96") that contradicts the statement is warned about.
//
// Output: a DemGrid, a regular grid in the project's local ENU frame (metres, DESIGN.md §3)
// whose values are ENU z of the terrain. Node (col, row) lies at
//   x = x0 + col * spacing,   y = y0 + row * spacing     (rows run north, y increasing)
// and z is found so that the ENU point (x, y, z) lies on the DEM surface (ellipsoidal height of
// the point == DEM ellipsoidal height at its latitude/longitude, bilinear between native samples).
// The earth curvature and the tilt of the local vertical away from the origin are therefore in
// the grid: a flat DEM at 10 km from the origin has z about -7.8 m.
//
// Native sample positions are pixel centres (GDAL geotransform + 0.5). Voids (the nodata value,
// non-finite values, or heights below -12000 m) are of two kinds:
//  - holes, enclosed by valid samples: filled by GDAL's inverse-distance interpolation
//    (GDALFillNodata) with a warning that names the count;
//  - exterior voids, connected to the border of the window read (the nodata collar of a DSM
//    clipped to a flight, a DEM cut to a polygon): treated as outside the DEM.
//
// Clipped DEMs. The grid always spans the whole region of interest (plus margin). Nodes outside
// the DEM's raster or in its exterior voids continue as a PLANE of ellipsoidal height over the
// DEM's native x/y, fitted by least squares to the valid samples in a band along the border of
// the covered part (DemPlane). The surface is continuous: samples beyond the raster and in
// exterior voids take the plane's value, so within one native sample of the edge it blends
// bilinearly from the DEM into the plane. Nodes whose bilinear cell has any such sample are
// marked "not covered" in the grid (Covered,
// CoveredAt, FractionUncovered) and counted in DemLoadReport. Loading fails only when the region
// of interest does not touch the DEM's valid data at all.
//
// Thread safety: DemGrid is immutable after construction; all const members are thread-safe.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geo/geodesy.h"
#include "core/util/progress.h"

namespace aerotri::dem {

// The vertical reference of the heights stored in a DEM file.
enum class VerticalDatum { kEgm96, kEllipsoidal };
// "egm96" | "ellipsoidal" (case-insensitive); nullopt for anything else. Functions below take
// std::optional<VerticalDatum>: nullopt = "not stated, take it from the file's CRS".
std::optional<VerticalDatum> ParseVerticalDatum(std::string_view s);
const char* VerticalDatumName(VerticalDatum v);

// An axis-aligned XY box in the computation frame (ENU metres).
using EnuBox = Eigen::AlignedBox2d;

// What a DEM file says about itself (no height data read).
struct DemInfo {
  std::string path;
  std::string driver;         // GDAL short name: "SRTMHGT", "DTED", "GTiff", "USGSDEM", ...
  int width = 0, height = 0;  // samples
  std::string crs_name;       // e.g. "WGS 84", "unnamed" (UTM 10 / NAD27)
  std::string vertical_hint;  // vertical datum named in the file's metadata ("E96"), or ""
  bool geographic = false;    // native x/y are longitude/latitude degrees
  double spacing_x = 0.0;     // native sample spacing (CRS units: degrees or metres)
  double spacing_y = 0.0;
  std::optional<double> nodata;  // nodata value of band 1
  // The file's vertical CRS: the vertical sub-CRS of a compound CRS ("EGM2008 height"),
  // "ellipsoidal height (<datum>)" for a 3D CRS, or "" when the CRS is horizontal only.
  std::string vertical_crs;
  std::string horizontal_crs_name;  // the horizontal part (== crs_name for a 2D CRS)
};

// Opens a DEM and describes it. Throws InputError naming the file if GDAL cannot read it, it
// has no geotransform or no CRS, or its geotransform is rotated.
DemInfo ReadDemInfo(const std::string& path);

struct DemLoadOptions {
  // Margin added on every side of the region of interest, metres. Margin nodes outside the DEM
  // continue as the plane, like the region's own nodes outside it.
  double margin_m = 200.0;
  // Spacing of the ENU grid, metres. 0 = the DEM's native spacing (the finer of x and y).
  double spacing_m = 0.0;
  // Loading fails when more than this fraction of the DEM's samples in the window are holes
  // (enclosed voids; exterior voids count as outside the DEM, not as voids).
  double max_void_fraction = 0.5;
  // Upper bound on the number of ENU grid nodes (memory guard: 8 bytes per node).
  size_t max_nodes = 50'000'000;
  // Log the plane continuation (fraction outside, the fitted plane). Off for the coarse looks
  // at the terrain that precede the real load (the scene's and check's); DemLoadReport has it.
  bool log_plane = true;

  std::vector<std::string> Check() const;
};

// The plane continuing a clipped DEM beyond its edge / valid data:
//   h = height + gradient . (native - origin_native)
// h is the WGS84 ellipsoidal height (metres, after the vertical datum is applied); native is the
// DEM's native horizontal coordinate (CRS units, GIS order: easting/longitude first).
struct DemPlane {
  Eigen::Vector2d origin_native = Eigen::Vector2d::Zero();  // centroid of the fitted samples
  double height = 0.0;                                      // h at origin_native
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();       // dh/dnative (metres per CRS unit)
  double slope = 0.0;       // magnitude of the gradient, metres per metre
  double aspect_deg = 0.0;  // direction of steepest ascent, degrees clockwise from grid north
  double rms_m = 0.0;       // RMS residual of the fit
  size_t samples = 0;       // valid DEM samples used
  double At(const Eigen::Vector2d& native) const {
    return height + gradient.dot(native - origin_native);
  }
};

// What LoadDem did (for logs, the problems dock and tests).
struct DemLoadReport {
  std::string path;
  int native_cols = 0, native_rows = 0;  // size of the cropped native window
  size_t voids_filled = 0;               // native hole samples filled by interpolation
  double void_fraction = 0.0;            // voids_filled / DEM samples (not exterior) in the window
  size_t exterior_voids = 0;             // native void samples connected to the window border
  size_t margin_nodes_outside = 0;       // ENU nodes of the margin that are plane continuation
  size_t nodes_outside = 0;              // ENU nodes of the whole grid that are plane continuation
  double roi_fraction_outside = 0.0;     // fraction of the region's nodes (margin excluded) that
                                         // are plane continuation (outside the DEM / its data)
  std::optional<DemPlane> plane;         // the continuation plane, when any node uses it
  std::string vertical_crs;              // the file's vertical CRS (DemInfo::vertical_crs)
  std::string vertical_used;             // how heights were read, e.g. "egm96 (stated)",
                                         // "EGM96 height (the file's vertical CRS)"
  double undulation_min = 0.0, undulation_max = 0.0;  // N applied (h = H + N), metres (0 if none)
};

// Terrain heights on a regular ENU grid. See the header comment for the node layout.
class DemGrid {
 public:
  DemGrid() = default;
  // z has cols * rows values, row-major from the south-west node. covered is empty (every node
  // is real DEM) or has cols * rows flags (1 = DEM, 0 = plane continuation). Throws
  // InternalError if the sizes disagree, spacing <= 0 or there are fewer than 2 x 2 nodes.
  DemGrid(double x0, double y0, double spacing, int cols, int rows, std::vector<double> z,
          std::vector<uint8_t> covered = {});

  // A grid sampled from a height function z(x, y) over a box (synthetic terrain, tests).
  template <typename F>
  static DemGrid FromFunction(const EnuBox& box, double spacing, F&& z_of_xy);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  double spacing() const { return spacing_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double z(int col, int row) const { return z_[static_cast<size_t>(row) * cols_ + col]; }
  Eigen::Vector3d Node(int col, int row) const {
    return {x0_ + col * spacing_, y0_ + row * spacing_, z(col, row)};
  }
  const std::vector<double>& values() const { return z_; }
  double min_z() const { return min_z_; }
  double max_z() const { return max_z_; }

  // The XY extent spanned by the nodes.
  EnuBox extent() const;
  bool Contains(double x, double y) const;
  // Bilinear height at (x, y); nullopt outside the extent.
  std::optional<double> HeightAt(double x, double y) const;

  // Whether node (col, row) is real DEM (true) or plane continuation beyond the DEM (false).
  bool Covered(int col, int row) const {
    return covered_.empty() || covered_[static_cast<size_t>(row) * cols_ + col] != 0;
  }
  // Whether the height at (x, y) comes from the DEM only: inside the extent and all nodes of
  // its bilinear cell covered. False outside the extent.
  bool CoveredAt(double x, double y) const;
  // Fraction of the grid nodes inside a polygon (ENU xy, simple, either orientation; e.g. an
  // image footprint) that are plane continuation. Nodes outside the grid's extent count as
  // not covered. A polygon enclosing no node is judged by CoveredAt at its vertices.
  double FractionUncovered(const std::vector<Eigen::Vector2d>& polygon) const;
  // Per-node flags (1 = DEM, 0 = plane), row-major like values(); empty when all are DEM.
  const std::vector<uint8_t>& covered() const { return covered_; }
  bool fully_covered() const { return uncovered_ == 0; }
  size_t uncovered_nodes() const { return uncovered_; }

 private:
  double x0_ = 0.0, y0_ = 0.0, spacing_ = 1.0;
  int cols_ = 0, rows_ = 0;
  std::vector<double> z_;
  std::vector<uint8_t> covered_;
  size_t uncovered_ = 0;
  double min_z_ = 0.0, max_z_ = 0.0;
};

// Loads a DEM over `roi` (plus options.margin_m) into the ENU frame; nodes beyond the DEM
// continue as a plane (see the header comment). `vertical` is the operator's statement of the
// vertical datum, nullopt when not stated. Throws InputError naming the file when it cannot be
// read, the CRS cannot be transformed, the vertical datum is neither stated nor usable from the
// file, the region of interest does not touch the DEM's valid data (the message gives both
// extents in lat/lon), or it has too many holes. Reports progress over the rows of the ENU grid
// and honours cancellation.
DemGrid LoadDem(const std::string& path, std::optional<VerticalDatum> vertical,
                const geo::LocalFrame& frame, const EnuBox& roi, const DemLoadOptions& options,
                Progress& progress, DemLoadReport* report = nullptr);

// Which of a set of ENU points (e.g. image footprint samples at the ground-plane height) a DEM
// file covers, for project validation. Reads the header, the validity mask at a reduced
// resolution (at most ~1024 x 1024, to tell exterior voids from holes) and the samples next to
// each point.
struct DemCoverage {
  std::vector<size_t> outside;  // indices of points outside the DEM's extent or in its exterior
                                // voids (LoadDem continues them as a plane)
  std::vector<size_t> in_void;  // indices of covered points next to a hole sample (filled)
  bool covered() const { return outside.empty(); }
};
// `vertical` as for LoadDem (the same rule decides which CRS the points are mapped with). Throws
// InputError naming the file if it cannot be opened, its CRS cannot be transformed, or the
// vertical datum is neither stated nor usable from the file.
DemCoverage CheckDemCoverage(const std::string& path, const geo::LocalFrame& frame,
                             const std::vector<Eigen::Vector3d>& enu_points,
                             std::optional<VerticalDatum> vertical);

// ---------------------------------------------------------------------------------------------

template <typename F>
DemGrid DemGrid::FromFunction(const EnuBox& box, double spacing, F&& z_of_xy) {
  const int cols = static_cast<int>(std::ceil(box.sizes().x() / spacing - 1e-9)) + 1;
  const int rows = static_cast<int>(std::ceil(box.sizes().y() / spacing - 1e-9)) + 1;
  std::vector<double> z(static_cast<size_t>(cols) * rows);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      z[static_cast<size_t>(r) * cols + c] =
          z_of_xy(box.min().x() + c * spacing, box.min().y() + r * spacing);
  return DemGrid(box.min().x(), box.min().y(), spacing, cols, rows, std::move(z), {});
}

}  // namespace aerotri::dem
