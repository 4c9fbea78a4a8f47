#include "core/synth/layout.h"

#include <algorithm>
#include <cmath>

#include "core/synth/noise.h"

namespace aerotri::synth {

Layout::Layout(const LayoutOptions& options, uint64_t seed, const Eigen::Vector2d& centre)
    : options_(options),
      seed_(Hash(seed, 0x1a70u)),
      centre_(centre),
      cos_(std::cos(options.road_angle_deg * M_PI / 180.0)),
      sin_(std::sin(options.road_angle_deg * M_PI / 180.0)) {}

Eigen::Vector2d Layout::ToUv(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d d = xy - centre_;
  return {cos_ * d.x() + sin_ * d.y(), -sin_ * d.x() + cos_ * d.y()};
}

Eigen::Vector2d Layout::FromUv(const Eigen::Vector2d& uv) const {
  return centre_ + Eigen::Vector2d(cos_ * uv.x() - sin_ * uv.y(), sin_ * uv.x() + cos_ * uv.y());
}

double Layout::RoadCentre(bool u_family, int64_t k) const {
  const double s = options_.road_spacing_m;
  const double jitter = ToUnit(Hash(seed_, u_family ? 1 : 2, static_cast<uint64_t>(k))) - 0.5;
  return (static_cast<double>(k) + 0.4 * jitter) * s;
}

double Layout::RoadWidth(bool u_family, int64_t k) const {
  const uint64_t h = Hash(seed_, u_family ? 3 : 4, static_cast<uint64_t>(k));
  // Mostly two-lane roads, some wide avenues.
  return (h & 7) == 0 ? 16.0 : 7.0 + 3.0 * ToUnit(h >> 3);
}

int64_t Layout::LineBelow(bool u_family, double c) const {
  const int64_t k0 = static_cast<int64_t>(std::floor(c / options_.road_spacing_m));
  for (int64_t k = k0 + 1; k >= k0 - 1; --k)
    if (RoadCentre(u_family, k) <= c) return k;
  return k0 - 2;
}

Layout::Block Layout::BlockByIndex(int64_t ku, int64_t kv) const {
  Block b;
  b.ku = ku;
  b.kv = kv;
  b.u0 = RoadCentre(true, ku) + 0.5 * RoadWidth(true, ku);
  b.u1 = RoadCentre(true, ku + 1) - 0.5 * RoadWidth(true, ku + 1);
  b.v0 = RoadCentre(false, kv) + 0.5 * RoadWidth(false, kv);
  b.v1 = RoadCentre(false, kv + 1) - 0.5 * RoadWidth(false, kv + 1);
  b.hash = Hash(seed_, 5, static_cast<uint64_t>(ku), static_cast<uint64_t>(kv));
  // Distance of the block centre from the layout centre, with a noisy zone border.
  const double r = std::hypot(0.5 * (b.u0 + b.u1), 0.5 * (b.v0 + b.v1));
  const double jitter = (ToUnit(Hash(b.hash, 1)) - 0.5) * 0.6 * options_.road_spacing_m;
  const double rr = r + jitter;
  const double pick = ToUnit(Hash(b.hash, 2));
  if (pick < options_.park_fraction)
    b.use = LandUse::kPark;
  else if (rr < options_.urban_radius_m)
    b.use = LandUse::kUrban;
  else if (rr < options_.suburb_radius_m)
    b.use = LandUse::kSuburban;
  else if (pick < options_.park_fraction + options_.forest_fraction)
    b.use = LandUse::kForest;
  else
    b.use = LandUse::kField;
  return b;
}

Layout::Block Layout::BlockAt(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d uv = ToUv(xy);
  return BlockByIndex(LineBelow(true, uv.x()), LineBelow(false, uv.y()));
}

Layout::RoadInfo Layout::RoadAt(const Eigen::Vector2d& xy) const {
  const Eigen::Vector2d uv = ToUv(xy);
  RoadInfo best;
  double best_margin = 0.0;
  bool on_u = false, on_v = false;
  for (int fam = 0; fam < 2; ++fam) {
    const bool u_family = fam == 0;
    const double c = u_family ? uv.x() : uv.y();
    const int64_t k = LineBelow(u_family, c);
    for (int64_t kk = k; kk <= k + 1; ++kk) {
      const double centre = RoadCentre(u_family, kk), width = RoadWidth(u_family, kk);
      const double across = c - centre;
      const double margin = 0.5 * width - std::fabs(across);
      if (margin < 0) continue;
      (u_family ? on_u : on_v) = true;
      if (margin > best_margin || !best.on_road) {
        best_margin = margin;
        best.on_road = true;
        best.u_family = u_family;
        best.k = kk;
        best.across = across;
        best.along = u_family ? uv.y() : uv.x();
        best.width = width;
      }
    }
  }
  best.crossing = on_u && on_v;
  return best;
}

}  // namespace aerotri::synth
