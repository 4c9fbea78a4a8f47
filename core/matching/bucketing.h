#pragma once
// Primary-set selection by bucketing with random draws.
//
// The region is cut into cols x rows buckets; the candidate features fall into them by
// position. Draws go round-robin over the non-empty buckets (empty ones are skipped), taking
// one feature per bucket per round, until `count` features are drawn or all are used. Inside a
// bucket the order is random (seeded), or — with priorities — highest priority first with
// random tie-breaks (the reconstructing matcher prefers points seen in more images). Every
// feature is drawn at most once. The result spreads the primary set over the overlap, which
// keeps the pose refinement well conditioned.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

namespace aerotri::matching {

struct BucketGrid {
  Eigen::AlignedBox2f region;  // pixels; candidates outside are ignored
  int cols = 8;
  int rows = 8;
};

// candidates: indices into positions. priority (optional): indexed like positions.
std::vector<uint32_t> SelectByBuckets(const std::vector<Eigen::Vector2f>& positions,
                                      const std::vector<uint32_t>& candidates,
                                      const BucketGrid& grid, size_t count, uint64_t seed,
                                      const std::vector<float>* priority = nullptr);

}  // namespace aerotri::matching
