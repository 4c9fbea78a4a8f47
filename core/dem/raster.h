#pragma once
// DEM rasters read with GDAL and resampled into the computation frame.
//
// Input: any raster GDAL reads that carries a CRS (SRTM .hgt, GeoTIFF, DTED, USGS ASCII DEM,
// ...), in any horizontal CRS PROJ can transform to WGS84. Heights in the file are labelled by
// the caller (the project's "dem.vertical"): orthometric on EGM96 or ellipsoidal on WGS84. They
// are never guessed; a label that contradicts the file's own metadata (DTED "E96") is warned
// about.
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
// non-finite values, or heights below -12000 m) are filled by GDAL's inverse-distance
// interpolation (GDALFillNodata) with a warning that names the count.
//
// Thread safety: DemGrid is immutable after construction; all const members are thread-safe.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/geo/geodesy.h"
#include "core/util/progress.h"

namespace aerotri::dem {

// The vertical reference of the heights stored in a DEM file.
enum class VerticalDatum { kEgm96, kEllipsoidal };
// "egm96" | "ellipsoidal" (case-insensitive); nullopt for anything else.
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
};

// Opens a DEM and describes it. Throws InputError naming the file if GDAL cannot read it, it
// has no geotransform or no CRS, or its geotransform is rotated.
DemInfo ReadDemInfo(const std::string& path);

struct DemLoadOptions {
  // Margin added on every side of the region of interest, metres. The margin is clipped to the
  // DEM's extent (with a warning); the region itself must be covered.
  double margin_m = 200.0;
  // Spacing of the ENU grid, metres. 0 = the DEM's native spacing (the finer of x and y).
  double spacing_m = 0.0;
  // Loading fails when more than this fraction of the cropped samples are voids.
  double max_void_fraction = 0.5;
  // Upper bound on the number of ENU grid nodes (memory guard: 8 bytes per node).
  size_t max_nodes = 50'000'000;

  std::vector<std::string> Check() const;
};

// What LoadDem did (for logs, the problems dock and tests).
struct DemLoadReport {
  std::string path;
  int native_cols = 0, native_rows = 0;  // size of the cropped native window
  size_t voids_filled = 0;               // native samples filled by interpolation
  double void_fraction = 0.0;            // voids_filled / native samples in the window
  size_t margin_nodes_outside = 0;       // ENU nodes in the margin outside the DEM (edge-extended)
  double undulation_min = 0.0, undulation_max = 0.0;  // EGM96 N applied, metres (0 if none)
};

// Terrain heights on a regular ENU grid. See the header comment for the node layout.
class DemGrid {
 public:
  DemGrid() = default;
  // z has cols * rows values, row-major from the south-west node. Throws InternalError if the
  // sizes disagree, spacing <= 0 or there are fewer than 2 x 2 nodes.
  DemGrid(double x0, double y0, double spacing, int cols, int rows, std::vector<double> z);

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

 private:
  double x0_ = 0.0, y0_ = 0.0, spacing_ = 1.0;
  int cols_ = 0, rows_ = 0;
  std::vector<double> z_;
  double min_z_ = 0.0, max_z_ = 0.0;
};

// Loads the part of a DEM that covers `roi` (plus options.margin_m) into the ENU frame.
// Throws InputError naming the file when it cannot be read, the CRS cannot be transformed, the
// DEM does not cover the region of interest (the message gives both extents in lat/lon), or it
// has too many voids. Reports progress over the rows of the ENU grid and honours cancellation.
DemGrid LoadDem(const std::string& path, VerticalDatum vertical, const geo::LocalFrame& frame,
                const EnuBox& roi, const DemLoadOptions& options, Progress& progress,
                DemLoadReport* report = nullptr);

// Which of a set of ENU points (e.g. image footprint corners at the ground-plane height) a DEM
// file covers, for project validation. Reads only the header and the samples next to each point.
struct DemCoverage {
  std::vector<size_t> outside;  // indices of points outside the DEM's extent
  std::vector<size_t> in_void;  // indices of covered points next to a void sample (will be filled)
  bool covered() const { return outside.empty(); }
};
// Throws InputError naming the file if it cannot be opened or its CRS cannot be transformed.
DemCoverage CheckDemCoverage(const std::string& path, const geo::LocalFrame& frame,
                             const std::vector<Eigen::Vector3d>& enu_points);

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
  return DemGrid(box.min().x(), box.min().y(), spacing, cols, rows, std::move(z));
}

}  // namespace aerotri::dem
