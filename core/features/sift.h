#pragma once
// SIFT features (OpenCV cv::SIFT) with tiled extraction for huge aerial images.
//
// Tiling: an image larger than tile_size in either dimension is cut into a grid of "cores" that
// partition it; each tile reads its core plus tile_overlap pixels on every side (clipped at the
// image border) through GDAL RasterIO windows, so neither the image nor its scale space is ever
// held whole in memory. A keypoint is kept only by the tile whose core contains
// it, which removes the duplicates in the overlaps; exact duplicates (same position, size and
// angle) are removed afterwards. Keypoints whose descriptor window (radius ~5.3 x size) reaches
// past the overlap are computed on a window that OpenCV pads by reflection: features up to size
// tile_overlap / 5.3 are identical to whole-image extraction, larger ones approximately so.
//
// Per-tile caps: with max_features > 0 each tile keeps at most its area share of max_features
// (times tile_cap_factor) by response, so texture-rich corners cannot starve the rest of the
// image; the image total is then capped at max_features, strongest first.
//
// Descriptors are stored as uint8 (core/store): the float descriptor is normalised to a unit
// vector (L2: OpenCV's SIFT descriptor / its L2 norm; RootSIFT: sqrt of the L1-normalised
// descriptor, which is unit in L2 by construction), then uint8 = saturate(round(512 * u)).
// Distances between stored descriptors divided by 512 are therefore distances between unit
// vectors, the scale on which the matchers' absolute (0.5) and ratio (0.6) tests are defined.
// Components above 255/512 = 0.498 saturate; after SIFT's 0.2 clipping this does not occur for
// L2 and is rare for RootSIFT.
//
// Threads: the tiles of all images are the work items (handed out image by image), so every
// thread stays busy to the end of the stage, also for a single huge image. The result does not
// depend on the thread count: each tile's features are a function of its pixels, and an image's
// features are merged from its tiles in a total order.
//
// Memory: a thread holds one tile at a time. OpenCV's scale space of a tile of edge T (2x
// upsampled first octave: (n_octave_layers + 3) Gaussian and (n_octave_layers + 2) DoG float
// images of 2T x 2T, the other octaves a third of that again, plus the gradient of the
// descriptors) is about 4 * 4T^2 * (2 n_octave_layers + 5) * 4/3 bytes: at tile_size 1536 and
// 3 layers 0.55 GB. That is the peak per thread, independent of the image size; add the
// features of the images in flight (~150 bytes per keypoint) and GDAL's block cache. Measured
// by bench_features (tests/bench, label bench) on a 14,000 x 9,700 grey GeoTIFF at the
// defaults: peak RSS of the whole process 640 MB with 1 thread, 1306 MB with 2 (2026-12-17).
//
// Pixel convention: (0,0) is the centre of the top-left pixel (as OpenCV reports keypoints).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/store/workspace.h"  // FeatureSet, Keypoint (the stored value types)
#include "core/util/progress.h"

namespace aerotri {

enum class DescriptorNormalization {
  kL2,      // unit L2 norm of OpenCV's SIFT descriptor
  kL1Root,  // RootSIFT (Arandjelovic & Zisserman 2012)
};

struct SiftOptions {
  // OpenCV contrastThreshold (divided by n_octave_layers inside OpenCV); lower -> more features.
  double contrast_threshold = 0.02;
  // OpenCV edgeThreshold: larger keeps more edge-like features.
  double edge_threshold = 10.0;
  int n_octave_layers = 3;  // scales per octave (Lowe: 3)
  double sigma = 1.6;       // Gaussian sigma of octave 0, pixels
  // Maximum keypoints per image, strongest response first; 0 = unlimited. 30,000 leaves room
  // above the ~20,000 that guided matching is benchmarked at (issue 6): at 20,000 the per-tile
  // caps of the texture-rich tiles cut images just below it.
  int max_features = 30000;
  // Each tile keeps at most tile_cap_factor x its area share of max_features (>= 1).
  double tile_cap_factor = 1.5;
  // Keep keypoints with min_scale_px <= KeyPoint::size <= max_scale_px (pixels; 0 = no bound).
  double min_scale_px = 0.0;
  double max_scale_px = 0.0;
  // Tile edge length including the overlap, pixels; images up to this size are one tile.
  int tile_size = 1536;
  int tile_overlap = 96;  // pixels read beyond each side of a tile's core
  DescriptorNormalization normalization = DescriptorNormalization::kL2;
  // Worker threads for extraction (tiles of all images shared among them); 0 = hardware
  // concurrency. The output does not depend on it.
  int num_threads = 0;

  std::vector<std::string> Check() const;
  // Stable hash of every field that changes the output (not num_threads); stored with the
  // features so extraction is incremental.
  std::string Hash() const;
};

// An 8-bit grey image in memory (row-major, stride in bytes), not owned.
struct GrayImageView {
  const uint8_t* data = nullptr;
  int width = 0, height = 0;
  size_t stride = 0;
};

// In-memory extraction with exactly the same tiling as for files (used by tests and small
// images). Checks progress for cancellation between tiles.
FeatureSet ExtractSift(const GrayImageView& image, const SiftOptions& options,
                       Progress& progress = Progress::Null());

// Reads the image through GDAL tile windows (any GDAL raster: TIFF, JPEG, ...; RGB is
// converted to grey with Rec. 601 weights; 16-bit and float data are scaled linearly from the
// band's min..max to 0..255). Throws InputError naming the file if it cannot be read.
// width/height receive the image size when non-null. Tiles in parallel (options.num_threads).
FeatureSet ExtractSiftFromFile(const std::filesystem::path& path, const SiftOptions& options,
                               Progress& progress = Progress::Null(), int* width = nullptr,
                               int* height = nullptr);

// The grey levels extraction sees in a window of the image: grey = round(sum_b w_b * 255 *
// (v_b - min_b) / (max_b - min_b)) in double precision (w = Rec. 601 for RGB, 1 for grey; Byte
// bands have min 0 and max 255 and are read 8-bit through tables), row-major, width x height.
// Throws InputError naming the file if it cannot be read or the window leaves the image.
std::vector<uint8_t> ReadGray(const std::filesystem::path& path, int x, int y, int width,
                              int height);

struct ImageToExtract {
  std::string name;            // image name (progress messages; the caller's key)
  std::filesystem::path path;  // file on disk
};

// One image's features as ExtractSiftFiles hands them over.
struct ExtractedImage {
  int width = 0, height = 0;
  FeatureSet features;
};

// Extracts every image in parallel (options.num_threads tiles at a time) and calls
// sink(i, image) for images[i] in input order, whatever order the workers finish in (a store
// that numbers images as they come thus numbers them in input order, independent of thread
// timing). The sink is called under a lock, from the worker threads. One progress report per
// image. On cancellation or error the workers stop, the sink sees no further image, and the
// exception propagates (Cancelled, InputError naming the image file). The store of the
// features stage is pipeline::ExtractFeatures (core/pipeline/feature_store.h).
void ExtractSiftFiles(const std::vector<ImageToExtract>& images, const SiftOptions& options,
                      Progress& progress,
                      const std::function<void(size_t index, ExtractedImage&& image)>& sink);

// Converts one float SIFT descriptor (128 values) to the stored uint8 form.
void QuantizeDescriptor(const float* descriptor, DescriptorNormalization normalization,
                        uint8_t* out);

}  // namespace aerotri
