#include "core/matching/height_correction.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/matching/matcher.h"

namespace aerotri::matching {

HeightCorrection::HeightCorrection(const Eigen::AlignedBox2d& region,
                                   const std::vector<Eigen::Vector2d>& positions,
                                   const std::vector<double>& dz, int cols, int rows,
                                   int neighbours) {
  if (positions.empty() || positions.size() != dz.size() || cols < 1 || rows < 1 ||
      neighbours < 1 || region.isEmpty())
    return;
  region_ = region;
  cols_ = cols;
  rows_ = rows;
  values_.assign(static_cast<size_t>(cols + 1) * (rows + 1), 0.0);
  const size_t k = std::min(static_cast<size_t>(neighbours), positions.size());
  std::vector<std::pair<double, double>> by_distance(positions.size());  // (squared distance, dz)
  std::vector<double> nearest(k);
  const Eigen::Vector2d size = region.sizes();
  // A few hundred samples and a few hundred nodes: brute force is cheaper than any index.
  for (int r = 0; r <= rows; ++r)
    for (int c = 0; c <= cols; ++c) {
      const Eigen::Vector2d node =
          region.min() + Eigen::Vector2d(size.x() * c / cols, size.y() * r / rows);
      for (size_t s = 0; s < positions.size(); ++s)
        by_distance[s] = {(positions[s] - node).squaredNorm(), dz[s]};
      std::nth_element(by_distance.begin(), by_distance.begin() + (k - 1), by_distance.end());
      for (size_t s = 0; s < k; ++s) nearest[s] = by_distance[s].second;
      const size_t m = k / 2;
      std::nth_element(nearest.begin(), nearest.begin() + m, nearest.end());
      double med = nearest[m];
      if (k % 2 == 0) med = 0.5 * (med + *std::max_element(nearest.begin(), nearest.begin() + m));
      values_[static_cast<size_t>(r) * (cols + 1) + c] = med;
    }
}

double HeightCorrection::At(const Eigen::Vector2d& x) const {
  if (values_.empty()) return 0.0;
  const Eigen::Vector2d size = region_.sizes();
  const double u = std::clamp((x.x() - region_.min().x()) / size.x() * cols_, 0.0, double(cols_));
  const double v = std::clamp((x.y() - region_.min().y()) / size.y() * rows_, 0.0, double(rows_));
  const int c = std::min(static_cast<int>(u), cols_ - 1),
            r = std::min(static_cast<int>(v), rows_ - 1);
  const double fu = u - c, fv = v - r;
  auto node = [this](int cc, int rr) {
    return values_[static_cast<size_t>(rr) * (cols_ + 1) + cc];
  };
  return (1 - fv) * ((1 - fu) * node(c, r) + fu * node(c + 1, r)) +
         fv * ((1 - fu) * node(c, r + 1) + fu * node(c + 1, r + 1));
}

std::optional<Eigen::Vector3d> TriangulateMidpoint(const Eigen::Vector3d& C1,
                                                   const Eigen::Vector3d& d1,
                                                   const Eigen::Vector3d& C2,
                                                   const Eigen::Vector3d& d2,
                                                   double min_angle_rad) {
  const Eigen::Vector3d u = d1.normalized(), v = d2.normalized();
  const double b = u.dot(v);
  const double denom = 1 - b * b;
  if (!(denom > std::pow(std::sin(min_angle_rad), 2))) return std::nullopt;
  // Minimise |C1 + s u - C2 - t v|^2 over s, t.
  const Eigen::Vector3d w = C1 - C2;
  const double d = u.dot(w), e = v.dot(w);
  const double s = (b * e - d) / denom, t = (e - b * d) / denom;
  if (!(s > 0 && t > 0)) return std::nullopt;
  return 0.5 * ((C1 + s * u) + (C2 + t * v));
}

std::optional<Eigen::Vector3d> IntersectShifted(const SceneModel& scene, const Eigen::Vector3d& C,
                                                const Eigen::Vector3d& ray, double dz,
                                                const Eigen::Vector3d* hint) {
  // The surface h(x, y) + dz met by C + s ray is the surface h met by (C - dz e_z) + s ray.
  const Eigen::Vector3d shift(0, 0, dz);
  const Eigen::Vector3d origin = C - shift;
  const auto X = hint ? IntersectNear(scene, origin, ray, *hint) : scene.Intersect(origin, ray);
  if (!X) return std::nullopt;
  return *X + shift;
}

}  // namespace aerotri::matching
