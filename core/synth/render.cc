#include "core/synth/render.h"

#include <tiffio.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <sstream>
#include <thread>

#include "core/synth/noise.h"
#include "core/util/error.h"

namespace aerotri::synth {
namespace {

// Bilinear table of unit camera rays every kStep pixels (for lenses with distortion).
class RayTable {
 public:
  static constexpr int kStep = 8;
  explicit RayTable(const Intrinsics& k) : k_(k) {
    if (!k.HasDistortion()) return;
    nx_ = (k.width + kStep - 1) / kStep + 3;
    ny_ = (k.height + kStep - 1) / kStep + 3;
    xy_.resize(size_t(nx_) * ny_);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i)
        xy_[size_t(j) * nx_ + i] =
            k.PixelToNormalized({(i - 1) * kStep - 0.5, (j - 1) * kStep - 0.5});
  }
  Eigen::Vector3d Ray(double u, double v) const {
    if (xy_.empty()) {
      const double yn = (v - k_.cy) / k_.f;
      return {(u - k_.cx - k_.skew * yn) / k_.f, yn, 1.0};
    }
    const double fx = (u + 0.5) / kStep + 1, fy = (v + 0.5) / kStep + 1;
    const int i = std::clamp(static_cast<int>(fx), 0, nx_ - 2),
              j = std::clamp(static_cast<int>(fy), 0, ny_ - 2);
    const double ax = fx - i, ay = fy - j;
    const Eigen::Vector2d* r0 = &xy_[size_t(j) * nx_ + i];
    const Eigen::Vector2d* r1 = r0 + nx_;
    const Eigen::Vector2d n =
        (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
    return {n.x(), n.y(), 1.0};
  }

 private:
  const Intrinsics& k_;
  int nx_ = 0, ny_ = 0;
  std::vector<Eigen::Vector2d> xy_;
};

// sRGB transfer curve, tabulated finely enough that the table never changes a rounded value
// by more than one count in the darkest tones (and never elsewhere).
class ToneCurve {
 public:
  static constexpr int kSize = 1 << 16;
  ToneCurve() {
    for (int i = 0; i < kSize; ++i) {
      const double l = (i + 0.5) / kSize;
      const double s = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
      table_[i] = static_cast<uint8_t>(std::lround(255.0 * s));
    }
  }
  uint8_t operator()(double linear) const {
    return table_[std::clamp(static_cast<int>(linear * kSize), 0, kSize - 1)];
  }

 private:
  std::array<uint8_t, kSize> table_;
};

}  // namespace

std::vector<std::string> RenderOptions::Check() const {
  std::vector<std::string> p;
  auto add = [&](const char* f, double v, const char* rule) {
    std::ostringstream os;
    os << f << " " << rule << " (got " << v << ")";
    p.push_back(os.str());
  };
  if (supersampling < 1 || supersampling > 8)
    add("supersampling", supersampling, "must be in 1..8");
  if (!(sun_elevation_deg > 0 && sun_elevation_deg <= 90))
    add("sun_elevation_deg", sun_elevation_deg, "must be in (0, 90]");
  if (!std::isfinite(sun_azimuth_deg)) add("sun_azimuth_deg", sun_azimuth_deg, "must be finite");
  if (!(sky_light >= 0)) add("sky_light", sky_light, "must be >= 0");
  if (!(exposure > 0)) add("exposure", exposure, "must be positive");
  if (!(full_well_e >= 0)) add("full_well_e", full_well_e, "must be >= 0");
  if (!(read_noise_e >= 0)) add("read_noise_e", read_noise_e, "must be >= 0");
  if (threads < 0) add("threads", threads, "must be >= 0");
  return p;
}

RgbImage RenderImage(const Scene& scene, const Texturer& texturer, const Intrinsics& k,
                     const Pose& pose, const RenderOptions& options, uint64_t noise_seed,
                     Progress& progress) {
  if (const auto p = options.Check(); !p.empty()) throw InputError("render options: " + p.front());
  if (const auto p = k.Check(); !p.empty()) throw InputError("render: sensor " + p.front());
  RgbImage img;
  img.width = k.width;
  img.height = k.height;
  img.data.assign(size_t(k.width) * k.height * 3, 0);

  const RayTable rays(k);
  const int n = options.supersampling;
  const double el = options.sun_elevation_deg * M_PI / 180,
               az = options.sun_azimuth_deg * M_PI / 180;
  const Eigen::Vector3d sun(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
  const Eigen::Matrix3d R_world_from_cam = pose.R_cam_from_world.transpose();
  const Rgb sky = {0.55f, 0.62f, 0.75f};  // background for rays that leave the scene
  const double gain = options.exposure / (1.0 + options.sky_light);

  const unsigned threads = options.threads > 0 ? unsigned(options.threads)
                                               : std::max(1u, std::thread::hardware_concurrency());

  // One sample: linear RGB radiance; `id` tells surfaces apart (sky, ground, tree, building).
  auto sample = [&](double u, double v, double samples_per_px, int* id) {
    const Eigen::Vector3d ray_cam = rays.Ray(u, v);
    const double len = ray_cam.norm();
    const Eigen::Vector3d d = R_world_from_cam * (ray_cam / len);
    Hit hit;
    if (!scene.Intersect(pose.C, d, &hit)) {
      *id = -3;
      return Eigen::Array3d(sky.r, sky.g, sky.b);
    }
    *id = hit.building >= 0 ? hit.building : (hit.kind == SurfaceKind::kTree ? -2 : -1);
    // Ground size of one sample: range / focal length, stretched by the incidence.
    const double cos_inc = std::max(0.15, std::fabs(hit.normal.dot(d)));
    const double fp = hit.t / (k.f * samples_per_px) / cos_inc;
    const Rgb a = texturer.Albedo(hit, fp);
    const double shade =
        options.sky_light * (0.5 + 0.5 * hit.normal.z()) + std::max(0.0, hit.normal.dot(sun));
    return Eigen::Array3d(a.r * shade, a.g * shade, a.b * shade);
  };

  // Pass 1: one sample at every pixel centre, texture band-limited to the pixel. Pass 2:
  // pixels that differ from a neighbour (an edge, another surface) get n x n samples; smooth
  // pixels keep the centre sample, which equals the box-filtered mean there. This spends the
  // supersampling where aliasing would appear.
  const size_t npx = size_t(k.width) * k.height;
  std::vector<Eigen::Array3f> centre(npx);
  std::vector<int> ids(npx);
  std::vector<Eigen::Array3f> final_rgb(npx);
  const float contrast = 0.04f;

  // Sensor: electrons with shot and read noise, tone curve, 8 bits.
  static const ToneCurve tone;
  auto expose_row = [&](int y) {
    uint8_t* row = &img.data[size_t(y) * k.width * 3];
    const double fw = options.full_well_e > 0 ? options.full_well_e : 20000.0;
    for (int x = 0; x < k.width; ++x)
      for (int c = 0; c < 3; ++c) {
        double s = final_rgb[size_t(y) * k.width + x][c] * gain;
        if (options.sensor_noise) {
          const uint64_t h =
              Hash(noise_seed, static_cast<uint64_t>(y), static_cast<uint64_t>(x), c);
          const double e = std::max(0.0, s) * options.full_well_e;
          s += ToNormal(h) * std::sqrt(e + options.read_noise_e * options.read_noise_e) / fw;
        }
        row[3 * x + c] = tone(s);
      }
  };

  auto run_pass = [&](int pass, Progress& pass_progress) {
    std::atomic<int> next_row{0};
    ProgressCounter counter(pass_progress, size_t(k.height), "rendering");
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&] {
      try {
        for (int y; (y = next_row.fetch_add(1)) < k.height;) {
          if (pass_progress.IsCancelled()) return;
          for (int x = 0; x < k.width; ++x) {
            const size_t i = size_t(y) * k.width + x;
            if (pass == 0) {
              centre[i] = sample(x, y, 1.0, &ids[i]).cast<float>();
              continue;
            }
            bool refine = false;
            for (auto [dx, dy] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
              const int xn = x + dx, yn = y + dy;
              if (xn < 0 || yn < 0 || xn >= k.width || yn >= k.height) continue;
              const size_t j = size_t(yn) * k.width + xn;
              if (ids[j] != ids[i] || ((centre[j] - centre[i]).abs() > contrast).any()) {
                refine = true;
                break;
              }
            }
            if (!refine || n == 1) {
              final_rgb[i] = centre[i];
              continue;
            }
            Eigen::Array3d acc = Eigen::Array3d::Zero();
            int dummy;
            for (int sy = 0; sy < n; ++sy)
              for (int sx = 0; sx < n; ++sx)
                acc += sample(x + (sx + 0.5) / n - 0.5, y + (sy + 0.5) / n - 0.5, n, &dummy);
            final_rgb[i] = (acc / (n * n)).cast<float>();
          }
          if (pass == 1) expose_row(y);
          counter.Tick();
        }
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        pass_progress.RequestCancel();
      }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
    if (error) std::rethrow_exception(error);
    pass_progress.ThrowIfCancelled();
  };
  run_pass(0, *progress.Sub(0.0, 0.35));
  run_pass(1, *progress.Sub(0.35, 1.0));

  return img;
}

void WriteTiff(const RgbImage& image, const std::filesystem::path& path) {
  TIFFSetWarningHandler(nullptr);
  TIFF* tif = TIFFOpen(path.string().c_str(), "w");
  if (!tif) throw InputError(Location{path.string(), 0, ""}, "cannot create TIFF file");
  const int tile = 512;
  TIFFSetField(tif, TIFFTAG_IMAGEWIDTH, static_cast<uint32_t>(image.width));
  TIFFSetField(tif, TIFFTAG_IMAGELENGTH, static_cast<uint32_t>(image.height));
  TIFFSetField(tif, TIFFTAG_SAMPLESPERPIXEL, 3);
  TIFFSetField(tif, TIFFTAG_BITSPERSAMPLE, 8);
  TIFFSetField(tif, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_RGB);
  TIFFSetField(tif, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(tif, TIFFTAG_COMPRESSION, COMPRESSION_ADOBE_DEFLATE);
  TIFFSetField(tif, TIFFTAG_PREDICTOR, PREDICTOR_HORIZONTAL);
  TIFFSetField(tif, TIFFTAG_ZIPQUALITY, 1);
  TIFFSetField(tif, TIFFTAG_TILEWIDTH, static_cast<uint32_t>(tile));
  TIFFSetField(tif, TIFFTAG_TILELENGTH, static_cast<uint32_t>(tile));
  std::vector<uint8_t> buf(size_t(tile) * tile * 3);
  bool ok = true;
  for (int ty = 0; ty < image.height && ok; ty += tile)
    for (int tx = 0; tx < image.width && ok; tx += tile) {
      std::fill(buf.begin(), buf.end(), 0);
      for (int y = 0; y < tile && ty + y < image.height; ++y) {
        const int w = std::min(tile, image.width - tx);
        std::copy_n(&image.data[(size_t(ty + y) * image.width + tx) * 3], size_t(w) * 3,
                    &buf[size_t(y) * tile * 3]);
      }
      ok = TIFFWriteTile(tif, buf.data(), tx, ty, 0, 0) >= 0;
    }
  TIFFClose(tif);
  if (!ok) throw InputError(Location{path.string(), 0, ""}, "writing TIFF tiles failed");
}

}  // namespace aerotri::synth
