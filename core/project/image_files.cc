// Image file discovery and header-only size reading (GDAL).

#include <gdal_priv.h>

#include <algorithm>
#include <mutex>

#include "core/project/importers.h"
#include "core/util/error.h"
#include "core/util/strings.h"

namespace aerotri {

namespace fs = std::filesystem;

ImageSize ReadImageSize(const fs::path& image) {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
  if (!fs::exists(image)) throw InputError(Location{image.string(), 0, ""}, "file not found");
  // GDALOpen reads the header only; pixels are never touched. Errors are captured, not printed.
  CPLPushErrorHandler(CPLQuietErrorHandler);
  CPLErrorReset();
  GDALDatasetH ds =
      GDALOpenEx(image.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  const std::string gdal_message = CPLGetLastErrorMsg();
  CPLPopErrorHandler();
  if (!ds)
    throw InputError(Location{image.string(), 0, ""},
                     "not a readable image" + (gdal_message.empty() ? "" : ": " + gdal_message));
  ImageSize s{GDALGetRasterXSize(ds), GDALGetRasterYSize(ds)};
  GDALClose(ds);
  if (s.width <= 0 || s.height <= 0)
    throw InputError(Location{image.string(), 0, ""}, "image has no pixels");
  return s;
}

std::vector<fs::path> ListImageFiles(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(Location{dir.string(), 0, ""}, "not a folder");
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = ToLower(entry.path().extension().string());
    if (ext == ".tif" || ext == ".tiff" || ext == ".jpg" || ext == ".jpeg" || ext == ".png")
      out.push_back(entry.path());
  }
  if (ec) throw InputError(Location{dir.string(), 0, ""}, "cannot list folder: " + ec.message());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace aerotri
