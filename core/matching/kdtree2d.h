#pragma once
// A static 2D kd-tree over keypoint positions (pixels) for window queries: which features of
// the other image lie within r of a predicted position. Built once per image (O(n log n)),
// queried millions of times; the points are stored in tree order for cache locality.
//
// Thread safety: immutable after construction; queries are thread-safe.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace aerotri::matching {

class KdTree2D {
 public:
  KdTree2D() = default;
  explicit KdTree2D(const std::vector<Eigen::Vector2f>& points);

  size_t size() const { return points_.size(); }

  // Indices (into the constructor's vector) of all points p with |p - centre| <= radius.
  // Clears *out first. Order unspecified.
  void RadiusSearch(const Eigen::Vector2f& centre, float radius, std::vector<uint32_t>* out) const;
  // Indices of all points inside the closed box [lo, hi].
  void BoxSearch(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi,
                 std::vector<uint32_t>* out) const;

 private:
  struct Node {
    float split = 0;     // coordinate of the splitting line
    int axis = -1;       // 0 = x, 1 = y, -1 = leaf
    uint32_t begin = 0;  // leaf: range in points_/ids_
    uint32_t end = 0;
    int32_t left = -1, right = -1;  // children (inner nodes)
  };
  int32_t Build(uint32_t begin, uint32_t end);

  std::vector<Eigen::Vector2f> points_;  // tree order
  std::vector<uint32_t> ids_;            // original index of points_[k]
  std::vector<Node> nodes_;
};

}  // namespace aerotri::matching
