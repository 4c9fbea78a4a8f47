#pragma once
// Multi-resolution tile access to one (possibly huge) image file.
//
// An image is never read whole at full resolution. On first use the pyramid is built once and
// cached in a folder (the project's workspace/pyramids/):
//  - tiled sources (tiled TIFF with tiles of at most 1 Mpixel) are referenced through a GDAL VRT
//    in the cache folder, and the reduced levels are GDAL overviews in the VRT's external .ovr
//    file (the source file is never written to);
//  - all other sources (striped TIFF, also with strips of a few rows; one compressed strip for
//    the whole image; PNG, JPEG) are first copied, in row bands, to a tiled, deflate-compressed
//    GeoTIFF in the cache folder (level 0 tiled, so a 1:1 tile reads only its own pixels), which
//    then gets overviews.
// Later opens find the cached files (keyed by the source path, size and modification time) and
// start in milliseconds.
//
// Levels: 0 = full resolution; level l is about 2^-l of it, down to a level that fits in one
// 256 x 256 tile. Level l spans the same image area as level 0: pixel i of level l covers the
// full-resolution edge coordinates [i * W / W_l, (i + 1) * W / W_l].
//
// Pixel data: 8-bit grey or RGB (the first three bands); 16-bit and float bands are scaled to
// 8 bit by a fixed range found on the coarsest level (2nd..98th percentile).
//
// Thread safety: ReadTile() may be called from several threads at once (each call takes a
// private GDAL handle from a small pool). Build/Open are blocking and report to Progress.

#include <QImage>
#include <QSize>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/util/progress.h"

namespace aerotri {
namespace widgets {

inline constexpr int kTileSize = 256;  // pixels per tile side at every level

class ImagePyramid {
 public:
  ~ImagePyramid();
  ImagePyramid(const ImagePyramid&) = delete;
  ImagePyramid& operator=(const ImagePyramid&) = delete;

  // Opens the pyramid of `source`, building it in `cache_dir` (created if needed) unless a
  // valid cached one exists. Throws aerotri::InputError naming the file if it cannot be read,
  // aerotri::Cancelled if the progress is cancelled while building.
  static std::shared_ptr<ImagePyramid> Open(const std::filesystem::path& source,
                                            const std::filesystem::path& cache_dir,
                                            Progress& progress);
  // The cache file Open() would use (for tests and "clear cache").
  static std::filesystem::path CachePath(const std::filesystem::path& source,
                                         const std::filesystem::path& cache_dir);

  const std::filesystem::path& source() const { return source_; }
  int width() const { return size_[0].width(); }    // full resolution, pixels
  int height() const { return size_[0].height(); }  // full resolution, pixels
  int levels() const { return static_cast<int>(size_.size()); }
  QSize LevelSize(int level) const { return size_.at(level); }
  int TilesX(int level) const { return (size_.at(level).width() + kTileSize - 1) / kTileSize; }
  int TilesY(int level) const { return (size_.at(level).height() + kTileSize - 1) / kTileSize; }
  int bands() const { return bands_; }  // 1 (grey) or 3 (RGB) in the returned tiles
  // True if Open() found the cache (no build was needed).
  bool was_cached() const { return was_cached_; }

  // Reads tile (tx, ty) of a level: QImage::Format_Grayscale8 or Format_RGB888, at most
  // kTileSize x kTileSize (edge tiles are smaller). A null QImage on a read error (logged).
  QImage ReadTile(int level, int tx, int ty) const;

 private:
  ImagePyramid() = default;
  struct Handle;
  Handle* Acquire() const;
  void Release(Handle* h) const;

  std::filesystem::path source_;
  std::filesystem::path dataset_;  // what we read: VRT or tiled copy (with overviews)
  std::vector<QSize> size_;        // per level
  int bands_ = 1;
  bool was_cached_ = false;
  double scale_min_ = 0.0, scale_max_ = 255.0;  // for non-8-bit data
  bool needs_scaling_ = false;
  struct Pool;
  std::unique_ptr<Pool> pool_;
};

}  // namespace widgets
}  // namespace aerotri
