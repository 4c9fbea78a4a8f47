#include "core/matching/bucketing.h"

#include <algorithm>
#include <random>

namespace aerotri::matching {

std::vector<uint32_t> SelectByBuckets(const std::vector<Eigen::Vector2f>& positions,
                                      const std::vector<uint32_t>& candidates,
                                      const BucketGrid& grid, size_t count, uint64_t seed,
                                      const std::vector<float>* priority) {
  std::vector<uint32_t> out;
  if (count == 0 || candidates.empty() || grid.region.isEmpty() || grid.cols < 1 || grid.rows < 1)
    return out;
  const Eigen::Vector2f lo = grid.region.min(), size = grid.region.sizes();
  std::vector<std::vector<uint32_t>> buckets(static_cast<size_t>(grid.cols) * grid.rows);
  for (uint32_t c : candidates) {
    const Eigen::Vector2f& p = positions[c];
    if (!grid.region.contains(p)) continue;
    const int bx =
        std::min(grid.cols - 1, static_cast<int>((p.x() - lo.x()) / size.x() * grid.cols));
    const int by =
        std::min(grid.rows - 1, static_cast<int>((p.y() - lo.y()) / size.y() * grid.rows));
    buckets[static_cast<size_t>(by) * grid.cols + bx].push_back(c);
  }
  std::mt19937_64 rng(seed);
  std::vector<std::vector<uint32_t>*> active;
  for (auto& b : buckets) {
    if (b.empty()) continue;
    std::shuffle(b.begin(), b.end(), rng);  // random order; also random tie-break below
    if (priority)
      std::stable_sort(b.begin(), b.end(), [priority](uint32_t a, uint32_t c) {
        return (*priority)[a] > (*priority)[c];
      });
    std::reverse(b.begin(), b.end());  // draw from the back
    active.push_back(&b);
  }
  // Buckets are visited in a random order each round so truncation does not favour a corner.
  while (out.size() < count && !active.empty()) {
    std::shuffle(active.begin(), active.end(), rng);
    for (size_t k = 0; k < active.size() && out.size() < count;) {
      out.push_back(active[k]->back());
      active[k]->pop_back();
      if (active[k]->empty()) {
        active[k] = active.back();
        active.pop_back();
      } else {
        ++k;
      }
    }
  }
  return out;
}

}  // namespace aerotri::matching
