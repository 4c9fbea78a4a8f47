#pragma once
// Raster output of the survey generator (internal to core/synth): GeoTIFF DEMs through GDAL.

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/geo/georeference.h"
#include "core/synth/scene.h"
#include "core/util/progress.h"

namespace aerotri::synth {

// A north-up raster: value (col, row) at the pixel centre
//   x = x0 + (col + 0.5) * dx,  y = y0 - (row + 0.5) * dy   (x0, y0: north-west corner)
// in `crs` (GIS axis order; degrees for geographic CRS).
struct GeoRaster {
  std::string crs;
  double x0 = 0, y0 = 0, dx = 1, dy = 1;
  int cols = 0, rows = 0;
  std::vector<float> values;  // row-major, north row first
  double nodata = -32768.0;
};

// Writes a Float32 GeoTIFF (deflate, tiled). Throws InputError naming the file on failure.
void WriteGeoTiff(const GeoRaster& raster, const std::filesystem::path& path);

// Fills a raster over the map box [xmin, xmax] x [ymin, ymax] of the georeference's CRS with
// the ellipsoidal height of a surface given in ENU (z = surface(x, y)): each post's height h
// solves EnuZ(E, N, h) = surface(EnuXY(E, N, h)). The map -> ENU mapping is exact at nodes
// every 16 posts and interpolated bilinearly between them (error far below a millimetre).
GeoRaster SampleSurfaceInMapCrs(const geo::Georeference& georef, double xmin, double ymin,
                                double xmax, double ymax, double cell,
                                const HeightFunction& surface, Progress& progress);

}  // namespace aerotri::synth
