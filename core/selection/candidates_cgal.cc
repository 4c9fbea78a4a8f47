// Candidate pairs by intersecting axis-aligned boxes: CGAL box_intersection_d (streaming
// segment tree, O(n log^d n + k)). The only file of core/selection that includes CGAL.

#include <CGAL/Bbox_2.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>

#include <algorithm>

#include "core/selection/selection.h"

namespace aerotri::selection {

std::vector<std::pair<int, int>> IntersectingBoxes(const std::vector<dem::EnuBox>& boxes) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 2, int,
                                                        CGAL::Box_intersection_d::ID_EXPLICIT>;
  std::vector<Box> in;
  in.reserve(boxes.size());
  for (size_t k = 0; k < boxes.size(); ++k) {
    const dem::EnuBox& b = boxes[k];
    if (b.isEmpty()) continue;
    in.emplace_back(CGAL::Bbox_2(b.min().x(), b.min().y(), b.max().x(), b.max().y()),
                    static_cast<int>(k));
  }
  std::vector<std::pair<int, int>> out;
  CGAL::box_self_intersection_d(in.begin(), in.end(), [&](const Box& a, const Box& b) {
    const int i = a.info(), j = b.info();
    out.emplace_back(std::min(i, j), std::max(i, j));
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace aerotri::selection
