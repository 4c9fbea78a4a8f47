#include "core/matching/descriptor_search.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace aerotri::matching {

std::vector<std::string> DescriptorTestOptions::Check() const {
  std::vector<std::string> p;
  if (!(max_distance > 0 && max_distance <= 2)) {
    std::ostringstream s;
    s << "max_distance must be in (0, 2] (got " << max_distance << ")";
    p.push_back(s.str());
  }
  if (!(max_ratio > 0 && max_ratio <= 1)) {
    std::ostringstream s;
    s << "max_ratio must be in (0, 1] (got " << max_ratio << ")";
    p.push_back(s.str());
  }
  return p;
}

DescriptorTests::DescriptorTests(const DescriptorTestOptions& o) {
  const double s2 = static_cast<double>(kDescriptorScale) * kDescriptorScale;
  max_sq_ = static_cast<int>(std::ceil(o.max_distance * o.max_distance * s2));
  ratio_sq_ = o.max_ratio * o.max_ratio;
  // d2 beyond max_distance / max_ratio cannot fail the ratio test for any passing d1.
  const double b = std::ceil(max_sq_ / ratio_sq_) + 1;
  bound_sq_ = static_cast<int>(std::min<double>(b, INT_MAX));
}

double DescriptorTests::UnitDistance(int sq) {
  return std::sqrt(static_cast<double>(sq)) / kDescriptorScale;
}

NearestTwo FindNearestTwo(const uint8_t* query, const FeatureSet& set,
                          const std::vector<uint32_t>& candidates, const DescriptorTests& tests) {
  NearestTwo r;
  int bound = tests.bound();
  for (size_t k = 0; k < candidates.size(); ++k) {
    const int d = SquaredDistanceU8(query, set.Descriptor(candidates[k]), bound);
    if (d >= bound) continue;
    if (d < r.best_sq) {
      r.second_sq = r.best_sq;
      r.best_sq = d;
      r.best = static_cast<int>(k);
    } else {
      r.second_sq = d;
    }
    bound = r.second_sq == INT_MAX ? tests.bound() : std::min(bound, r.second_sq);
  }
  return r;
}

}  // namespace aerotri::matching
