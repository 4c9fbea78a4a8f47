#pragma once
// The 3D world of a synthetic survey: bare terrain, buildings and trees, with a fast ray caster.
//
// Frame: project ENU metres (x east, y north, z up) - the computation frame of DESIGN.md §3.
// The renderer, the ground truth and the measurements all use this one frame, so the only
// transformation between the rendered images and the truth is aerotri's own camera model.
//
// Representation:
//  - terrain: a bare-earth height function z = H(x, y) (procedural fBm / ridged multifractal,
//    or a loaded DEM resampled by the caller), sampled on a regular grid of `cell_m` posts and
//    interpolated bilinearly. The grid is the "true DTM".
//  - trees: smooth crowns added to the grid (the surface grid = DTM + canopy).
//  - buildings: exact convex polyhedra (box walls with flat, gable or hip roofs) intersected
//    analytically (Cyrus-Beck clipping), found through a 2D uniform grid. They stand on
//    foundations below the terrain, so no gap appears on slopes.
// Thread safety: immutable after construction; Intersect() may be called from many threads.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/synth/layout.h"
#include "core/util/progress.h"

namespace aerotri::synth {

struct Box2 {
  double xmin = 0, ymin = 0, xmax = 0, ymax = 0;
  bool Contains(double x, double y) const {
    return x >= xmin && x <= xmax && y >= ymin && y <= ymax;
  }
  double width() const { return xmax - xmin; }
  double height() const { return ymax - ymin; }
};

// Bare-earth height (ENU z, metres) at a horizontal ENU position. Must be thread-safe.
using HeightFunction = std::function<double(double x, double y)>;

struct TerrainOptions {
  double base_height_m = 600.0;  // ENU z of the mean terrain, metres
  double relief_m = 12.0;        // amplitude of the procedural relief, metres
  double wavelength_m = 2500.0;  // wavelength of the largest relief feature, metres
  bool mountains = false;        // steep ridged relief (relief_m = peak-to-valley scale)

  std::vector<std::string> Check() const;
};
// A deterministic procedural terrain (depends on the seed only).
HeightFunction ProceduralTerrain(const TerrainOptions& options, uint64_t seed);

struct SceneOptions {
  double cell_m = 0.5;            // post spacing of the surface grid, metres
  double building_density = 1.0;  // multiplier on the buildings per block (0 = none)
  double tree_density = 1.0;      // multiplier on the trees per block (0 = none)
  double clear_radius_m = 6.0;    // no building or tree closer than this to a clear site
  LayoutOptions layout;

  std::vector<std::string> Check() const;
};

enum class RoofType : uint8_t { kFlat, kGable, kHip };

struct Building {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // ENU, metres
  Eigen::Vector2d axis{1.0, 0.0};                    // unit vector along the long side
  double half_length = 0, half_width = 0;            // metres
  double base_z = 0, eave_z = 0, ridge_z = 0;        // ENU z, metres
  RoofType roof = RoofType::kFlat;
  uint64_t hash = 0;  // per-building random stream (texture)
  // Half-spaces n . p <= d bounding the solid; (n, d) in (x, y, z, w).
  std::array<Eigen::Vector4d, 10> planes;  // hip roof: 9
  int num_planes = 0;

  // Builds the half-spaces from the fields above.
  void MakePlanes();
  // True if the 2D point lies inside the footprint (grown by `margin` metres).
  bool FootprintContains(const Eigen::Vector2d& p, double margin = 0.0) const;
  // Roof height at a point inside the footprint.
  double RoofZ(const Eigen::Vector2d& p) const;
};

struct Tree {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  // ENU, metres
  double radius = 3.0;                               // crown radius, metres
  double height = 10.0;                              // above ground, metres
};

enum class SurfaceKind : uint8_t { kGround, kTree, kRoof, kWall };

struct Hit {
  double t = 0.0;                                   // distance along the unit ray, metres
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // ENU
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  SurfaceKind kind = SurfaceKind::kGround;
  int building = -1;  // index into buildings() for kRoof / kWall
};

class Scene {
 public:
  // Samples `terrain` over `extent` and places buildings and trees from the layout (which is
  // itself a function of the seed only, so overlapping extents show the same world).
  // `clear_sites` (ENU xy) are kept free of buildings and trees (targets are painted there).
  Scene(HeightFunction terrain, const SceneOptions& options, uint64_t seed, const Box2& extent,
        const Eigen::Vector2d& layout_centre, const std::vector<Eigen::Vector2d>& clear_sites,
        Progress& progress);

  // First intersection of the ray o + t d (d unit length, t > 0). False if the ray leaves the
  // grid extent without hitting anything.
  bool Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit* hit) const;

  double Ground(double x, double y) const;   // true DTM (bilinear on the grid)
  double Surface(double x, double y) const;  // DTM + canopy (no buildings)
  // Digital surface model including roofs (for truth rasters and shadows).
  double SurfaceWithBuildings(double x, double y) const;
  const HeightFunction& terrain() const { return terrain_; }

  const Layout& layout() const { return layout_; }
  const std::vector<Building>& buildings() const { return buildings_; }
  const std::vector<Tree>& trees() const { return trees_; }
  const Box2& extent() const { return extent_; }
  const SceneOptions& options() const { return options_; }
  double min_z() const { return min_z_; }
  double max_z() const { return max_z_; }

 private:
  void PlaceObjects(const std::vector<Eigen::Vector2d>& clear_sites, uint64_t seed);
  void BuildGrids(Progress& progress);
  bool MarchHeightField(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_limit,
                        double* t_hit) const;
  bool IntersectBuildings(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_limit,
                          double* t_hit, int* index, Eigen::Vector3d* normal) const;
  float Post(const std::vector<float>& g, int i, int j) const { return g[size_t(j) * nx_ + i]; }
  double Bilinear(const std::vector<float>& g, double x, double y) const;

  HeightFunction terrain_;
  SceneOptions options_;
  Layout layout_;
  Box2 extent_;
  std::vector<Building> buildings_;
  std::vector<Tree> trees_;

  // Height grids: posts (x0 + i cell, y0 + j cell), i < nx, j < ny.
  int nx_ = 0, ny_ = 0;
  double cell_ = 1.0;
  std::vector<float> ground_, surface_;
  // Min/max of the surface over blocks of kBlock x kBlock cells (posts on the border included).
  static constexpr int kBlock = 8;
  int nbx_ = 0, nby_ = 0;
  std::vector<float> block_min_, block_max_;
  double min_z_ = 0, max_z_ = 0;

  // Buildings per cell of a coarse 2D grid (CSR layout).
  double bcell_ = 16.0;
  int bnx_ = 0, bny_ = 0;
  std::vector<int> bstart_, bindex_;
  double building_top_ = -1e300, building_base_ = 1e300;
};

}  // namespace aerotri::synth
