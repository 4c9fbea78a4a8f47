#pragma once
// Deterministic random numbers and procedural noise for the synthetic survey generator.
//
// Every random quantity of a survey derives from the user's seed through counter-based hashing
// (no global generator, no std:: distributions, whose output is implementation-defined). The
// same seed therefore gives bit-identical output on every platform and with any number of
// threads: a pixel's sensor noise is a function of (seed, image, pixel), never of the order in
// which threads rendered it. Two draws from one Rng never go into the arguments of one call:
// the order of function arguments is unspecified (GCC and clang differ), so each draw is its
// own statement.

#include <cmath>
#include <cstdint>

namespace aerotri::synth {

// SplitMix64 finaliser: a bijective 64-bit mixer with good avalanche behaviour.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
inline uint64_t Hash(uint64_t a, uint64_t b) {
  return Mix64(a ^ Mix64(b));
}
inline uint64_t Hash(uint64_t a, uint64_t b, uint64_t c) {
  return Hash(Hash(a, b), c);
}
inline uint64_t Hash(uint64_t a, uint64_t b, uint64_t c, uint64_t d) {
  return Hash(Hash(a, b, c), d);
}
// Uniform in [0, 1) from the top 53 bits.
inline double ToUnit(uint64_t h) {
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}
// Standard normal from two hashes (Box-Muller).
inline double ToNormal(uint64_t h) {
  const double u1 = (static_cast<double>(h >> 40) + 0.5) * (1.0 / 16777216.0);
  const double u2 = static_cast<double>((h >> 8) & 0xffffffULL) * (1.0 / 16777216.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

// A sequential stream for set-up work (flight plan, placement of objects, measurement noise).
class Rng {
 public:
  explicit Rng(uint64_t seed, uint64_t stream = 0) : state_(Hash(seed, stream)) {}
  uint64_t Next() { return Mix64(state_++); }
  double Uniform() { return ToUnit(Next()); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  double Normal() { return ToNormal(Next()); }
  double Normal(double sigma) { return sigma * Normal(); }
  // Integer in [0, n).
  int Below(int n) { return static_cast<int>(Uniform() * n); }

 private:
  uint64_t state_;
};

// 2D gradient noise (Perlin style) with unit lattice spacing, range about [-1, 1].
float GradientNoise(uint64_t seed, double x, double y);

// Fractal sum of GradientNoise. `wavelength` is the period of the first octave (metres when x,
// y are metres); each further octave halves the wavelength and multiplies the amplitude by
// `gain`. Octaves whose wavelength is below `min_wavelength` are left out (the last one fades
// in smoothly): this band-limits the texture to the footprint of a rendered sample, so no
// aliasing appears however far the camera is. Result roughly in [-1, 1].
float Fbm(uint64_t seed, double x, double y, double wavelength, int octaves, float gain,
          double min_wavelength = 0.0);

// Ridged multifractal (sharp crests, smooth valleys) for mountain terrain, range [0, ~1].
float RidgedFbm(uint64_t seed, double x, double y, double wavelength, int octaves, float gain);

}  // namespace aerotri::synth
