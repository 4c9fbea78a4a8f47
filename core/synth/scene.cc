#include "core/synth/scene.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

#include "core/synth/noise.h"
#include "core/util/error.h"

namespace aerotri::synth {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string Problem(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << field << " " << rule << " (got " << value << ")";
  return os.str();
}

}  // namespace

std::vector<std::string> TerrainOptions::Check() const {
  std::vector<std::string> p;
  if (!std::isfinite(base_height_m))
    p.push_back(Problem("base_height_m", base_height_m, "must be finite"));
  if (!(relief_m >= 0)) p.push_back(Problem("relief_m", relief_m, "must be >= 0"));
  if (!(wavelength_m > 0)) p.push_back(Problem("wavelength_m", wavelength_m, "must be positive"));
  return p;
}

std::vector<std::string> SceneOptions::Check() const {
  std::vector<std::string> p;
  if (!(cell_m > 0.01 && cell_m < 100))
    p.push_back(Problem("cell_m", cell_m, "must be in (0.01, 100)"));
  if (!(building_density >= 0))
    p.push_back(Problem("building_density", building_density, "must be >= 0"));
  if (!(tree_density >= 0)) p.push_back(Problem("tree_density", tree_density, "must be >= 0"));
  if (!(clear_radius_m >= 0))
    p.push_back(Problem("clear_radius_m", clear_radius_m, "must be >= 0"));
  if (!(layout.road_spacing_m >= 40))
    p.push_back(Problem("layout.road_spacing_m", layout.road_spacing_m, "must be >= 40"));
  return p;
}

HeightFunction ProceduralTerrain(const TerrainOptions& o, uint64_t seed) {
  const uint64_t s = Hash(seed, 0x7e88a1u);
  if (o.mountains) {
    return [o, s](double x, double y) {
      // Ridges and valleys at the main wavelength, rounded by a broad fBm, plus rocky detail.
      const double ridged = RidgedFbm(s, x, y, o.wavelength_m, 6, 0.5f);
      const double broad = Fbm(s + 50, x, y, 2.0 * o.wavelength_m, 3, 0.5f);
      return o.base_height_m + o.relief_m * (1.3 * ridged + 0.5 * broad - 0.45);
    };
  }
  return [o, s](double x, double y) {
    return o.base_height_m + o.relief_m * Fbm(s, x, y, o.wavelength_m, 9, 0.45f);
  };
}

// ---------------------------------------------------------------------------------------------
// Buildings

void Building::MakePlanes() {
  const Eigen::Vector2d a = axis, b(-axis.y(), axis.x());
  const double ac = a.dot(centre), bc = b.dot(centre);
  int n = 0;
  auto add = [&](double nx, double ny, double nz, double d) {
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    planes[n++] = Eigen::Vector4d(nx / len, ny / len, nz / len, d / len);
  };
  add(0, 0, -1, -base_z);
  add(a.x(), a.y(), 0, ac + half_length);
  add(-a.x(), -a.y(), 0, -ac + half_length);
  add(b.x(), b.y(), 0, bc + half_width);
  add(-b.x(), -b.y(), 0, -bc + half_width);
  if (roof == RoofType::kFlat || ridge_z <= eave_z) {
    add(0, 0, 1, eave_z);
  } else {
    const double s = (ridge_z - eave_z) / half_width;
    add(s * b.x(), s * b.y(), 1, ridge_z + s * bc);
    add(-s * b.x(), -s * b.y(), 1, ridge_z - s * bc);
    if (roof == RoofType::kHip) {
      const double off = half_length - half_width;
      add(s * a.x(), s * a.y(), 1, ridge_z + s * (ac + off));
      add(-s * a.x(), -s * a.y(), 1, ridge_z + s * (-ac + off));
    }
  }
  num_planes = n;
}

bool Building::FootprintContains(const Eigen::Vector2d& p, double margin) const {
  const Eigen::Vector2d r = p - centre;
  const Eigen::Vector2d b(-axis.y(), axis.x());
  return std::fabs(axis.dot(r)) <= half_length + margin &&
         std::fabs(b.dot(r)) <= half_width + margin;
}

double Building::RoofZ(const Eigen::Vector2d& p) const {
  double z = kInf;
  for (int i = 0; i < num_planes; ++i) {
    const Eigen::Vector4d& pl = planes[i];
    if (pl.z() > 1e-9) z = std::min(z, (pl.w() - pl.x() * p.x() - pl.y() * p.y()) / pl.z());
  }
  return z;
}

// Cyrus-Beck clipping of a ray against a convex solid.
static bool RayConvex(const Building& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                      double* t_hit, Eigen::Vector3d* normal) {
  double t0 = 0.0, t1 = kInf;
  int enter = -1;
  for (int i = 0; i < b.num_planes; ++i) {
    const Eigen::Vector3d n = b.planes[i].head<3>();
    const double denom = n.dot(d), num = b.planes[i].w() - n.dot(o);
    if (std::fabs(denom) < 1e-15) {
      if (num < 0) return false;
      continue;
    }
    const double t = num / denom;
    if (denom < 0) {
      if (t > t0) {
        t0 = t;
        enter = i;
      }
    } else if (t < t1) {
      t1 = t;
    }
    if (t0 > t1) return false;
  }
  if (enter < 0) return false;  // the origin is inside the solid
  *t_hit = t0;
  *normal = b.planes[enter].head<3>();
  return true;
}

// ---------------------------------------------------------------------------------------------
// Scene

Scene::Scene(HeightFunction terrain, const SceneOptions& options, uint64_t seed, const Box2& extent,
             const Eigen::Vector2d& layout_centre, const std::vector<Eigen::Vector2d>& clear_sites,
             Progress& progress)
    : terrain_(std::move(terrain)),
      options_(options),
      layout_(options.layout, seed, layout_centre),
      extent_(extent) {
  if (const auto p = options.Check(); !p.empty()) throw InputError("scene options: " + p.front());
  if (!(extent.width() > 0 && extent.height() > 0)) throw InputError("scene: empty extent");
  cell_ = options.cell_m;
  const double cells = (extent.width() / cell_ + 1) * (extent.height() / cell_ + 1);
  if (cells > 4.0e8)
    throw InputError("scene: extent " + std::to_string(extent.width()) + " x " +
                     std::to_string(extent.height()) + " m at " + std::to_string(cell_) +
                     " m cells is too large; use a coarser cell");
  PlaceObjects(clear_sites, seed);
  BuildGrids(progress);
}

void Scene::PlaceObjects(const std::vector<Eigen::Vector2d>& clear_sites, uint64_t seed) {
  const double S = options_.layout.road_spacing_m;
  double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf;
  for (double x : {extent_.xmin, extent_.xmax})
    for (double y : {extent_.ymin, extent_.ymax}) {
      const Eigen::Vector2d uv = layout_.ToUv({x, y});
      umin = std::min(umin, uv.x());
      umax = std::max(umax, uv.x());
      vmin = std::min(vmin, uv.y());
      vmax = std::max(vmax, uv.y());
    }
  const double dens_b = options_.building_density, dens_t = options_.tree_density;
  const double clear = options_.clear_radius_m;
  auto site_clear = [&](const Eigen::Vector2d& p, double radius) {
    for (const auto& s : clear_sites)
      if ((s - p).norm() < radius + clear) return false;
    return true;
  };
  Box2 grown = extent_;
  grown.xmin -= 30;
  grown.ymin -= 30;
  grown.xmax += 30;
  grown.ymax += 30;

  auto add_building = [&](const Eigen::Vector2d& uv_centre, double len_u, double len_v,
                          double height, RoofType roof, double pitch, uint64_t h) {
    Building b;
    b.centre = layout_.FromUv(uv_centre);
    if (!grown.Contains(b.centre.x(), b.centre.y())) return;
    const bool along_u = len_u >= len_v;
    b.axis = along_u ? layout_.AxisU() : layout_.AxisV();
    b.half_length = 0.5 * std::max(len_u, len_v);
    b.half_width = 0.5 * std::min(len_u, len_v);
    if (!site_clear(b.centre, std::hypot(b.half_length, b.half_width))) return;
    double gmin = kInf, gmax = -kInf;
    const Eigen::Vector2d a = b.axis, c(-a.y(), a.x());
    for (double su : {-1.0, 0.0, 1.0})
      for (double sv : {-1.0, 0.0, 1.0}) {
        const Eigen::Vector2d p = b.centre + su * b.half_length * a + sv * b.half_width * c;
        const double z = terrain_(p.x(), p.y());
        gmin = std::min(gmin, z);
        gmax = std::max(gmax, z);
      }
    b.base_z = gmin - 2.0;
    b.eave_z = gmax + height;
    b.roof = roof;
    b.ridge_z = roof == RoofType::kFlat ? b.eave_z : b.eave_z + pitch * b.half_width;
    b.hash = h;
    b.MakePlanes();
    buildings_.push_back(b);
  };
  auto add_tree = [&](const Eigen::Vector2d& uv, double radius, double height) {
    Tree t;
    t.centre = layout_.FromUv(uv);
    if (!grown.Contains(t.centre.x(), t.centre.y())) return;
    if (!site_clear(t.centre, radius)) return;
    t.radius = radius;
    t.height = height;
    trees_.push_back(t);
  };

  const int64_t ku0 = static_cast<int64_t>(std::floor(umin / S)) - 2;
  const int64_t ku1 = static_cast<int64_t>(std::floor(umax / S)) + 2;
  const int64_t kv0 = static_cast<int64_t>(std::floor(vmin / S)) - 2;
  const int64_t kv1 = static_cast<int64_t>(std::floor(vmax / S)) + 2;
  for (int64_t ku = ku0; ku <= ku1; ++ku)
    for (int64_t kv = kv0; kv <= kv1; ++kv) {
      const Layout::Block blk = layout_.BlockByIndex(ku, kv);
      if (blk.u1 < umin - 30 || blk.u0 > umax + 30 || blk.v1 < vmin - 30 || blk.v0 > vmax + 30)
        continue;
      Rng rng(blk.hash, 77);
      const double inset = 3.0;  // sidewalk
      const double u0 = blk.u0 + inset, u1 = blk.u1 - inset, v0 = blk.v0 + inset,
                   v1 = blk.v1 - inset;
      if (u1 - u0 < 10 || v1 - v0 < 10) continue;
      const double depth = v1 - v0;
      switch (blk.use) {
        case LandUse::kUrban:
        case LandUse::kSuburban: {
          const bool urban = blk.use == LandUse::kUrban;
          // Urban blocks are filled with rows of about 32 m; suburban ones have two rows of
          // houses facing their roads.
          const int rows =
              urban ? std::max(1, static_cast<int>(depth / 32.0)) : (depth > 40 ? 2 : 1);
          const double row_depth = depth / rows;
          for (int r = 0; r < rows; ++r) {
            double u = u0;
            while (u < u1 - 8) {
              const double lot =
                  std::min(urban ? rng.Uniform(16, 34) : rng.Uniform(16, 24), u1 - u);
              const uint64_t h = rng.Next();
              if (rng.Uniform() < (urban ? 0.85 : 0.8) * dens_b) {
                // Row 0 faces the v0 road, row 1 the v1 road.
                const double front = urban ? v0 + r * row_depth : (r == 0 ? v0 : v1);
                const double dir = urban || r == 0 ? 1.0 : -1.0;
                double lu, lv, height, pitch = 0.0, setback;
                RoofType roof;
                if (urban) {
                  lu = lot - rng.Uniform(1.5, 4.0);
                  lv = row_depth - rng.Uniform(3.0, 9.0);
                  height = rng.Uniform(9.0, 27.0);
                  roof = rng.Uniform() < 0.7 ? RoofType::kFlat : RoofType::kGable;
                  pitch = rng.Uniform(0.5, 0.9);
                  setback = 0.5 * (row_depth - lv) + rng.Uniform(-1.0, 1.0);
                } else {
                  lu = std::min(lot - 5.0, rng.Uniform(9.0, 14.0));
                  lv = rng.Uniform(8.0, 11.5);
                  height = rng.Uniform(3.0, 6.5);
                  roof = rng.Uniform() < 0.6 ? RoofType::kGable : RoofType::kHip;
                  pitch = rng.Uniform(0.55, 1.0);
                  setback = rng.Uniform(4.0, 8.0);
                }
                if (lu > 5 && lv > 5) {
                  const double cu = u + 0.5 * lot + rng.Uniform(-0.5, 0.5);
                  const double cv = front + dir * (setback + 0.5 * lv);
                  add_building({cu, cv}, lu, lv, height, roof, pitch, h);
                  // Garden / courtyard trees behind the house.
                  const int trees = static_cast<int>(rng.Uniform(0, urban ? 1.2 : 3.0) * dens_t);
                  for (int t = 0; t < trees; ++t) {
                    const double tv = front + dir * (setback + lv + rng.Uniform(3.0, 10.0));
                    const double tu = u + rng.Uniform(2.0, lot - 2.0);
                    if ((dir > 0 && tv < front + row_depth - 1) ||
                        (dir < 0 && tv > front - row_depth + 1)) {
                      const double tree_height = rng.Uniform(5.0, 12.0);
                      const double crown = rng.Uniform(1.8, 4.0);
                      add_tree({tu, tv}, crown, tree_height);
                    }
                  }
                }
              }
              u += lot;
            }
          }
          break;
        }
        case LandUse::kPark: {
          const int n = static_cast<int>((u1 - u0) * (v1 - v0) / 350.0 * dens_t);
          for (int i = 0; i < n; ++i) {
            const double tree_height = rng.Uniform(8.0, 18.0);
            const double crown = rng.Uniform(2.5, 5.5);
            const double tu = rng.Uniform(u0, u1);
            const double tv = rng.Uniform(v0, v1);
            add_tree({tu, tv}, crown, tree_height);
          }
          break;
        }
        case LandUse::kForest: {
          const double g = 6.0;
          for (double tu = u0 + 2; tu < u1 - 2; tu += g)
            for (double tv = v0 + 2; tv < v1 - 2; tv += g)
              if (rng.Uniform() < 0.85 * dens_t) {
                const double tree_height = rng.Uniform(14.0, 26.0);
                const double crown = rng.Uniform(2.5, 4.5);
                const double du = rng.Uniform(-2.0, 2.0);
                const double dv = rng.Uniform(-2.0, 2.0);
                add_tree({tu + du, tv + dv}, crown, tree_height);
              }
          break;
        }
        case LandUse::kField: {
          if (rng.Uniform() < 0.35) {  // hedgerow along one edge
            for (double tu = u0 + 3; tu < u1 - 3; tu += rng.Uniform(5.0, 11.0))
              if (rng.Uniform() < dens_t) {
                const double tree_height = rng.Uniform(6.0, 14.0);
                const double crown = rng.Uniform(2.0, 4.0);
                add_tree({tu, v0 + 1.5}, crown, tree_height);
              }
          }
          break;
        }
      }
    }
  (void)seed;
}

double Scene::Bilinear(const std::vector<float>& g, double x, double y) const {
  double fx = (x - extent_.xmin) / cell_, fy = (y - extent_.ymin) / cell_;
  fx = std::clamp(fx, 0.0, nx_ - 1.000001);
  fy = std::clamp(fy, 0.0, ny_ - 1.000001);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const double ax = fx - i, ay = fy - j;
  const float* r0 = &g[size_t(j) * nx_ + i];
  const float* r1 = r0 + nx_;
  return (1 - ay) * ((1 - ax) * r0[0] + ax * r0[1]) + ay * ((1 - ax) * r1[0] + ax * r1[1]);
}

double Scene::Ground(double x, double y) const {
  return Bilinear(ground_, x, y);
}
double Scene::Surface(double x, double y) const {
  return Bilinear(surface_, x, y);
}

double Scene::SurfaceWithBuildings(double x, double y) const {
  double z = Surface(x, y);
  const int i = static_cast<int>((x - extent_.xmin) / bcell_),
            j = static_cast<int>((y - extent_.ymin) / bcell_);
  if (i < 0 || j < 0 || i >= bnx_ || j >= bny_) return z;
  const int c = j * bnx_ + i;
  for (int k = bstart_[c]; k < bstart_[c + 1]; ++k) {
    const Building& b = buildings_[bindex_[k]];
    if (b.FootprintContains({x, y})) z = std::max(z, b.RoofZ({x, y}));
  }
  return z;
}

void Scene::BuildGrids(Progress& progress) {
  nx_ = static_cast<int>(std::ceil(extent_.width() / cell_)) + 1;
  ny_ = static_cast<int>(std::ceil(extent_.height() / cell_)) + 1;
  extent_.xmax = extent_.xmin + (nx_ - 1) * cell_;
  extent_.ymax = extent_.ymin + (ny_ - 1) * cell_;
  ground_.assign(size_t(nx_) * ny_, 0.0f);

  // The terrain function may be expensive (fBm): sample rows on all cores.
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  std::atomic<int> next_row{0};
  ProgressCounter counter(progress, size_t(ny_), "sampling terrain");
  auto work = [&] {
    for (int j; (j = next_row.fetch_add(1)) < ny_;) {
      if (progress.IsCancelled()) return;
      const double y = extent_.ymin + j * cell_;
      for (int i = 0; i < nx_; ++i)
        ground_[size_t(j) * nx_ + i] = static_cast<float>(terrain_(extent_.xmin + i * cell_, y));
      counter.Tick();
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  progress.ThrowIfCancelled();

  // Trees: ellipsoidal crowns on a trunk, with a lumpy surface.
  surface_ = ground_;
  const uint64_t lump_seed = Hash(layout_.seed(), 0x7733u);
  for (const Tree& t : trees_) {
    const double zc = Ground(t.centre.x(), t.centre.y());
    const int i0 = std::max(0, static_cast<int>((t.centre.x() - t.radius - extent_.xmin) / cell_));
    const int i1 =
        std::min(nx_ - 1, static_cast<int>((t.centre.x() + t.radius - extent_.xmin) / cell_) + 1);
    const int j0 = std::max(0, static_cast<int>((t.centre.y() - t.radius - extent_.ymin) / cell_));
    const int j1 =
        std::min(ny_ - 1, static_cast<int>((t.centre.y() + t.radius - extent_.ymin) / cell_) + 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double x = extent_.xmin + i * cell_, y = extent_.ymin + j * cell_;
        const double r = std::hypot(x - t.centre.x(), y - t.centre.y()) / t.radius;
        if (r >= 1.0) continue;
        const double lump = 0.12 * t.radius * GradientNoise(lump_seed, x / 0.9, y / 0.9);
        const double z = zc + t.height * (0.4 + 0.6 * std::sqrt(1.0 - r * r)) + lump * (1 - r);
        float& s = surface_[size_t(j) * nx_ + i];
        s = std::max(s, static_cast<float>(z));
      }
  }

  nbx_ = (nx_ - 2) / kBlock + 1;
  nby_ = (ny_ - 2) / kBlock + 1;
  block_min_.assign(size_t(nbx_) * nby_, std::numeric_limits<float>::max());
  block_max_.assign(size_t(nbx_) * nby_, std::numeric_limits<float>::lowest());
  for (int bj = 0; bj < nby_; ++bj)
    for (int bi = 0; bi < nbx_; ++bi) {
      float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
      for (int j = bj * kBlock; j <= std::min(ny_ - 1, (bj + 1) * kBlock); ++j)
        for (int i = bi * kBlock; i <= std::min(nx_ - 1, (bi + 1) * kBlock); ++i) {
          const float s = Post(surface_, i, j);
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
      block_min_[size_t(bj) * nbx_ + bi] = lo;
      block_max_[size_t(bj) * nbx_ + bi] = hi;
    }
  min_z_ = *std::min_element(block_min_.begin(), block_min_.end());
  max_z_ = *std::max_element(block_max_.begin(), block_max_.end());

  // Buildings into a coarse grid (CSR).
  bnx_ = static_cast<int>(std::ceil(extent_.width() / bcell_)) + 1;
  bny_ = static_cast<int>(std::ceil(extent_.height() / bcell_)) + 1;
  std::vector<std::vector<int>> cells(size_t(bnx_) * bny_);
  for (size_t k = 0; k < buildings_.size(); ++k) {
    const Building& b = buildings_[k];
    const double r = std::hypot(b.half_length, b.half_width);
    const int i0 = std::max(0, static_cast<int>((b.centre.x() - r - extent_.xmin) / bcell_));
    const int i1 = std::min(bnx_ - 1, static_cast<int>((b.centre.x() + r - extent_.xmin) / bcell_));
    const int j0 = std::max(0, static_cast<int>((b.centre.y() - r - extent_.ymin) / bcell_));
    const int j1 = std::min(bny_ - 1, static_cast<int>((b.centre.y() + r - extent_.ymin) / bcell_));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) cells[size_t(j) * bnx_ + i].push_back(static_cast<int>(k));
    building_top_ = std::max(building_top_, b.ridge_z);
    building_base_ = std::min(building_base_, b.base_z);
  }
  bstart_.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c)
    bstart_[c + 1] = bstart_[c] + static_cast<int>(cells[c].size());
  bindex_.clear();
  bindex_.reserve(bstart_.back());
  for (const auto& c : cells) bindex_.insert(bindex_.end(), c.begin(), c.end());
  if (!buildings_.empty()) max_z_ = std::max(max_z_, building_top_);
}

// Clips the ray to an axis-aligned box; returns the parameter interval.
static bool ClipBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                    const Eigen::Vector3d& hi, double* t0, double* t1) {
  double a = 0.0, b = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(d[k]) < 1e-15) {
      if (o[k] < lo[k] || o[k] > hi[k]) return false;
      continue;
    }
    double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    a = std::max(a, ta);
    b = std::min(b, tb);
  }
  *t0 = a;
  *t1 = b;
  return a <= b;
}

bool Scene::MarchHeightField(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_limit,
                             double* t_hit) const {
  double ta, tb;
  if (!ClipBox(o, d, {extent_.xmin, extent_.ymin, min_z_ - 0.01},
               {extent_.xmax, extent_.ymax, max_z_ + 0.01}, &ta, &tb))
    return false;
  tb = std::min(tb, t_limit);
  if (ta > tb) return false;

  const double hs = std::hypot(d.x(), d.y());
  const double dt = 0.5 * cell_ / std::max(hs, 1e-9);
  auto f = [&](double t) {
    return o.z() + d.z() * t - Bilinear(surface_, o.x() + d.x() * t, o.y() + d.y() * t);
  };
  // Marches [s0, s1] for the first sign change of f and refines it.
  auto march = [&](double s0, double s1, double* out) {
    double tp = s0, fp = f(s0);
    if (fp <= 0) {
      *out = s0;
      return true;
    }
    while (tp < s1) {
      const double tn = std::min(tp + dt, s1);
      const double fn = f(tn);
      if (fn <= 0) {
        // Illinois false position: the surface is bilinear between posts, so this converges
        // in a few steps; near-vertical rays see an almost linear f and finish at once.
        double lo = tp, hi = tn, flo = fp, fhi = fn;
        int side = 0;
        for (int it = 0; it < 8; ++it) {
          const double tm = lo + (hi - lo) * flo / std::max(flo - fhi, 1e-300);
          const double fm = f(tm);
          if (std::fabs(fm) < 1e-4) {
            *out = tm;
            return true;
          }
          if (fm > 0) {
            lo = tm;
            flo = fm;
            if (side == 1) fhi *= 0.5;
            side = 1;
          } else {
            hi = tm;
            fhi = fm;
            if (side == -1) flo *= 0.5;
            side = -1;
          }
        }
        *out = lo + (hi - lo) * flo / std::max(flo - fhi, 1e-300);
        return true;
      }
      tp = tn;
      fp = fn;
    }
    return false;
  };

  const double bsize = kBlock * cell_;
  const Eigen::Vector3d p = o + d * ta;
  int bx = std::clamp(static_cast<int>((p.x() - extent_.xmin) / bsize), 0, nbx_ - 1);
  int by = std::clamp(static_cast<int>((p.y() - extent_.ymin) / bsize), 0, nby_ - 1);
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  double tmx = kInf, tmy = kInf, tdx = kInf, tdy = kInf;
  if (std::fabs(d.x()) > 1e-15) {
    tmx = (extent_.xmin + (bx + (sx > 0)) * bsize - o.x()) / d.x();
    tdx = bsize / std::fabs(d.x());
  }
  if (std::fabs(d.y()) > 1e-15) {
    tmy = (extent_.ymin + (by + (sy > 0)) * bsize - o.y()) / d.y();
    tdy = bsize / std::fabs(d.y());
  }
  double t = ta;
  while (t <= tb) {
    const double te = std::min({tmx, tmy, tb});
    const size_t bk = size_t(by) * nbx_ + bx;
    const double bmax = block_max_[bk], bmin = block_min_[bk];
    double s0 = t, s1 = te;
    if (d.z() < 0) {
      s0 = std::max(s0, (bmax - o.z()) / d.z());
      s1 = std::min(s1, (bmin - o.z()) / d.z() + 1e-9);
    } else if (d.z() > 0) {
      s1 = std::min(s1, (bmax - o.z()) / d.z() + 1e-9);
    } else if (o.z() > bmax) {
      s1 = s0 - 1;
    }
    if (s0 <= s1 && march(s0, s1, t_hit)) return true;
    if (te >= tb) break;
    if (tmx < tmy) {
      bx += sx;
      t = tmx;
      tmx += tdx;
      if (bx < 0 || bx >= nbx_) break;
    } else {
      by += sy;
      t = tmy;
      tmy += tdy;
      if (by < 0 || by >= nby_) break;
    }
  }
  return false;
}

bool Scene::IntersectBuildings(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_limit,
                               double* t_hit, int* index, Eigen::Vector3d* normal) const {
  if (buildings_.empty()) return false;
  double ta, tb;
  if (!ClipBox(o, d, {extent_.xmin, extent_.ymin, building_base_},
               {extent_.xmin + bnx_ * bcell_, extent_.ymin + bny_ * bcell_, building_top_ + 0.01},
               &ta, &tb))
    return false;
  tb = std::min(tb, t_limit);
  if (ta > tb) return false;
  const Eigen::Vector3d p = o + d * ta;
  int cx = std::clamp(static_cast<int>((p.x() - extent_.xmin) / bcell_), 0, bnx_ - 1);
  int cy = std::clamp(static_cast<int>((p.y() - extent_.ymin) / bcell_), 0, bny_ - 1);
  const int sx = d.x() > 0 ? 1 : -1, sy = d.y() > 0 ? 1 : -1;
  double tmx = kInf, tmy = kInf, tdx = kInf, tdy = kInf;
  if (std::fabs(d.x()) > 1e-15) {
    tmx = (extent_.xmin + (cx + (sx > 0)) * bcell_ - o.x()) / d.x();
    tdx = bcell_ / std::fabs(d.x());
  }
  if (std::fabs(d.y()) > 1e-15) {
    tmy = (extent_.ymin + (cy + (sy > 0)) * bcell_ - o.y()) / d.y();
    tdy = bcell_ / std::fabs(d.y());
  }
  double best = t_limit;
  bool found = false;
  double t = ta;
  while (t <= tb) {
    const double te = std::min({tmx, tmy, tb});
    const int c = cy * bnx_ + cx;
    for (int k = bstart_[c]; k < bstart_[c + 1]; ++k) {
      double th;
      Eigen::Vector3d n;
      if (RayConvex(buildings_[bindex_[k]], o, d, &th, &n) && th < best) {
        best = th;
        *index = bindex_[k];
        *normal = n;
        found = true;
      }
    }
    if (found && best <= te) break;
    if (te >= tb) break;
    if (tmx < tmy) {
      cx += sx;
      t = tmx;
      tmx += tdx;
      if (cx < 0 || cx >= bnx_) break;
    } else {
      cy += sy;
      t = tmy;
      tmy += tdy;
      if (cy < 0 || cy >= bny_) break;
    }
  }
  if (found) *t_hit = best;
  return found;
}

bool Scene::Intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Hit* hit) const {
  double tg = kInf;
  const bool ground = MarchHeightField(o, d, kInf, &tg);
  double tbld = kInf;
  int index = -1;
  Eigen::Vector3d nb;
  const bool building = IntersectBuildings(o, d, ground ? tg : kInf, &tbld, &index, &nb);
  if (!ground && !building) return false;
  if (building && tbld <= tg) {
    hit->t = tbld;
    hit->point = o + d * tbld;
    hit->normal = nb;
    hit->building = index;
    hit->kind = nb.z() > 0.3 ? SurfaceKind::kRoof : SurfaceKind::kWall;
    return true;
  }
  hit->t = tg;
  hit->point = o + d * tg;
  hit->building = -1;
  const double x = hit->point.x(), y = hit->point.y(), e = 0.5 * cell_;
  const double gx = Surface(x + e, y) - Surface(x - e, y);
  const double gy = Surface(x, y + e) - Surface(x, y - e);
  hit->normal = Eigen::Vector3d(-gx / (2 * e), -gy / (2 * e), 1.0).normalized();
  hit->kind = hit->point.z() - Ground(x, y) > 0.25 ? SurfaceKind::kTree : SurfaceKind::kGround;
  return true;
}

}  // namespace aerotri::synth
