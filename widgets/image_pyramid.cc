#include "widgets/image_pyramid.h"

#include <gdal_priv.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <mutex>
#include <system_error>

#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::widgets {
namespace fs = std::filesystem;

namespace {

// Sources whose blocks hold more pixels than this are copied to a tiled cache file: reading a
// 256 x 256 tile from them would decode (and cache) a huge block.
constexpr long long kMaxSourceBlockPixels = 1024LL * 1024LL;
// Bumped when the cache layout changes, so old cache entries are rebuilt once.
constexpr const char* kCacheVersion = "2";

// Striped sources (blocks of whole rows) are copied too, even with few rows per strip: a
// 256 x 256 tile at full resolution would read 256 rows of the full width (56x the pixels for a
// 14430 px wide image) through every reader thread's own handle, which made the first 1:1 view
// of a striped TIFF slow. Only sources that are already tiled are read in place.
bool NeedsTiledCopy(int width, int block_x, int block_y) {
  if (static_cast<long long>(block_x) * block_y > kMaxSourceBlockPixels) return true;
  return block_x >= width && width > kTileSize;
}

// GDAL's block cache defaults to 5% of RAM, enough to hold a whole 14430 x 9420 RGB image
// while the pyramid is built. The view keeps its own bounded tile cache, so GDAL gets a small one
// unless the user set GDAL_CACHEMAX.
constexpr long long kGdalCacheBytes = 96LL << 20;

struct GdalInit {
  GdalInit() {
    GDALAllRegister();
    if (!CPLGetConfigOption("GDAL_CACHEMAX", nullptr) && GDALGetCacheMax64() > kGdalCacheBytes)
      GDALSetCacheMax64(kGdalCacheBytes);
  }
};
void EnsureGdal() {
  static GdalInit init;
}

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

DatasetPtr OpenDataset(const fs::path& path) {
  EnsureGdal();
  return DatasetPtr(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
}

// Stable-enough key for a source file version: path, size and modification time.
std::string CacheKey(const fs::path& source) {
  std::error_code ec;
  const fs::path abs = fs::absolute(source, ec);
  const auto size = fs::file_size(source, ec);
  const auto mtime = fs::last_write_time(source, ec).time_since_epoch().count();
  const std::string text = abs.string() + "|" + std::to_string(size) + "|" +
                           std::to_string(static_cast<long long>(mtime)) + "|v" + kCacheVersion;
  // FNV-1a, 64 bit: deterministic across runs and compilers (std::hash is not guaranteed to be).
  unsigned long long h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

int GdalProgress(double fraction, const char* /*message*/, void* data) {
  auto* p = static_cast<Progress*>(data);
  p->Report(fraction, "building image pyramid");
  return p->IsCancelled() ? FALSE : TRUE;
}

// Overview factors 2, 4, 8, ... until the coarsest level fits one tile.
std::vector<int> OverviewFactors(int width, int height) {
  std::vector<int> factors;
  int f = 2;
  while ((std::max(width, height) + f / 2 - 1) / (f / 2) > kTileSize) {
    factors.push_back(f);
    f *= 2;
  }
  return factors;
}

void RemoveQuietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

}  // namespace

struct ImagePyramid::Handle {
  DatasetPtr ds;
};

struct ImagePyramid::Pool {
  std::mutex mutex;
  std::vector<std::unique_ptr<Handle>> all;
  std::vector<Handle*> free;
};

ImagePyramid::~ImagePyramid() = default;

fs::path ImagePyramid::CachePath(const fs::path& source, const fs::path& cache_dir) {
  const std::string stem = source.stem().string() + "-" + CacheKey(source);
  // Which of the two forms exists decides; a fresh build picks by the source's block size.
  for (const char* ext : {".vrt", ".tif"}) {
    fs::path p = cache_dir / (stem + ext);
    std::error_code ec;
    if (fs::exists(p.string() + ".ok", ec)) return p;
  }
  DatasetPtr src = OpenDataset(source);
  int bx = 0, by = 0;
  if (src && src->GetRasterCount() > 0) src->GetRasterBand(1)->GetBlockSize(&bx, &by);
  const bool copy = src && NeedsTiledCopy(src->GetRasterXSize(), bx, by);
  return cache_dir / (stem + (copy ? ".tif" : ".vrt"));
}

std::shared_ptr<ImagePyramid> ImagePyramid::Open(const fs::path& source, const fs::path& cache_dir,
                                                 Progress& progress) {
  EnsureGdal();
  std::shared_ptr<ImagePyramid> pyr(new ImagePyramid());
  pyr->pool_ = std::make_unique<Pool>();
  std::error_code ec;
  // Absolute: the cached VRT refers to the source by this path.
  const fs::path abs_source = fs::absolute(source, ec);
  pyr->source_ = abs_source;
  {
    // GDAL's reason (thread-local) says what is wrong: truncated directory, bad header, ...
    CPLErrorReset();
    DatasetPtr src = OpenDataset(abs_source);
    if (!src || src->GetRasterCount() < 1) {
      const auto bytes = fs::file_size(abs_source, ec);
      std::string why;
      if (ec)
        why = ec.message();
      else if (bytes == 0)
        why = "the file is empty (0 bytes)";
      else
        why = "not a raster GDAL understands";
      const std::string gdal = CPLGetLastErrorMsg();
      if (!ec && bytes > 0 && !gdal.empty()) why += " (GDAL: " + gdal + ")";
      throw InputError(Location{source.string(), 0, {}}, "cannot read image: " + why);
    }
  }
  fs::create_directories(cache_dir, ec);
  if (ec)
    throw InputError(Location{cache_dir.string(), 0, {}},
                     "cannot create the pyramid cache folder: " + ec.message());

  const fs::path target = CachePath(abs_source, cache_dir);
  const fs::path ok_marker = target.string() + ".ok";
  if (fs::exists(ok_marker, ec)) {
    pyr->was_cached_ = true;
  } else {
    // Build under temporary names, then rename: a crash mid-build never leaves a cache entry
    // that looks valid.
    const fs::path tmp =
        target.parent_path() / (target.stem().string() + ".part" + target.extension().string());
    RemoveQuietly(tmp);
    RemoveQuietly(tmp.string() + ".ovr");
    DatasetPtr src = OpenDataset(abs_source);
    const bool copy = target.extension() == ".tif";
    auto copy_progress = progress.Sub(0.0, copy ? 0.4 : 0.0);
    auto ovr_progress = progress.Sub(copy ? 0.4 : 0.0, 1.0);
    {
      const char* driver_name = copy ? "GTiff" : "VRT";
      GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driver_name);
      if (!driver) throw InternalError(std::string("GDAL driver missing: ") + driver_name);
      char** options = nullptr;
      if (copy) {
        options = CSLSetNameValue(options, "TILED", "YES");
        options = CSLSetNameValue(options, "BLOCKXSIZE", "256");
        options = CSLSetNameValue(options, "BLOCKYSIZE", "256");
        options = CSLSetNameValue(options, "BIGTIFF", "IF_SAFER");
        options = CSLSetNameValue(options, "INTERLEAVE", "PIXEL");
        // As the overviews: fast deflate keeps the copy smaller than the source at little cost
        // per tile (lossless: the operator measures in these pixels).
        options = CSLSetNameValue(options, "COMPRESS", "DEFLATE");
        options = CSLSetNameValue(options, "ZLEVEL", "1");
      }
      DatasetPtr out(driver->CreateCopy(tmp.c_str(), src.get(), FALSE, options,
                                        copy ? GdalProgress : nullptr, copy_progress.get()));
      CSLDestroy(options);
      if (!out) {
        RemoveQuietly(tmp);
        progress.ThrowIfCancelled();
        throw InputError(Location{source.string(), 0, {}},
                         std::string("cannot create the image pyramid: ") + CPLGetLastErrorMsg());
      }
    }
    {
      DatasetPtr ds = OpenDataset(tmp);
      if (!ds) throw InternalError("cannot reopen pyramid file " + tmp.string());
      std::vector<int> factors = OverviewFactors(ds->GetRasterXSize(), ds->GetRasterYSize());
      if (!factors.empty()) {
        // Tiles of the overview file match our tiles; deflate halves the cache size at little cost.
        CPLSetThreadLocalConfigOption("GDAL_TIFF_OVR_BLOCKSIZE", "256");
        CPLSetThreadLocalConfigOption("COMPRESS_OVERVIEW", "DEFLATE");
        CPLSetThreadLocalConfigOption("ZLEVEL_OVERVIEW", "1");
        CPLSetThreadLocalConfigOption("INTERLEAVE_OVERVIEW", "PIXEL");
        const CPLErr err =
            ds->BuildOverviews("AVERAGE", static_cast<int>(factors.size()), factors.data(), 0,
                               nullptr, GdalProgress, ovr_progress.get(), nullptr);
        CPLSetThreadLocalConfigOption("GDAL_TIFF_OVR_BLOCKSIZE", nullptr);
        CPLSetThreadLocalConfigOption("COMPRESS_OVERVIEW", nullptr);
        CPLSetThreadLocalConfigOption("ZLEVEL_OVERVIEW", nullptr);
        CPLSetThreadLocalConfigOption("INTERLEAVE_OVERVIEW", nullptr);
        if (err != CE_None) {
          ds.reset();
          RemoveQuietly(tmp);
          RemoveQuietly(tmp.string() + ".ovr");
          progress.ThrowIfCancelled();
          throw InputError(Location{source.string(), 0, {}},
                           std::string("cannot read the pixels: ") + CPLGetLastErrorMsg());
        }
      }
    }
    fs::rename(tmp, target, ec);
    if (!ec && fs::exists(tmp.string() + ".ovr"))
      fs::rename(tmp.string() + ".ovr", target.string() + ".ovr", ec);
    if (ec)
      throw InputError(Location{target.string(), 0, {}},
                       "cannot write the pyramid cache: " + ec.message());
    std::FILE* f = std::fopen(ok_marker.c_str(), "w");
    if (f) {
      std::fputs(source.string().c_str(), f);
      std::fclose(f);
    }
    LogInfo("built image pyramid for " + source.string() + " in " + target.string());
  }
  pyr->dataset_ = target;

  // Level sizes from the actual overviews (GDAL orders them from fine to coarse).
  auto* h = pyr->Acquire();
  if (!h->ds) {
    throw InputError(Location{target.string(), 0, {}}, "cannot open the cached image pyramid");
  }
  GDALDataset* ds = h->ds.get();
  pyr->bands_ = ds->GetRasterCount() >= 3 ? 3 : 1;
  GDALRasterBand* b1 = ds->GetRasterBand(1);
  pyr->size_.push_back(QSize(ds->GetRasterXSize(), ds->GetRasterYSize()));
  for (int i = 0; i < b1->GetOverviewCount(); ++i) {
    GDALRasterBand* o = b1->GetOverview(i);
    if (o && o->GetXSize() < pyr->size_.back().width())
      pyr->size_.push_back(QSize(o->GetXSize(), o->GetYSize()));
  }
  const GDALDataType type = b1->GetRasterDataType();
  if (type != GDT_Byte) {
    // Fixed display range from the coarsest level: robust 2..98 percentiles of band 1.
    pyr->needs_scaling_ = true;
    GDALRasterBand* coarse = pyr->levels() > 1 ? b1->GetOverview(pyr->levels() - 2) : b1;
    const int w = coarse->GetXSize(), hh = coarse->GetYSize();
    std::vector<float> v(static_cast<size_t>(w) * hh);
    if (coarse->RasterIO(GF_Read, 0, 0, w, hh, v.data(), w, hh, GDT_Float32, 0, 0) == CE_None &&
        !v.empty()) {
      std::vector<float> sorted;
      sorted.reserve(v.size());
      for (float x : v)
        if (std::isfinite(x)) sorted.push_back(x);
      if (!sorted.empty()) {
        std::sort(sorted.begin(), sorted.end());
        pyr->scale_min_ = sorted[sorted.size() * 2 / 100];
        pyr->scale_max_ = sorted[std::min(sorted.size() - 1, sorted.size() * 98 / 100)];
        if (pyr->scale_max_ <= pyr->scale_min_) pyr->scale_max_ = pyr->scale_min_ + 1.0;
      }
    }
  }
  pyr->Release(h);
  return pyr;
}

ImagePyramid::Handle* ImagePyramid::Acquire() const {
  {
    std::lock_guard lock(pool_->mutex);
    if (!pool_->free.empty()) {
      Handle* h = pool_->free.back();
      pool_->free.pop_back();
      return h;
    }
  }
  auto h = std::make_unique<Handle>();
  h->ds = OpenDataset(dataset_);
  std::lock_guard lock(pool_->mutex);
  pool_->all.push_back(std::move(h));
  return pool_->all.back().get();
}

void ImagePyramid::Release(Handle* h) const {
  std::lock_guard lock(pool_->mutex);
  pool_->free.push_back(h);
}

QImage ImagePyramid::ReadTile(int level, int tx, int ty) const {
  if (level < 0 || level >= levels() || tx < 0 || ty < 0 || tx >= TilesX(level) ||
      ty >= TilesY(level))
    return {};
  const QSize ls = size_[level];
  const int x0 = tx * kTileSize, y0 = ty * kTileSize;
  const int w = std::min(kTileSize, ls.width() - x0), h = std::min(kTileSize, ls.height() - y0);
  QImage img(w, h, bands_ == 3 ? QImage::Format_RGB888 : QImage::Format_Grayscale8);
  Handle* handle = Acquire();
  bool ok = handle->ds != nullptr;
  std::vector<float> fbuf;
  for (int b = 0; ok && b < bands_; ++b) {
    GDALRasterBand* band = handle->ds->GetRasterBand(b + 1);
    if (level > 0) band = band->GetOverview(level - 1);
    if (!band) {
      ok = false;
      break;
    }
    if (!needs_scaling_) {
      ok = band->RasterIO(GF_Read, x0, y0, w, h, img.bits() + b, w, h, GDT_Byte, bands_,
                          img.bytesPerLine(), nullptr) == CE_None;
    } else {
      fbuf.resize(static_cast<size_t>(w) * h);
      ok = band->RasterIO(GF_Read, x0, y0, w, h, fbuf.data(), w, h, GDT_Float32, 0, 0, nullptr) ==
           CE_None;
      const double s = 255.0 / (scale_max_ - scale_min_);
      for (int y = 0; ok && y < h; ++y) {
        uchar* line = img.scanLine(y);
        for (int x = 0; x < w; ++x) {
          const double v = (fbuf[static_cast<size_t>(y) * w + x] - scale_min_) * s;
          line[x * bands_ + b] = static_cast<uchar>(std::clamp(v, 0.0, 255.0));
        }
      }
    }
  }
  Release(handle);
  if (!ok) {
    LogWarning("cannot read tile " + std::to_string(tx) + "," + std::to_string(ty) + " of level " +
               std::to_string(level) + " of " + source_.string());
    return {};
  }
  return img;
}

}  // namespace aerotri::widgets
