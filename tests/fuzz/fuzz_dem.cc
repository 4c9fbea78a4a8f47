// Fuzz harness: DEM files (core/dem/raster.cc ReadDemInfo, LoadDem, CheckDemCoverage) through
// GDAL /vsimem/ files. The first byte picks the format and the stated vertical datum:
//   format (byte & 3): 0 SRTM .hgt (1201 x 1201 samples, big-endian int16, filled by repeating
//     the rest of the input: the driver takes only that size, so the samples are fuzzed, with
//     their voids and the plane continuation), 1 GeoTIFF (the rest is the file), 2 ESRI ASCII
//     grid with a geographic .prj, 3 ESRI ASCII grid with a UTM 32N .prj;
//   vertical ((byte >> 2) % 3): not stated, egm96, ellipsoidal.
// When the header reads, the DEM is loaded over a 400 m box at its centre and the coverage of
// three points is checked, as `new`/`check`/`run` do.
#include <cpl_vsi.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "core/dem/raster.h"
#include "core/geo/geodesy.h"
#include "core/util/progress.h"
#include "tests/fuzz/fuzz_support.h"

using namespace aerotri;
using namespace aerotri::dem;

namespace {

constexpr int kHgtSize = 1201;

const char kWgs84Prj[] =
    "GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\",SPHEROID[\"WGS_1984\",6378137.0,"
    "298.257223563]],PRIMEM[\"Greenwich\",0.0],UNIT[\"Degree\",0.0174532925199433]]";
const char kUtm32Prj[] =
    "PROJCS[\"WGS_1984_UTM_Zone_32N\",GEOGCS[\"GCS_WGS_1984\",DATUM[\"D_WGS_1984\","
    "SPHEROID[\"WGS_1984\",6378137.0,298.257223563]],PRIMEM[\"Greenwich\",0.0],"
    "UNIT[\"Degree\",0.0174532925199433]],PROJECTION[\"Transverse_Mercator\"],"
    "PARAMETER[\"False_Easting\",500000.0],PARAMETER[\"False_Northing\",0.0],"
    "PARAMETER[\"Central_Meridian\",9.0],PARAMETER[\"Scale_Factor\",0.9996],"
    "PARAMETER[\"Latitude_Of_Origin\",0.0],UNIT[\"Meter\",1.0]]";

void WriteVsimem(const std::string& path, const void* data, size_t size) {
  VSILFILE* f = VSIFOpenL(path.c_str(), "wb");
  if (!f) return;
  VSIFWriteL(data, 1, size, f);
  VSIFCloseL(f);
}

// Latitude and longitude of the raster's centre, when GDAL can say (the harness's own reading,
// independent of raster.cc).
std::optional<geo::Geodetic> CentreOf(const std::string& path) {
  GDALDatasetH ds =
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (!ds) return std::nullopt;
  std::optional<geo::Geodetic> out;
  double gt[6];
  OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
  if (GDALGetGeoTransform(ds, gt) == CE_None && srs) {
    double x = gt[0] + 0.5 * GDALGetRasterXSize(ds) * gt[1];
    double y = gt[3] + 0.5 * GDALGetRasterYSize(ds) * gt[5];
    OGRSpatialReferenceH wgs84 = OSRNewSpatialReference(nullptr);
    OSRImportFromEPSG(wgs84, 4326);
    OSRSetAxisMappingStrategy(wgs84, OAMS_TRADITIONAL_GIS_ORDER);
    OGRSpatialReferenceH native = OSRClone(srs);
    OSRSetAxisMappingStrategy(native, OAMS_TRADITIONAL_GIS_ORDER);
    OGRCoordinateTransformationH ct = OCTNewCoordinateTransformation(native, wgs84);
    if (ct && OCTTransform(ct, 1, &x, &y, nullptr) && std::isfinite(x) && std::isfinite(y) &&
        std::abs(y) < 85.0 && std::abs(x) <= 180.0)
      out = geo::Geodetic{y, x, 0.0};
    if (ct) OCTDestroyCoordinateTransformation(ct);
    OSRDestroySpatialReference(native);
    OSRDestroySpatialReference(wgs84);
  }
  GDALClose(ds);
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool init = [] {
    fuzz::QuietLog();
    GDALAllRegister();
    CPLSetErrorHandler(CPLQuietErrorHandler);
    return true;
  }();
  (void)init;
  if (size < 1) return 0;
  const int format = data[0] & 3;
  const int v = (data[0] >> 2) % 3;
  const std::optional<VerticalDatum> vertical =
      v == 0 ? std::nullopt
             : std::optional<VerticalDatum>(v == 1 ? VerticalDatum::kEgm96
                                                   : VerticalDatum::kEllipsoidal);
  const uint8_t* body = data + 1;
  const size_t n = size - 1;
  std::string path;
  std::vector<std::string> files;
  if (format == 0) {
    static std::vector<uint8_t> hgt(size_t(kHgtSize) * kHgtSize * 2);
    // Tile the input over the samples (doubling copies).
    size_t filled = std::min(n, hgt.size());
    std::memcpy(hgt.data(), body, filled);
    if (filled == 0) {
      hgt[0] = 0;
      filled = 1;
    }
    while (filled < hgt.size()) {
      const size_t k = std::min(filled, hgt.size() - filled);
      std::memcpy(hgt.data() + filled, hgt.data(), k);
      filled += k;
    }
    path = "/vsimem/fuzz_dem/N47E011.hgt";
    WriteVsimem(path, hgt.data(), hgt.size());
    files.push_back(path);
  } else if (format == 1) {
    path = "/vsimem/fuzz_dem/dem.tif";
    WriteVsimem(path, body, n);
    files.push_back(path);
  } else {
    path = "/vsimem/fuzz_dem/dem.asc";
    WriteVsimem(path, body, n);
    const char* prj = format == 2 ? kWgs84Prj : kUtm32Prj;
    WriteVsimem("/vsimem/fuzz_dem/dem.prj", prj, std::strlen(prj));
    files = {path, "/vsimem/fuzz_dem/dem.prj"};
  }

  bool header_ok = false;
  fuzz::ExpectInputError([&] {
    ReadDemInfo(path);
    header_ok = true;
  });
  if (header_ok) {
    if (const auto centre = CentreOf(path)) {
      const geo::LocalFrame frame(*centre);
      DemLoadOptions options;
      options.margin_m = 50.0;
      options.max_nodes = 200'000;
      options.log_plane = false;
      fuzz::ExpectInputError([&] {
        LoadDem(path, vertical, frame,
                EnuBox(Eigen::Vector2d(-200, -200), Eigen::Vector2d(200, 200)), options,
                Progress::Null());
      });
      fuzz::ExpectInputError([&] {
        CheckDemCoverage(path, frame, {{0, 0, 0}, {150, -150, 0}, {-20000, 0, 0}}, vertical);
      });
    }
  }
  for (const std::string& f : files) VSIUnlink(f.c_str());
  return 0;
}
