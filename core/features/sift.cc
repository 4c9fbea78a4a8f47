#include "core/features/sift.h"

#include <gdal_priv.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "core/util/error.h"

namespace aerotri {
namespace {

struct Tile {
  cv::Rect core;  // pixels owned by this tile
  cv::Rect read;  // core + overlap, clipped to the image
};

constexpr int kAlign = 64;

std::vector<Tile> MakeTiles(int width, int height, const SiftOptions& o) {
  std::vector<Tile> tiles;
  if (width <= o.tile_size && height <= o.tile_size) {
    tiles.push_back({cv::Rect(0, 0, width, height), cv::Rect(0, 0, width, height)});
    return tiles;
  }
  const int core = o.tile_size - 2 * o.tile_overlap;
  const int nx = (width + core - 1) / core, ny = (height + core - 1) / core;
  // Equal-sized cores (the last ones are not slivers).
  for (int j = 0; j < ny; ++j) {
    const int y0 = static_cast<int>(static_cast<long long>(height) * j / ny);
    const int y1 = static_cast<int>(static_cast<long long>(height) * (j + 1) / ny);
    for (int i = 0; i < nx; ++i) {
      const int x0 = static_cast<int>(static_cast<long long>(width) * i / nx);
      const int x1 = static_cast<int>(static_cast<long long>(width) * (i + 1) / nx);
      const cv::Rect c(x0, y0, x1 - x0, y1 - y0);
      // Read origins on a multiple of kAlign keep every octave's sampling grid (stride 2^o)
      // aligned with the whole image's, so the tile pyramid equals the image pyramid there.
      const int rx0 = std::max(0, (x0 - o.tile_overlap) / kAlign * kAlign);
      const int ry0 = std::max(0, (y0 - o.tile_overlap) / kAlign * kAlign);
      const int rx1 = std::min(width, x1 + o.tile_overlap),
                ry1 = std::min(height, y1 + o.tile_overlap);
      tiles.push_back({c, cv::Rect(rx0, ry0, rx1 - rx0, ry1 - ry0)});
    }
  }
  return tiles;
}

struct RawFeature {
  cv::KeyPoint kp;
  uint8_t desc[kDescriptorDim];
};

// A total order on features: position, size, angle, response, octave, descriptor. OpenCV's
// SIFT gathers its keypoints from per-thread lists, so their order (and the order of equal
// keys) can change from run to run; every sort and cap below breaks ties with this order so
// that the kept features and their indices depend only on the image.
bool PositionLess(const RawFeature& a, const RawFeature& b) {
  if (a.kp.pt.y != b.kp.pt.y) return a.kp.pt.y < b.kp.pt.y;
  if (a.kp.pt.x != b.kp.pt.x) return a.kp.pt.x < b.kp.pt.x;
  if (a.kp.size != b.kp.size) return a.kp.size < b.kp.size;
  if (a.kp.angle != b.kp.angle) return a.kp.angle < b.kp.angle;
  if (a.kp.response != b.kp.response) return a.kp.response > b.kp.response;
  if (a.kp.octave != b.kp.octave) return a.kp.octave < b.kp.octave;
  return std::lexicographical_compare(a.desc, a.desc + kDescriptorDim, b.desc,
                                      b.desc + kDescriptorDim);
}

// Strongest first; equal responses in PositionLess order.
bool StrongerFirst(const RawFeature& a, const RawFeature& b) {
  if (a.kp.response != b.kp.response) return a.kp.response > b.kp.response;
  return PositionLess(a, b);
}

// The features of one tile: OpenCV SIFT on its read window, moved to image coordinates, kept
// when the core owns them and they pass the scale filter, capped at the tile's share.
std::vector<RawFeature> ExtractTile(const cv::Mat& pixels, const Tile& tile, double image_area,
                                    const SiftOptions& o) {
  int cap = 0;
  if (o.max_features > 0) {
    cap = static_cast<int>(
        std::ceil(o.max_features * o.tile_cap_factor * tile.core.area() / image_area));
    cap = std::max(cap, 1);
  }
  // OpenCV's own cap counts the overlap too; ask for more and cap on the core below.
  const int cv_cap = cap ? static_cast<int>(std::ceil(cap * static_cast<double>(tile.read.area()) /
                                                      tile.core.area()))
                         : 0;
  // OpenCV doubles the image with pixel-centre aligned bilinear interpolation and then
  // decimates (even pixels), so every keypoint it returns lies a quarter pixel right of and
  // below the feature (opencv/opencv#23123): measured +0.25 px on both axes for Gaussian
  // blobs at known positions in octaves -1 and 0, +0.24 in octave 1. Left in, the offset is
  // the same in every image, looks like a principal-point shift of the ties against the
  // control points' clicks, and turns into camera tilts of opposite sign in strips flown in
  // opposite directions: on the demo at scale 0.08, 0.01 deg per strip and a vertical CP
  // RMSE 1.5x the predicted one. (test_features: KeypointsHaveNoPositionBias.)
  constexpr float kPyramidOffsetPx = 0.25f;
  auto sift = cv::SIFT::create(cv_cap, o.n_octave_layers, o.contrast_threshold, o.edge_threshold,
                               o.sigma, CV_32F);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  sift->detectAndCompute(pixels, cv::noArray(), kps, desc);
  std::vector<RawFeature> kept;
  kept.reserve(kps.size());
  for (size_t k = 0; k < kps.size(); ++k) {
    cv::KeyPoint kp = kps[k];
    kp.pt.x += static_cast<float>(tile.read.x) - kPyramidOffsetPx;
    kp.pt.y += static_cast<float>(tile.read.y) - kPyramidOffsetPx;
    // Core ownership: pixel centres of the core span [x0 - 0.5, x1 - 0.5).
    if (kp.pt.x < tile.core.x - 0.5f || kp.pt.x >= tile.core.x + tile.core.width - 0.5f ||
        kp.pt.y < tile.core.y - 0.5f || kp.pt.y >= tile.core.y + tile.core.height - 0.5f)
      continue;
    if (o.min_scale_px > 0 && kp.size < o.min_scale_px) continue;
    if (o.max_scale_px > 0 && kp.size > o.max_scale_px) continue;
    RawFeature f;
    f.kp = kp;
    QuantizeDescriptor(desc.ptr<float>(static_cast<int>(k)), o.normalization, f.desc);
    kept.push_back(f);
  }
  if (cap > 0 && static_cast<int>(kept.size()) > cap) {
    std::nth_element(kept.begin(), kept.begin() + cap, kept.end(), StrongerFirst);
    kept.resize(cap);
  }
  return kept;
}

// The image's features from its tiles' (in any order: the result is sorted by a total order).
FeatureSet MergeTiles(std::vector<std::vector<RawFeature>>& per_tile, const SiftOptions& o) {
  std::vector<RawFeature> all;
  size_t n = 0;
  for (const auto& t : per_tile) n += t.size();
  all.reserve(n);
  for (auto& t : per_tile) {
    all.insert(all.end(), t.begin(), t.end());
    std::vector<RawFeature>().swap(t);
  }
  // De-duplicate exact repeats (OpenCV keeps one keypoint per orientation peak; repeats of the
  // same position, size and angle can come from tile seams with rounding).
  std::sort(all.begin(), all.end(), PositionLess);
  all.erase(std::unique(all.begin(), all.end(),
                        [](const RawFeature& a, const RawFeature& b) {
                          return std::abs(a.kp.pt.x - b.kp.pt.x) < 1e-3f &&
                                 std::abs(a.kp.pt.y - b.kp.pt.y) < 1e-3f &&
                                 std::abs(a.kp.size - b.kp.size) < 1e-3f &&
                                 std::abs(a.kp.angle - b.kp.angle) < 1e-2f;
                        }),
            all.end());
  if (o.max_features > 0 && static_cast<int>(all.size()) > o.max_features) {
    std::stable_sort(all.begin(), all.end(), [](const RawFeature& a, const RawFeature& b) {
      return a.kp.response > b.kp.response;
    });
    all.resize(o.max_features);
  }
  FeatureSet out;
  out.keypoints.reserve(all.size());
  out.descriptors.reserve(all.size() * kDescriptorDim);
  for (const RawFeature& f : all) out.Add({f.kp.pt.x, f.kp.pt.y, f.kp.size, f.kp.angle}, f.desc);
  return out;
}

size_t ThreadCount(const SiftOptions& o, size_t items) {
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return std::max<size_t>(
      1, std::min<size_t>(items, o.num_threads > 0 ? static_cast<size_t>(o.num_threads) : hw));
}

// Runs work(item, worker) for items 0..n-1 on `threads` workers (the caller is worker 0),
// items handed out in increasing order. The first exception stops the hand-out and is rethrown
// after every worker returned.
void RunParallel(size_t n, size_t threads, const std::function<void(size_t, size_t)>& work) {
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex error_mutex;
  std::exception_ptr error;
  auto worker = [&](size_t w) {
    for (;;) {
      const size_t i = next++;
      if (i >= n || failed) return;
      try {
        work(i, w);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (size_t t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

// In-memory extraction: tiles in parallel (options.num_threads), one progress report per tile.
FeatureSet ExtractTiled(const cv::Mat& whole, const SiftOptions& o, Progress& progress) {
  const auto problems = o.Check();
  if (!problems.empty()) throw InputError("SIFT options: " + problems.front());
  const auto tiles = MakeTiles(whole.cols, whole.rows, o);
  const double image_area = static_cast<double>(whole.cols) * whole.rows;
  std::vector<std::vector<RawFeature>> per_tile(tiles.size());
  std::atomic<size_t> done{0};
  RunParallel(tiles.size(), ThreadCount(o, tiles.size()), [&](size_t t, size_t) {
    progress.ThrowIfCancelled();
    per_tile[t] = ExtractTile(whole(tiles[t].read).clone(), tiles[t], image_area, o);
    progress.Report(static_cast<double>(++done) / tiles.size(), "SIFT tiles");
  });
  return MergeTiles(per_tile, o);
}

void RegisterGdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

struct GdalCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using GdalHandle = std::unique_ptr<GDALDataset, GdalCloser>;

GdalHandle OpenRaster(const std::filesystem::path& path) {
  RegisterGdal();
  CPLPushErrorHandler(CPLQuietErrorHandler);
  GdalHandle ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  CPLPopErrorHandler();
  if (!ds)
    throw InputError(Location{path.string(), 0, "image"},
                     std::string("cannot read image: ") + CPLGetLastErrorMsg());
  return ds;
}

// What the grey conversion of one image needs (probed once, shared by the threads reading it):
// grey = round(sum_b factor_b * (value_b - min_b)), factor_b = weight_b * (255 / range_b), in
// double; for Byte bands min_b = 0 and range_b = 255, so factor_b = weight_b exactly.
struct GrayConversion {
  std::filesystem::path path;
  int width = 0, height = 0;
  int nbands = 1;     // grey, grey+alpha: band 1; RGB(A): bands 1..3
  bool bytes = true;  // every used band is Byte: read 8-bit, convert through tables
  double min[3] = {0, 0, 0};
  double factor[3] = {1, 1, 1};
};

GrayConversion ProbeGray(const std::filesystem::path& path) {
  const GdalHandle ds = OpenRaster(path);
  GrayConversion c;
  c.path = path;
  c.width = ds->GetRasterXSize();
  c.height = ds->GetRasterYSize();
  const int bands = ds->GetRasterCount();
  if (bands < 1) throw InputError(Location{path.string(), 0, "image"}, "image has no raster bands");
  c.nbands = bands >= 3 ? 3 : 1;
  static const double kWeights[3] = {0.299, 0.587, 0.114};
  for (int b = 0; b < c.nbands; ++b) {
    GDALRasterBand* band = ds->GetRasterBand(b + 1);
    double minmax[2] = {0, 255};
    if (band->GetRasterDataType() != GDT_Byte) {
      if (band->ComputeRasterMinMax(TRUE, minmax) != CE_None)
        throw InputError(Location{path.string(), 0, "band " + std::to_string(b + 1)},
                         "cannot compute the value range");
      c.bytes = false;
    }
    c.min[b] = minmax[0];
    c.factor[b] =
        (c.nbands == 3 ? kWeights[b] : 1.0) * (255.0 / std::max(minmax[1] - minmax[0], 1e-12));
  }
  return c;
}

uint8_t RoundGray(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// Reads windows of one raster as 8-bit grey: all bands in one RasterIO call (pixel-interleaved
// buffer, so a pixel-interleaved file decodes each block once per read), 8-bit without floats
// when the bands are Byte. One reader per thread (a GDAL dataset is not thread-safe).
class GdalGrayReader {
 public:
  explicit GdalGrayReader(const GrayConversion& c) : c_(c), ds_(OpenRaster(c.path)) {
    if (c_.bytes)
      for (int b = 0; b < c_.nbands; ++b)
        for (int v = 0; v < 256; ++v) lut_[b][v] = c_.factor[b] * v;
  }

  cv::Mat Read(const cv::Rect& w) const {
    cv::Mat out(w.height, w.width, CV_8U);
    const int nb = c_.nbands;
    int band_map[3] = {1, 2, 3};
    const size_t n = static_cast<size_t>(w.area()) * nb;
    const GDALDataType type = c_.bytes ? GDT_Byte : GDT_Float64;
    const int bytes_per_value = c_.bytes ? 1 : 8;
    buffer_.resize(n * bytes_per_value);
    if (ds_->RasterIO(GF_Read, w.x, w.y, w.width, w.height, buffer_.data(), w.width, w.height, type,
                      nb, band_map, static_cast<GSpacing>(nb) * bytes_per_value,
                      static_cast<GSpacing>(w.width) * nb * bytes_per_value, bytes_per_value,
                      nullptr) != CE_None)
      throw InputError(Location{c_.path.string(), 0, "image"},
                       std::string("read error: ") + CPLGetLastErrorMsg());
    for (int y = 0; y < w.height; ++y) {
      uint8_t* row = out.ptr<uint8_t>(y);
      const size_t base = static_cast<size_t>(y) * w.width * nb;
      if (c_.bytes && nb == 1) {
        std::copy_n(buffer_.data() + base, w.width, row);
      } else if (c_.bytes) {
        const uint8_t* p = buffer_.data() + base;
        for (int x = 0; x < w.width; ++x, p += 3)
          row[x] = RoundGray(lut_[0][p[0]] + lut_[1][p[1]] + lut_[2][p[2]]);
      } else {
        const double* p = reinterpret_cast<const double*>(buffer_.data()) + base;
        for (int x = 0; x < w.width; ++x, p += nb) {
          double v = 0;
          for (int b = 0; b < nb; ++b) v += c_.factor[b] * (p[b] - c_.min[b]);
          row[x] = RoundGray(v);
        }
      }
    }
    return out;
  }

 private:
  const GrayConversion& c_;
  GdalHandle ds_;
  double lut_[3][256] = {};
  mutable std::vector<uint8_t> buffer_;
};

uint64_t Fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::vector<std::string> SiftOptions::Check() const {
  std::vector<std::string> p;
  auto add = [&p](const std::string& field, double value, const char* rule) {
    std::ostringstream s;
    s << field << " must be " << rule << " (got " << value << ")";
    p.push_back(s.str());
  };
  if (!(contrast_threshold > 0)) add("contrast_threshold", contrast_threshold, "positive");
  if (!(edge_threshold > 0)) add("edge_threshold", edge_threshold, "positive");
  if (n_octave_layers < 1) add("n_octave_layers", n_octave_layers, ">= 1");
  if (!(sigma > 0)) add("sigma", sigma, "positive");
  if (max_features < 0) add("max_features", max_features, ">= 0");
  if (!(tile_cap_factor >= 1)) add("tile_cap_factor", tile_cap_factor, ">= 1");
  if (min_scale_px < 0) add("min_scale_px", min_scale_px, ">= 0");
  if (max_scale_px < 0) add("max_scale_px", max_scale_px, ">= 0");
  if (max_scale_px > 0 && max_scale_px < min_scale_px)
    add("max_scale_px", max_scale_px, ">= min_scale_px or 0");
  if (tile_overlap < 0) add("tile_overlap", tile_overlap, ">= 0");
  if (tile_size < 2 * tile_overlap + 64) add("tile_size", tile_size, ">= 2 * tile_overlap + 64");
  if (num_threads < 0 || num_threads > 256) add("num_threads", num_threads, "in [0, 256]");
  return p;
}

std::string SiftOptions::Hash() const {
  std::ostringstream s;
  s.precision(17);
  // v2: keypoints without OpenCV's quarter-pixel pyramid offset (features stored by v1 are
  // extracted again). v3: grey levels rounded from the double-precision sum (GrayConversion),
  // not OpenCV's float scaleAdd (a grey level can differ by 1 where the sum is close to .5).
  s << "sift-v3 opencv " << CV_VERSION << ' ' << contrast_threshold << ' ' << edge_threshold << ' '
    << n_octave_layers << ' ' << sigma << ' ' << max_features << ' ' << tile_cap_factor << ' '
    << min_scale_px << ' ' << max_scale_px << ' ' << tile_size << ' ' << tile_overlap << ' '
    << static_cast<int>(normalization);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(Fnv1a(s.str())));
  return buf;
}

void QuantizeDescriptor(const float* d, DescriptorNormalization normalization, uint8_t* out) {
  float u[kDescriptorDim];
  if (normalization == DescriptorNormalization::kL2) {
    double n2 = 0;
    for (int i = 0; i < kDescriptorDim; ++i) n2 += static_cast<double>(d[i]) * d[i];
    const float inv = n2 > 0 ? static_cast<float>(1.0 / std::sqrt(n2)) : 0.f;
    for (int i = 0; i < kDescriptorDim; ++i) u[i] = d[i] * inv;
  } else {
    double n1 = 0;
    for (int i = 0; i < kDescriptorDim; ++i) n1 += std::abs(d[i]);
    const float inv = n1 > 0 ? static_cast<float>(1.0 / n1) : 0.f;
    for (int i = 0; i < kDescriptorDim; ++i) u[i] = std::sqrt(std::abs(d[i]) * inv);
  }
  for (int i = 0; i < kDescriptorDim; ++i)
    out[i] = static_cast<uint8_t>(std::clamp(std::lround(u[i] * kDescriptorScale), 0L, 255L));
}

FeatureSet ExtractSift(const GrayImageView& image, const SiftOptions& options, Progress& progress) {
  if (!image.data || image.width <= 0 || image.height <= 0)
    throw InputError("ExtractSift: empty image");
  const cv::Mat whole(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.data),
                      image.stride ? image.stride : static_cast<size_t>(image.width));
  return ExtractTiled(whole, options, progress);
}

FeatureSet ExtractSiftFromFile(const std::filesystem::path& path, const SiftOptions& options,
                               Progress& progress, int* width, int* height) {
  ExtractedImage out;
  ExtractSiftFiles({{path.filename().string(), path}}, options, progress,
                   [&out](size_t, ExtractedImage&& e) { out = std::move(e); });
  if (width) *width = out.width;
  if (height) *height = out.height;
  return std::move(out.features);
}

std::vector<uint8_t> ReadGray(const std::filesystem::path& path, int x, int y, int width,
                              int height) {
  const GrayConversion c = ProbeGray(path);
  const cv::Rect window(x, y, width, height);
  if (width <= 0 || height <= 0 || (window & cv::Rect(0, 0, c.width, c.height)) != window)
    throw InputError(Location{path.string(), 0, "image"}, "window outside the image");
  const cv::Mat m = GdalGrayReader(c).Read(window);
  return std::vector<uint8_t>(m.datastart, m.dataend);
}

void ExtractSiftFiles(const std::vector<ImageToExtract>& images, const SiftOptions& options,
                      Progress& progress,
                      const std::function<void(size_t index, ExtractedImage&& image)>& sink) {
  const auto problems = options.Check();
  if (!problems.empty()) throw InputError("feature settings: " + problems.front());
  if (images.empty()) return;
  // Probe every image (size, grey conversion; 16-bit bands scan their range here, in parallel).
  std::vector<GrayConversion> probes(images.size());
  RunParallel(images.size(), ThreadCount(options, images.size()), [&](size_t i, size_t) {
    progress.ThrowIfCancelled();
    probes[i] = ProbeGray(images[i].path);
  });
  // Every tile of every image is one work item, handed out image by image, so all threads stay
  // busy to the end of the stage and a thread holds one tile's scale space at a time.
  struct ImageWork {
    std::vector<Tile> tiles;
    std::vector<std::vector<RawFeature>> per_tile;
    std::atomic<size_t> remaining{0};
  };
  std::vector<ImageWork> work(images.size());
  std::vector<std::pair<size_t, size_t>> items;  // (image, tile)
  for (size_t i = 0; i < images.size(); ++i) {
    work[i].tiles = MakeTiles(probes[i].width, probes[i].height, options);
    work[i].per_tile.resize(work[i].tiles.size());
    work[i].remaining = work[i].tiles.size();
    for (size_t t = 0; t < work[i].tiles.size(); ++t) items.emplace_back(i, t);
  }
  const size_t nthreads = ThreadCount(options, items.size());
  std::vector<std::optional<GdalGrayReader>> readers(nthreads);  // per worker: its image
  std::vector<size_t> reader_image(nthreads, SIZE_MAX);
  // A finished image waits in `ready` until every image before it went to the sink.
  std::mutex sink_mutex;
  std::vector<std::optional<ExtractedImage>> ready(images.size());
  size_t next_sink = 0, done = 0;
  RunParallel(items.size(), nthreads, [&](size_t item, size_t w) {
    progress.ThrowIfCancelled();
    const auto [i, t] = items[item];
    if (reader_image[w] != i) {
      readers[w].reset();
      readers[w].emplace(probes[i]);
      reader_image[w] = i;
    }
    const Tile& tile = work[i].tiles[t];
    work[i].per_tile[t] =
        ExtractTile(readers[w]->Read(tile.read), tile,
                    static_cast<double>(probes[i].width) * probes[i].height, options);
    if (--work[i].remaining > 0) return;
    ExtractedImage e;
    e.width = probes[i].width;
    e.height = probes[i].height;
    e.features = MergeTiles(work[i].per_tile, options);
    const size_t count = e.features.size();
    std::lock_guard lock(sink_mutex);
    ready[i] = std::move(e);
    for (; next_sink < images.size() && ready[next_sink]; ++next_sink) {
      sink(next_sink, std::move(*ready[next_sink]));
      ready[next_sink].reset();
    }
    progress.Report(static_cast<double>(++done) / images.size(),
                    images[i].name + " (" + std::to_string(count) + " keypoints)");
  });
  progress.ThrowIfCancelled();
}

}  // namespace aerotri
