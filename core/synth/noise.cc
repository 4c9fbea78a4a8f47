#include "core/synth/noise.h"

#include <algorithm>

namespace aerotri::synth {
namespace {

// 16 unit gradient directions: enough isotropy for textures, cheap to look up.
constexpr float kGrad[16][2] = {
    {1.0f, 0.0f},  {0.92388f, 0.382683f},   {0.707107f, 0.707107f},   {0.382683f, 0.92388f},
    {0.0f, 1.0f},  {-0.382683f, 0.92388f},  {-0.707107f, 0.707107f},  {-0.92388f, 0.382683f},
    {-1.0f, 0.0f}, {-0.92388f, -0.382683f}, {-0.707107f, -0.707107f}, {-0.382683f, -0.92388f},
    {0.0f, -1.0f}, {0.382683f, -0.92388f},  {0.707107f, -0.707107f},  {0.92388f, -0.382683f}};

inline float Fade(float t) {
  return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f);
}

// A cheap 32-bit lattice hash (the renderer evaluates millions of corners per image); the
// lattice does not repeat within 2^32 cells, so no texture pattern repeats in a block.
inline float Corner(uint32_t seed, int64_t ix, int64_t iy, float dx, float dy) {
  uint32_t h =
      static_cast<uint32_t>(ix) * 0x27d4eb2dU ^ static_cast<uint32_t>(iy) * 0x165667b1U ^ seed;
  h ^= h >> 15;
  h *= 0x2c1b3c6dU;
  h ^= h >> 12;
  h *= 0x297a2d39U;
  h ^= h >> 15;
  const float* g = kGrad[h >> 28];
  return g[0] * dx + g[1] * dy;
}

}  // namespace

float GradientNoise(uint64_t seed64, double x, double y) {
  const uint32_t seed = static_cast<uint32_t>(Mix64(seed64));
  const double fx = std::floor(x), fy = std::floor(y);
  const int64_t ix = static_cast<int64_t>(fx), iy = static_cast<int64_t>(fy);
  const float dx = static_cast<float>(x - fx), dy = static_cast<float>(y - fy);
  const float n00 = Corner(seed, ix, iy, dx, dy);
  const float n10 = Corner(seed, ix + 1, iy, dx - 1.0f, dy);
  const float n01 = Corner(seed, ix, iy + 1, dx, dy - 1.0f);
  const float n11 = Corner(seed, ix + 1, iy + 1, dx - 1.0f, dy - 1.0f);
  const float u = Fade(dx), v = Fade(dy);
  const float a = n00 + u * (n10 - n00);
  const float b = n01 + u * (n11 - n01);
  // Perlin noise in 2D spans about [-0.7, 0.7]; scale to about [-1, 1].
  return 1.4f * (a + v * (b - a));
}

float Fbm(uint64_t seed, double x, double y, double wavelength, int octaves, float gain,
          double min_wavelength) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f;
  double wl = wavelength;
  for (int o = 0; o < octaves; ++o, wl *= 0.5, amp *= gain) {
    norm += amp;
    if (wl < min_wavelength) break;
    // Fade the octave in over one factor of two above the limit.
    const float w = min_wavelength > 0.0
                        ? static_cast<float>(std::clamp(wl / min_wavelength - 1.0, 0.0, 1.0))
                        : 1.0f;
    // Rotating and offsetting every octave hides the lattice.
    const double c = 0.8, s = 0.6;
    const double rx = (c * x - s * y) / wl + 17.3 * o, ry = (s * x + c * y) / wl - 9.1 * o;
    sum += w * amp * GradientNoise(seed + static_cast<uint64_t>(o), rx, ry);
  }
  return norm > 0 ? sum / norm : 0.0f;
}

float RidgedFbm(uint64_t seed, double x, double y, double wavelength, int octaves, float gain) {
  float sum = 0.0f, amp = 1.0f, norm = 0.0f, weight = 1.0f;
  double wl = wavelength;
  for (int o = 0; o < octaves; ++o, wl *= 0.5, amp *= gain) {
    float n = 1.0f - std::fabs(GradientNoise(seed + 101 + o, x / wl + 3.1 * o, y / wl - 7.7 * o));
    n = n * n * weight;
    weight = std::clamp(n * 1.5f, 0.0f, 1.0f);
    sum += n * amp;
    norm += amp;
  }
  return sum / norm;
}

}  // namespace aerotri::synth
