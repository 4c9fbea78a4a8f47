#pragma once
// Ray-cast rendering of one aerial image of a synthetic scene.
//
// Geometry: every sample ray is aerotri's own camera model inverted - Intrinsics::Unproject
// (Brown distortion included) and Pose (x_cam = R (X - C)) - so a world point projected with
// ProjectPoint() lands exactly where the renderer drew it. Pixel (0,0) is the centre of the
// top-left pixel; sample s of an n x n supersampling grid sits at offset (s + 0.5) / n - 0.5.
// With distortion the rays come from a table of Unproject() every 8 pixels, interpolated
// bilinearly (error below 1e-3 px for real lenses; tested).
//
// Radiometry: Lambertian shading under a sun plus sky light, then a sensor model: exposure to
// electrons (full well), shot noise (Poisson, Gaussian approximation) and read noise, an
// sRGB-like tone curve and 8-bit quantisation. Noise is a counter-based hash of (seed, pixel),
// so the output is identical for any number of threads.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/synth/texture.h"
#include "core/util/progress.h"

namespace aerotri::synth {

struct RenderOptions {
  int supersampling = 2;            // samples per pixel along each axis (n x n)
  double sun_elevation_deg = 48.0;  // sun above the horizon, degrees
  double sun_azimuth_deg = 150.0;   // clockwise from north, degrees
  double sky_light = 0.35;          // diffuse sky irradiance relative to the direct sun
  double exposure = 1.2;            // linear gain from reflectance to the sensor's full scale
  double full_well_e = 20000.0;     // electrons at full scale (shot noise), 0 = no shot noise
  double read_noise_e = 15.0;       // electrons RMS
  bool sensor_noise = true;         // add shot and read noise
  int threads = 0;                  // 0 = all cores

  std::vector<std::string> Check() const;
};

// 8-bit interleaved RGB, row-major, top row first.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<uint8_t> data;  // 3 * width * height
  uint8_t at(int x, int y, int c) const { return data[(size_t(y) * width + x) * 3 + c]; }
};

// Renders the view of `pose` through `k`. noise_seed selects the sensor noise realisation.
// Reports per row block and stops with Cancelled when asked to.
RgbImage RenderImage(const Scene& scene, const Texturer& texturer, const Intrinsics& k,
                     const Pose& pose, const RenderOptions& options, uint64_t noise_seed,
                     Progress& progress);

// Writes a tiled (512 x 512), deflate-compressed 8-bit RGB TIFF through libtiff. No timestamp
// or software tag is written, so equal images give equal files. Throws InputError naming the
// file if it cannot be written.
void WriteTiff(const RgbImage& image, const std::filesystem::path& path);

}  // namespace aerotri::synth
