#pragma once
// Exact nearest-neighbour search among a small candidate set of uint8 SIFT descriptors (the
// features inside a search window) — the hot loop of guided matching — and the descriptor
// tests shared by every matcher.
//
// Distances: stored descriptors are unit vectors x 512 (core/store/workspace.h), so
//   unit distance = sqrt(SquaredDistanceU8(a, b)) / 512.
// Tests (Lowe's ratio test and an absolute bound, both on unit-normalised descriptors):
//   d1 < max_distance  and  d1 < max_ratio * d2
// where d1, d2 are the nearest and second-nearest candidate distances. With a single
// candidate, d2 is +inf (only the absolute test applies); guided windows are small, so a lone
// candidate is common and the later F verification removes the wrong ones.
//
// Speed: the distance sums 32-byte chunks in int32 (GCC/Clang vectorise the chunk loop at -O3
// with SSE2/AVX2 multiply-add) and stops after a chunk once the partial sum reaches the bound;
// the bound is the current second-best distance, clamped to the largest distance that could
// still change the test outcome, max_distance^2 / max_ratio^2.

#include <climits>
#include <cstdint>
#include <string>
#include <vector>

#include "core/store/workspace.h"

namespace aerotri::matching {

struct DescriptorTestOptions {
  double max_distance = 0.5;  // absolute bound on the nearest unit-descriptor distance, (0, 2]
  double max_ratio = 0.6;     // Lowe ratio bound d1 / d2, (0, 1]

  std::vector<std::string> Check() const;
};

// Squared L2 distance of two kDescriptorDim-byte descriptors. Once the partial sum reaches
// `bound` the function may return early with a value >= bound (not the exact distance).
inline int SquaredDistanceU8(const uint8_t* a, const uint8_t* b, int bound = INT_MAX) {
  int sum = 0;
  for (int c = 0; c < kDescriptorDim; c += 32) {
    int part = 0;
    for (int k = 0; k < 32; ++k) {
      const int d = static_cast<int>(a[c + k]) - static_cast<int>(b[c + k]);
      part += d * d;
    }
    sum += part;
    if (sum >= bound) return sum;
  }
  return sum;
}

struct NearestTwo {
  int best = -1;          // index into the candidate list, -1 if none
  int best_sq = INT_MAX;  // squared uint8 distances (exact when below the bound)
  int second_sq = INT_MAX;
};

// Precomputed integer thresholds of DescriptorTestOptions.
class DescriptorTests {
 public:
  explicit DescriptorTests(const DescriptorTestOptions& o);
  bool Pass(const NearestTwo& n) const {
    if (n.best < 0 || n.best_sq >= max_sq_) return false;
    if (n.second_sq == INT_MAX) return true;
    return static_cast<double>(n.best_sq) < ratio_sq_ * static_cast<double>(n.second_sq);
  }
  int bound() const { return bound_sq_; }  // distances >= this act as infinity
  // Unit-descriptor distance of a squared uint8 distance.
  static double UnitDistance(int sq);

 private:
  int max_sq_;
  double ratio_sq_;
  int bound_sq_;
};

// The two nearest of `descriptors[candidates[k]]` to `query`. Distances at or above
// tests.bound() are treated as +inf (early exit).
NearestTwo FindNearestTwo(const uint8_t* query, const FeatureSet& set,
                          const std::vector<uint32_t>& candidates, const DescriptorTests& tests);

}  // namespace aerotri::matching
