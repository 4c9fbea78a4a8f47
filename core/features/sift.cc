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

using TileReader = std::function<cv::Mat(const cv::Rect& window)>;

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

FeatureSet ExtractTiled(int width, int height, const TileReader& read, const SiftOptions& o,
                        Progress& progress) {
  const auto problems = o.Check();
  if (!problems.empty()) throw InputError("SIFT options: " + problems.front());
  const auto tiles = MakeTiles(width, height, o);
  const double image_area = static_cast<double>(width) * height;
  std::vector<RawFeature> all;
  for (size_t t = 0; t < tiles.size(); ++t) {
    progress.ThrowIfCancelled();
    const Tile& tile = tiles[t];
    int cap = 0;
    if (o.max_features > 0) {
      cap = static_cast<int>(
          std::ceil(o.max_features * o.tile_cap_factor * tile.core.area() / image_area));
      cap = std::max(cap, 1);
    }
    // OpenCV's own cap counts the overlap too; ask for more and cap on the core below.
    const int cv_cap = cap ? static_cast<int>(std::ceil(
                                 cap * static_cast<double>(tile.read.area()) / tile.core.area()))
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
    const cv::Mat pixels = read(tile.read);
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
    all.insert(all.end(), kept.begin(), kept.end());
    progress.Report(static_cast<double>(t + 1) / tiles.size(), "SIFT tiles");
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

void RegisterGdal() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

// Reads windows of a GDAL raster as 8-bit grey.
class GdalGrayReader {
 public:
  explicit GdalGrayReader(const std::filesystem::path& path) : path_(path) {
    RegisterGdal();
    CPLPushErrorHandler(CPLQuietErrorHandler);
    ds_.reset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
    CPLPopErrorHandler();
    if (!ds_)
      throw InputError(Location{path.string(), 0, "image"},
                       std::string("cannot read image: ") + CPLGetLastErrorMsg());
    const int bands = ds_->GetRasterCount();
    if (bands < 1)
      throw InputError(Location{path.string(), 0, "image"}, "image has no raster bands");
    // Grey, grey+alpha: band 1. RGB(A): bands 1..3.
    nbands_ = bands >= 3 ? 3 : 1;
    for (int b = 1; b <= nbands_; ++b) {
      GDALRasterBand* band = ds_->GetRasterBand(b);
      double minmax[2] = {0, 255};
      if (band->GetRasterDataType() != GDT_Byte) {
        if (band->ComputeRasterMinMax(TRUE, minmax) != CE_None)
          throw InputError(Location{path.string(), 0, "band " + std::to_string(b)},
                           "cannot compute the value range");
        scaled_ = true;
      }
      min_.push_back(minmax[0]);
      range_.push_back(std::max(minmax[1] - minmax[0], 1e-12));
    }
  }
  int width() const { return ds_->GetRasterXSize(); }
  int height() const { return ds_->GetRasterYSize(); }

  cv::Mat Read(const cv::Rect& w) const {
    cv::Mat grey(w.height, w.width, CV_32F, cv::Scalar(0));
    cv::Mat band(w.height, w.width, CV_32F);
    static const double kWeights[3] = {0.299, 0.587, 0.114};
    for (int b = 1; b <= nbands_; ++b) {
      if (ds_->GetRasterBand(b)->RasterIO(GF_Read, w.x, w.y, w.width, w.height, band.data, w.width,
                                          w.height, GDT_Float32, 0,
                                          static_cast<GSpacing>(band.step)) != CE_None)
        throw InputError(Location{path_.string(), 0, "band " + std::to_string(b)},
                         std::string("read error: ") + CPLGetLastErrorMsg());
      const double weight = nbands_ == 3 ? kWeights[b - 1] : 1.0;
      if (scaled_)
        cv::scaleAdd(band - min_[b - 1], weight * 255.0 / range_[b - 1], grey, grey);
      else
        cv::scaleAdd(band, weight, grey, grey);
    }
    cv::Mat out;
    grey.convertTo(out, CV_8U);  // rounds and saturates
    return out;
  }

 private:
  struct Closer {
    void operator()(GDALDataset* d) const { GDALClose(d); }
  };
  std::filesystem::path path_;
  std::unique_ptr<GDALDataset, Closer> ds_;
  int nbands_ = 1;
  bool scaled_ = false;
  std::vector<double> min_, range_;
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
  // extracted again).
  s << "sift-v2 opencv " << CV_VERSION << ' ' << contrast_threshold << ' ' << edge_threshold << ' '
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
  return ExtractTiled(
      image.width, image.height, [&whole](const cv::Rect& w) { return whole(w).clone(); }, options,
      progress);
}

FeatureSet ExtractSiftFromFile(const std::filesystem::path& path, const SiftOptions& options,
                               Progress& progress, int* width, int* height) {
  const GdalGrayReader reader(path);
  if (width) *width = reader.width();
  if (height) *height = reader.height();
  return ExtractTiled(
      reader.width(), reader.height(), [&reader](const cv::Rect& w) { return reader.Read(w); },
      options, progress);
}

void ExtractSiftFiles(const std::vector<ImageToExtract>& images, const SiftOptions& options,
                      Progress& progress,
                      const std::function<void(size_t index, ExtractedImage&& image)>& sink) {
  const auto problems = options.Check();
  if (!problems.empty()) throw InputError("feature settings: " + problems.front());
  std::atomic<size_t> next{0}, done{0};
  std::mutex error_mutex;
  std::exception_ptr error;
  // A finished image waits in `ready` until every image before it went to the sink.
  std::mutex sink_mutex;
  std::vector<std::optional<ExtractedImage>> ready(images.size());
  size_t next_sink = 0;
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const size_t nthreads = std::min<size_t>(
      images.size(), options.num_threads > 0 ? static_cast<size_t>(options.num_threads) : hw);
  auto worker = [&] {
    for (;;) {
      const size_t i = next++;
      if (i >= images.size()) return;
      {
        std::lock_guard lock(error_mutex);
        if (error) return;
      }
      try {
        progress.ThrowIfCancelled();
        ExtractedImage e;
        e.features =
            ExtractSiftFromFile(images[i].path, options, Progress::Null(), &e.width, &e.height);
        const size_t count = e.features.size();
        {
          std::lock_guard lock(sink_mutex);
          ready[i] = std::move(e);
          for (; next_sink < images.size() && ready[next_sink]; ++next_sink) {
            sink(next_sink, std::move(*ready[next_sink]));
            ready[next_sink].reset();
          }
        }
        const size_t n = ++done;
        progress.Report(static_cast<double>(n) / images.size(),
                        images[i].name + " (" + std::to_string(count) + " keypoints)");
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> threads;
  for (size_t t = 1; t < nthreads; ++t) threads.emplace_back(worker);
  if (nthreads > 0) worker();
  for (auto& th : threads) th.join();
  if (error) std::rethrow_exception(error);
  progress.ThrowIfCancelled();
}

}  // namespace aerotri
