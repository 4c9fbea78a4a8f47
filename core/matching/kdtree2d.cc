#include "core/matching/kdtree2d.h"

#include <algorithm>
#include <numeric>

namespace aerotri::matching {
namespace {
constexpr uint32_t kLeafSize = 12;
}

KdTree2D::KdTree2D(const std::vector<Eigen::Vector2f>& points) : points_(points) {
  ids_.resize(points.size());
  std::iota(ids_.begin(), ids_.end(), 0u);
  if (!points_.empty()) {
    nodes_.reserve(2 * points_.size() / kLeafSize + 2);
    Build(0, static_cast<uint32_t>(points_.size()));
  }
}

int32_t KdTree2D::Build(uint32_t begin, uint32_t end) {
  const auto index = static_cast<int32_t>(nodes_.size());
  nodes_.emplace_back();
  if (end - begin <= kLeafSize) {
    nodes_[index].begin = begin;
    nodes_[index].end = end;
    return index;
  }
  Eigen::Vector2f lo = points_[begin], hi = points_[begin];
  for (uint32_t k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(points_[k]);
    hi = hi.cwiseMax(points_[k]);
  }
  const int axis = (hi.x() - lo.x()) >= (hi.y() - lo.y()) ? 0 : 1;
  const uint32_t mid = begin + (end - begin) / 2;
  // Sort a permutation of [begin, end) around the median, then apply it to points and ids.
  std::vector<uint32_t> order(end - begin);
  std::iota(order.begin(), order.end(), begin);
  std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(),
                   [&](uint32_t a, uint32_t b) { return points_[a][axis] < points_[b][axis]; });
  std::vector<Eigen::Vector2f> p(order.size());
  std::vector<uint32_t> id(order.size());
  for (size_t k = 0; k < order.size(); ++k) {
    p[k] = points_[order[k]];
    id[k] = ids_[order[k]];
  }
  std::copy(p.begin(), p.end(), points_.begin() + begin);
  std::copy(id.begin(), id.end(), ids_.begin() + begin);
  const float split = points_[mid][axis];
  const int32_t left = Build(begin, mid);
  const int32_t right = Build(mid, end);
  Node& n = nodes_[index];
  n.axis = axis;
  n.split = split;
  n.left = left;
  n.right = right;
  return index;
}

void KdTree2D::RadiusSearch(const Eigen::Vector2f& c, float r, std::vector<uint32_t>* out) const {
  out->clear();
  if (nodes_.empty()) return;
  const float r2 = r * r;
  int32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.axis < 0) {
      for (uint32_t k = n.begin; k < n.end; ++k)
        if ((points_[k] - c).squaredNorm() <= r2) out->push_back(ids_[k]);
      continue;
    }
    // Left holds coordinates <= split, right >= split (the median may sit on either side).
    if (c[n.axis] - r <= n.split) stack[top++] = n.left;
    if (c[n.axis] + r >= n.split) stack[top++] = n.right;
  }
}

void KdTree2D::BoxSearch(const Eigen::Vector2f& lo, const Eigen::Vector2f& hi,
                         std::vector<uint32_t>* out) const {
  out->clear();
  if (nodes_.empty()) return;
  int32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (n.axis < 0) {
      for (uint32_t k = n.begin; k < n.end; ++k) {
        const auto& p = points_[k];
        if (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y())
          out->push_back(ids_[k]);
      }
      continue;
    }
    if (lo[n.axis] <= n.split) stack[top++] = n.left;
    if (hi[n.axis] >= n.split) stack[top++] = n.right;
  }
}

}  // namespace aerotri::matching
