#include "core/synth/survey_io.h"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/geo/crs.h"
#include "core/util/atomic_file.h"
#include "core/util/error.h"

namespace aerotri::synth {

void WriteGeoTiff(const GeoRaster& r, const std::filesystem::path& path) {
  GDALAllRegister();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw InternalError("GDAL has no GTiff driver");
  const Location where{path.string(), 0, ""};
  char** opts = nullptr;
  opts = CSLSetNameValue(opts, "COMPRESS", "DEFLATE");
  opts = CSLSetNameValue(opts, "PREDICTOR", "3");
  opts = CSLSetNameValue(opts, "TILED", "YES");
  // Written under a temporary name and renamed when complete (atomic_file.h).
  AtomicFileReplacement file(path, ".tif");
  std::unique_ptr<GDALDataset> ds(
      driver->Create(file.temp_path().string().c_str(), r.cols, r.rows, 1, GDT_Float32, opts));
  CSLDestroy(opts);
  if (!ds) throw InputError(where, "cannot create GeoTIFF: " + std::string(CPLGetLastErrorMsg()));
  double gt[6] = {r.x0, r.dx, 0.0, r.y0, 0.0, -r.dy};
  ds->SetGeoTransform(gt);
  OGRSpatialReference srs;
  if (srs.SetFromUserInput(geo::NormalizeCrs(r.crs).c_str()) != OGRERR_NONE)
    throw InputError(where, "GDAL does not know the CRS '" + r.crs + "'");
  srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
  ds->SetSpatialRef(&srs);
  GDALRasterBand* band = ds->GetRasterBand(1);
  band->SetNoDataValue(r.nodata);
  std::vector<float> buf = r.values;
  if (band->RasterIO(GF_Write, 0, 0, r.cols, r.rows, buf.data(), r.cols, r.rows, GDT_Float32, 0,
                     0) != CE_None)
    throw InputError(where, "writing GeoTIFF failed: " + std::string(CPLGetLastErrorMsg()));
  CPLErrorReset();
  ds.reset();  // flush and close
  if (CPLGetLastErrorType() >= CE_Failure)
    throw InputError(where, "writing GeoTIFF failed: " + std::string(CPLGetLastErrorMsg()));
  file.Commit();
}

GeoRaster SampleSurfaceInMapCrs(const geo::Georeference& georef, double xmin, double ymin,
                                double xmax, double ymax, double cell,
                                const HeightFunction& surface, Progress& progress) {
  GeoRaster r;
  r.crs = georef.crs();
  r.dx = r.dy = cell;
  r.x0 = std::floor(xmin / cell) * cell;
  r.y0 = std::ceil(ymax / cell) * cell;
  r.cols = static_cast<int>(std::ceil((xmax - r.x0) / cell));
  r.rows = static_cast<int>(std::ceil((r.y0 - ymin) / cell));
  if (r.cols < 2 || r.rows < 2 || double(r.cols) * r.rows > 6e7)
    throw InputError("truth raster of " + std::to_string(r.cols) + " x " + std::to_string(r.rows) +
                     " posts is outside the supported size");
  r.values.resize(size_t(r.cols) * r.rows);

  // Exact map -> ENU at h = 0 and h = 1000 on a node grid every kStep posts.
  constexpr int kStep = 16;
  constexpr double kH = 1000.0;
  const int nc = r.cols / kStep + 2, nr = r.rows / kStep + 2;
  std::vector<Eigen::Vector3d> a(size_t(nc) * nr), b(size_t(nc) * nr);
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nc; ++i) {
      const double e = r.x0 + (i * kStep + 0.5) * cell, n = r.y0 - (j * kStep + 0.5) * cell;
      a[size_t(j) * nc + i] = georef.MapToEnu({e, n, 0.0});
      b[size_t(j) * nc + i] = georef.MapToEnu({e, n, kH});
    }
  ProgressCounter counter(progress, size_t(r.rows), "writing truth raster");
  for (int row = 0; row < r.rows; ++row) {
    if (progress.IsCancelled()) break;
    const int j = row / kStep;
    const double ay = double(row - j * kStep) / kStep;
    for (int col = 0; col < r.cols; ++col) {
      const int i = col / kStep;
      const double ax = double(col - i * kStep) / kStep;
      auto lerp = [&](const std::vector<Eigen::Vector3d>& g) {
        const Eigen::Vector3d* r0 = &g[size_t(j) * nc + i];
        const Eigen::Vector3d* r1 = r0 + nc;
        return Eigen::Vector3d((1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) +
                               ay * ((1 - ax) * r1[0] + ax * r1[1]));
      };
      const Eigen::Vector3d p0 = lerp(a), dp = (lerp(b) - p0) / kH;
      double h = surface(p0.x(), p0.y()) - p0.z();
      for (int it = 0; it < 3; ++it) {
        const Eigen::Vector3d p = p0 + h * dp;
        h += (surface(p.x(), p.y()) - p.z()) / dp.z();
      }
      r.values[size_t(row) * r.cols + col] = static_cast<float>(h);
    }
    counter.Tick();
  }
  progress.ThrowIfCancelled();
  return r;
}

}  // namespace aerotri::synth
