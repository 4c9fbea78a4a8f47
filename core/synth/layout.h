#pragma once
// Land-use layout of a synthetic scene: a jittered, rotated road grid whose blocks are urban,
// suburban, fields, parks or forest. Both the geometry (where buildings and trees stand) and the
// texture (what the ground looks like) query the same layout, so they always agree.
//
// Coordinates: horizontal ENU metres (x east, y north). The road grid has its own axes
// (u, v) = rotation of (x, y) by road_angle_deg about the layout centre.

#include <Eigen/Core>
#include <cstdint>

namespace aerotri::synth {

enum class LandUse : uint8_t { kUrban, kSuburban, kField, kPark, kForest };

struct LayoutOptions {
  double road_spacing_m = 150.0;   // mean distance between parallel roads, metres
  double road_angle_deg = 12.0;    // rotation of the road grid against east, degrees
  double urban_radius_m = 450.0;   // blocks closer than this to the centre are mostly urban
  double suburb_radius_m = 900.0;  // ... then suburban up to this radius, fields beyond
  double forest_fraction = 0.08;   // fraction of non-urban blocks that are forest
  double park_fraction = 0.08;     // fraction of blocks that are parks
};

class Layout {
 public:
  Layout(const LayoutOptions& options, uint64_t seed, const Eigen::Vector2d& centre);

  Eigen::Vector2d ToUv(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d FromUv(const Eigen::Vector2d& uv) const;
  // Unit vectors of the u and v axes in ENU.
  Eigen::Vector2d AxisU() const { return {cos_, sin_}; }
  Eigen::Vector2d AxisV() const { return {-sin_, cos_}; }

  // The road lines: centre coordinate and width of line k of the u family (roads of constant
  // u, running along v) or the v family.
  double RoadCentre(bool u_family, int64_t k) const;
  double RoadWidth(bool u_family, int64_t k) const;

  struct Block {
    int64_t ku = 0, kv = 0;  // index: between road lines ku, ku+1 and kv, kv+1
    double u0 = 0, u1 = 0;   // interior extent (road edges), metres in (u, v)
    double v0 = 0, v1 = 0;
    LandUse use = LandUse::kField;
    uint64_t hash = 0;  // per-block random stream
  };
  Block BlockAt(const Eigen::Vector2d& xy) const;
  Block BlockByIndex(int64_t ku, int64_t kv) const;

  struct RoadInfo {
    bool on_road = false;
    bool u_family = false;  // true: a road of constant u (runs along v)
    int64_t k = 0;          // road line index
    double across = 0.0;    // signed distance from the centre line, metres
    double along = 0.0;     // coordinate along the road, metres
    double width = 0.0;     // metres
    bool crossing = false;  // inside an intersection
  };
  RoadInfo RoadAt(const Eigen::Vector2d& xy) const;

  const LayoutOptions& options() const { return options_; }
  uint64_t seed() const { return seed_; }

 private:
  // Largest k with RoadCentre(k) <= c.
  int64_t LineBelow(bool u_family, double c) const;

  LayoutOptions options_;
  uint64_t seed_;
  Eigen::Vector2d centre_;
  double cos_, sin_;
};

}  // namespace aerotri::synth
