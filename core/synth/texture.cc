#include "core/synth/texture.h"

#include <algorithm>
#include <cmath>

#include "core/synth/noise.h"

namespace aerotri::synth {
namespace {

inline float Clamp01(double v) {
  return static_cast<float>(std::clamp(v, 0.0, 1.0));
}
// Coverage of the interval [a, b] at x, with edges blurred over the footprint (box filter).
inline float Band(double x, double a, double b, double fp) {
  const double w = std::max(fp, 1e-6);
  return Clamp01((x - a) / w + 0.5) * Clamp01((b - x) / w + 0.5);
}
// Periodic stripes of width duty * period; their mean when the period is below the footprint.
inline float Stripes(double x, double period, double duty, double fp) {
  if (period < 1.5 * fp) return static_cast<float>(duty);
  const double f = x / period - std::floor(x / period);
  const double w = fp / period;
  const float cover =
      Band(f, 0.0, duty, w) + Band(f, 1.0, 1.0 + duty, w) + Band(f, -1.0, duty - 1.0, w);
  const float fade = Clamp01(period / fp / 1.5 - 1.0);  // fade out towards the limit
  return static_cast<float>(fade * cover + (1 - fade) * duty);
}
inline Rgb Mix(const Rgb& a, const Rgb& b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}
inline Rgb Scale(const Rgb& a, float s) {
  return {a.r * s, a.g * s, a.b * s};
}
inline Rgb Grey(float v) {
  return {v, v, v};
}
inline float Pick(uint64_t h, float lo, float hi) {
  return lo + (hi - lo) * static_cast<float>(ToUnit(h));
}

// Sparse small blobs (stones, bushes, stains, manholes): one per cell of `cell` metres with
// probability `prob`, inside its cell. Returns the coverage; *tone receives its brightness.
inline float Clutter(uint64_t seed, double x, double y, double cell, double prob, double fp,
                     float* tone) {
  const double ci = std::floor(x / cell), cj = std::floor(y / cell);
  const uint64_t h = Hash(seed, static_cast<uint64_t>(static_cast<int64_t>(ci)),
                          static_cast<uint64_t>(static_cast<int64_t>(cj)));
  if (ToUnit(h) >= prob) return 0.0f;
  const double cx = (ci + 0.3 + 0.4 * ToUnit(h >> 8)) * cell;
  const double cy = (cj + 0.3 + 0.4 * ToUnit(h >> 20)) * cell;
  const double r = cell * (0.06 + 0.2 * ToUnit(h >> 32));
  *tone = static_cast<float>(ToUnit(h >> 44));
  return Clamp01((r - std::hypot(x - cx, y - cy)) / std::max(fp, 1e-6) + 0.5);
}

const Rgb kCarColours[] = {{0.80f, 0.80f, 0.80f}, {0.05f, 0.05f, 0.06f}, {0.45f, 0.46f, 0.48f},
                           {0.55f, 0.07f, 0.06f}, {0.08f, 0.15f, 0.45f}, {0.70f, 0.70f, 0.72f},
                           {0.20f, 0.22f, 0.25f}, {0.75f, 0.60f, 0.10f}};

}  // namespace

Texturer::Texturer(const Scene& scene, std::vector<Target> targets, uint64_t seed)
    : scene_(scene), targets_(std::move(targets)), seed_(Hash(seed, 0x7e47u)) {
  const Box2& e = scene.extent();
  tx0_ = e.xmin;
  ty0_ = e.ymin;
  tnx_ = static_cast<int>(e.width() / tcell_) + 1;
  tny_ = static_cast<int>(e.height() / tcell_) + 1;
  tgrid_.assign(size_t(tnx_) * tny_, {});
  for (size_t k = 0; k < targets_.size(); ++k) {
    const Target& t = targets_[k];
    const double r = t.size_m * 1.5;
    for (int j = std::max(0, int((t.centre.y() - r - ty0_) / tcell_));
         j <= std::min(tny_ - 1, int((t.centre.y() + r - ty0_) / tcell_)); ++j)
      for (int i = std::max(0, int((t.centre.x() - r - tx0_) / tcell_));
           i <= std::min(tnx_ - 1, int((t.centre.x() + r - tx0_) / tcell_)); ++i)
        tgrid_[size_t(j) * tnx_ + i].push_back(static_cast<int>(k));
  }
}

bool Texturer::TargetAlbedo(const Eigen::Vector2d& p, float* value) const {
  const int i = static_cast<int>((p.x() - tx0_) / tcell_),
            j = static_cast<int>((p.y() - ty0_) / tcell_);
  if (i < 0 || j < 0 || i >= tnx_ || j >= tny_) return false;
  for (int k : tgrid_[size_t(j) * tnx_ + i]) {
    const Target& t = targets_[k];
    const double dx = std::fabs(p.x() - t.centre.x()), dy = std::fabs(p.y() - t.centre.y());
    const double s = 0.5 * t.size_m;
    if (dx > 2 * s || dy > 2 * s) continue;
    // Black surround (2x the white side), white square, black centre dot (1/5 of the side).
    float v = 0.04f;
    if (dx <= s && dy <= s) v = 0.92f;
    if (std::hypot(dx, dy) <= 0.1 * t.size_m) v = 0.04f;
    *value = v;
    return true;
  }
  return false;
}

Rgb Texturer::GroundAlbedo(const Eigen::Vector2d& p, double fp) const {
  float target;
  if (TargetAlbedo(p, &target)) return Grey(target);
  const Layout& L = scene_.layout();
  const double x = p.x(), y = p.y();
  // Fractal grain shared by all ground materials, band-limited to the footprint.
  const float grain = Fbm(seed_ + 1, x, y, 8.0, 9, 0.75f, 2.0 * fp);
  const float broad = Fbm(seed_ + 2, x, y, 120.0, 5, 0.5f, 2.0 * fp);
  Rgb c;
  const Layout::RoadInfo road = L.RoadAt(p);
  if (road.on_road) {
    c = Grey(0.14f * (1.0f + 0.4f * grain + 0.15f * broad));
    float tone = 0.0f;
    const float patch = Clutter(seed_ + 20, x, y, 5.0, 0.25, fp, &tone);
    c = Mix(c, Grey(0.06f + 0.25f * tone), patch);
    const double half = 0.5 * road.width;
    if (!road.crossing) {
      // Dashed centre line and solid edge lines.
      const float centre = Band(road.across, -0.08, 0.08, fp) * Stripes(road.along, 9.0, 0.33, fp);
      const float edge = Band(std::fabs(road.across), half - 0.65, half - 0.5, fp);
      c = Mix(c, Grey(0.8f), std::max(centre, edge));
      // Parked and moving cars in 7.5 m slots per lane.
      const int lane = road.across > 0 ? 1 : 0;
      const double slot_len = 7.5;
      const double slot = std::floor(road.along / slot_len);
      const uint64_t h =
          Hash(seed_, road.u_family ? 11 : 12, static_cast<uint64_t>(road.k) * 2 + lane,
               static_cast<uint64_t>(static_cast<int64_t>(slot)));
      if (ToUnit(h) < 0.28) {
        const double ca = (slot + 0.5) * slot_len + (ToUnit(h >> 7) - 0.5) * 2.0;
        const double cc = (lane ? 1 : -1) * 0.25 * road.width;
        const double da = road.along - ca, dc = road.across - cc;
        const float body = Band(da, -2.2, 2.2, fp) * Band(dc, -0.9, 0.9, fp);
        if (body > 0) {
          const Rgb paint = kCarColours[(h >> 20) & 7];
          const double front = (lane ? 1 : -1) * da;  // driving direction
          const float glass = Band(front, 0.5, 1.3, fp) * Band(dc, -0.75, 0.75, fp) +
                              Band(front, -1.9, -1.4, fp) * Band(dc, -0.7, 0.7, fp);
          Rgb car = Mix(paint, Grey(0.06f), std::min(1.0f, glass));
          c = Mix(c, car, body);
        }
      }
    }
    return c;
  }

  const Layout::Block blk = L.BlockAt(p);
  const Eigen::Vector2d uv = L.ToUv(p);
  const double du = std::min(uv.x() - blk.u0, blk.u1 - uv.x());
  const double dv = std::min(uv.y() - blk.v0, blk.v1 - uv.y());
  const double edge = std::min(du, dv);
  const uint64_t bh = blk.hash;
  const bool built = blk.use == LandUse::kUrban || blk.use == LandUse::kSuburban;
  if (built && edge < 3.0) {
    // Sidewalk: concrete slabs with joints, a kerb line at the road.
    c = Grey(0.50f * (1.0f + 0.12f * grain));
    const float joints = std::max(Stripes(uv.x(), 1.5, 0.05, fp), Stripes(uv.y(), 1.5, 0.05, fp));
    c = Mix(c, Grey(0.30f), 0.7f * joints);
    c = Mix(c, Grey(0.75f), Band(edge, 0.0, 0.2, fp));
    return c;
  }
  switch (blk.use) {
    case LandUse::kUrban: {
      // Paved courts with parking bays and some grass.
      const float paved = Pick(bh, 0.28f, 0.45f);
      c = {paved * 1.02f, paved, paved * 0.95f};
      c = Scale(c, 1.0f + 0.45f * grain + 0.15f * broad);
      float tone = 0.0f;
      const float stain = Clutter(seed_ + 21, x, y, 3.0, 0.35, fp, &tone);
      c = Mix(c, Grey(0.08f + 0.7f * tone), stain);
      const float bays = Stripes(uv.x(), 2.6, 0.05, fp) *
                         Band(std::fmod(std::fabs(uv.y() - blk.v0), 40.0), 5, 10, fp);
      c = Mix(c, Grey(0.85f), 0.8f * bays);
      const float green = Clamp01((Fbm(seed_ + 3, x, y, 30.0, 3, 0.5f) - 0.25f) * 6.0f);
      c = Mix(c, Rgb{0.16f, 0.30f, 0.10f}, green * 0.8f);
      break;
    }
    case LandUse::kSuburban: {
      // Lawns with mowing stripes, paths, flower beds.
      c = Rgb{0.17f, 0.33f, 0.11f};
      c = Scale(
          c, 1.0f + 0.35f * grain + 0.15f * broad + 0.08f * (Stripes(uv.x(), 1.2, 0.5, fp) - 0.5f));
      const float bed = Clamp01((Fbm(seed_ + 4, x, y, 12.0, 3, 0.5f) - 0.35f) * 8.0f);
      c = Mix(c, Rgb{0.35f, 0.25f, 0.18f}, bed * 0.8f);
      float tone = 0.0f;
      const float bush = Clutter(seed_ + 22, x, y, 4.0, 0.3, fp, &tone);
      c = Mix(c, tone > 0.5f ? Rgb{0.06f, 0.14f, 0.05f} : Rgb{0.6f, 0.55f, 0.45f}, bush);
      const float path = Band(std::fmod(std::fabs(uv.x() - blk.u0), 20.0), 9.0, 10.5, fp);
      c = Mix(c, Grey(0.55f), path);
      break;
    }
    case LandUse::kField: {
      // Parcels across the block; each parcel has its own crop, row spacing and direction.
      const int parcels = 1 + static_cast<int>(ToUnit(Hash(bh, 21)) * 3.0);
      const double w = (blk.u1 - blk.u0) / parcels;
      const int k = std::clamp(static_cast<int>((uv.x() - blk.u0) / w), 0, parcels - 1);
      const uint64_t ph = Hash(bh, 22, static_cast<uint64_t>(k));
      static const Rgb kCrops[] = {{0.36f, 0.27f, 0.19f},
                                   {0.22f, 0.36f, 0.11f},
                                   {0.55f, 0.50f, 0.28f},
                                   {0.30f, 0.42f, 0.16f},
                                   {0.45f, 0.35f, 0.22f}};
      c = kCrops[(ph >> 5) % 5];
      const bool along_u = (ph & 1) != 0;
      const double row_coord = along_u ? uv.y() : uv.x();
      const double spacing = Pick(ph >> 9, 0.9f, 3.0f);
      const float rows = Stripes(row_coord, spacing, 0.45, fp);
      c = Scale(c, 1.0f + 0.3f * grain + 0.25f * broad + 0.35f * (rows - 0.45f));
      // Tramlines of the sprayer, 20-24 m apart.
      const double tram = Pick(ph >> 17, 20.0f, 24.0f);
      const double tc = std::fmod(std::fabs(row_coord), tram);
      const float tl = Band(tc, 1.0, 1.4, fp) + Band(tc, 2.8, 3.2, fp);
      c = Mix(c, Rgb{0.30f, 0.25f, 0.18f}, 0.7f * std::min(1.0f, tl));
      float tone = 0.0f;
      const float stone = Clutter(seed_ + 23, x, y, 6.0, 0.15, fp, &tone);
      c = Mix(c, Grey(0.2f + 0.4f * tone), stone);
      // Parcel border strip.
      c = Mix(c, Rgb{0.28f, 0.34f, 0.15f}, Band(uv.x() - blk.u0 - k * w, -0.5, 0.8, fp));
      break;
    }
    case LandUse::kPark: {
      c = Rgb{0.15f, 0.30f, 0.10f};
      c = Scale(c, 1.0f + 0.45f * grain + 0.2f * broad);
      float tone = 0.0f;
      const float bush = Clutter(seed_ + 24, x, y, 5.0, 0.3, fp, &tone);
      c = Mix(c, Rgb{0.05f + 0.1f * tone, 0.12f + 0.1f * tone, 0.04f}, bush);
      // Gravel paths on a diagonal grid.
      const double d1 = std::fmod(std::fabs(uv.x() + uv.y()), 45.0),
                   d2 = std::fmod(std::fabs(uv.x() - uv.y()), 45.0);
      const float path = std::max(Band(d1, 0, 2.5, fp), Band(d2, 0, 2.5, fp));
      c = Mix(c, Grey(0.58f * (1.0f + 0.15f * grain)), path);
      break;
    }
    case LandUse::kForest: {
      c = Rgb{0.10f, 0.16f, 0.07f};
      c = Scale(c, 1.0f + 0.4f * grain);
      break;
    }
  }
  return c;
}

Rgb Texturer::RoofAlbedo(const Building& b, const Eigen::Vector3d& p, double fp) const {
  const Eigen::Vector2d r = p.head<2>() - b.centre;
  const Eigen::Vector2d perp(-b.axis.y(), b.axis.x());
  const double a = b.axis.dot(r), c = perp.dot(r);
  const uint64_t h = b.hash;
  const float grain = Fbm(seed_ + 5, p.x(), p.y(), 4.0, 8, 0.6f, 2.0 * fp);
  if (b.roof == RoofType::kFlat) {
    // Gravel or membrane with parapet, HVAC boxes and skylights on a 5 m grid.
    const float base = Pick(h, 0.25f, 0.6f);
    Rgb col = {base, base * 0.98f, base * 0.95f};
    col = Scale(col, 1.0f + 0.35f * grain);
    const double ea = b.half_length - std::fabs(a), ec = b.half_width - std::fabs(c);
    col = Mix(col, Grey(0.75f), Band(std::min(ea, ec), -1.0, 0.5, fp));
    const double cell = 5.0;
    const double ga = std::floor((a + b.half_length) / cell),
                 gc = std::floor((c + b.half_width) / cell);
    const uint64_t ch = Hash(h, 31, static_cast<uint64_t>(ga) * 977 + static_cast<uint64_t>(gc));
    if (ToUnit(ch) < 0.22 && ea > 1.5 && ec > 1.5) {
      const double la = (a + b.half_length) - (ga + 0.5) * cell,
                   lc = (c + b.half_width) - (gc + 0.5) * cell;
      const double sa = Pick(ch >> 8, 0.6f, 1.8f), sc = Pick(ch >> 16, 0.6f, 1.8f);
      const float box = Band(la, -sa, sa, fp) * Band(lc, -sc, sc, fp);
      const Rgb kind = ((ch >> 24) & 1) ? Grey(0.85f) : Rgb{0.10f, 0.12f, 0.16f};
      col = Mix(col, kind, box);
    }
    return col;
  }
  // Tiles: rows across the slope (0.33 m), colour per building, dirt from the fBm.
  static const Rgb kTiles[] = {{0.50f, 0.22f, 0.15f},
                               {0.42f, 0.18f, 0.14f},
                               {0.22f, 0.22f, 0.24f},
                               {0.55f, 0.30f, 0.20f},
                               {0.30f, 0.20f, 0.18f}};
  Rgb col = kTiles[h % 5];
  const float rows = Stripes(std::fabs(c), 0.33, 0.25, fp);
  const float cols = Stripes(a, 0.25, 0.15, fp);
  col = Scale(col, 1.0f + 0.3f * grain - 0.35f * rows - 0.15f * cols);
  // Ridge cap and a chimney / dormer window.
  col = Mix(col, Grey(0.2f), Band(std::fabs(c), 0.0, 0.25, fp));
  const double ca = Pick(h >> 11, -0.6f, 0.6f) * b.half_length,
               cc = 0.45 * b.half_width * (((h >> 30) & 1) ? 1 : -1);
  col = Mix(col, Grey(0.12f), Band(a - ca, -0.5, 0.5, fp) * Band(c - cc, -0.5, 0.5, fp));
  const double wa = Pick(h >> 37, -0.5f, 0.5f) * b.half_length;
  col = Mix(col, Rgb{0.10f, 0.14f, 0.20f},
            Band(a - wa, -0.6, 0.6, fp) *
                Band(-c * (((h >> 30) & 1) ? 1 : -1) - 0.5 * b.half_width, -0.5, 0.5, fp));
  return col;
}

Rgb Texturer::WallAlbedo(const Building& b, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                         double fp) const {
  // Plaster with a window grid: 3.1 m storeys, windows 1.2 x 1.4 m every 2.6 m.
  const uint64_t h = b.hash;
  const float base = Pick(h >> 3, 0.5f, 0.8f);
  Rgb col = {base, base * 0.95f, base * 0.85f};
  const Eigen::Vector2d t(-n.y(), n.x());
  const double s = t.dot(p.head<2>() - b.centre);
  const double z = p.z() - (b.eave_z - 0.5);
  const float grain = Fbm(seed_ + 6, s, p.z(), 3.0, 6, 0.6f, 2.0 * fp);
  col = Scale(col, 1.0f + 0.2f * grain);
  if (z < -1.5 && p.z() > scene_.Ground(p.x(), p.y()) + 1.0) {
    const double zs = std::fmod(-z, 3.1), ss = std::fmod(std::fabs(s), 2.6);
    const float win = Band(zs, 0.9, 2.3, fp) * Band(ss, 0.7, 1.9, fp);
    col = Mix(col, Rgb{0.08f, 0.10f, 0.14f}, win);
  }
  return col;
}

Rgb Texturer::TreeAlbedo(const Eigen::Vector3d& p, double fp) const {
  // Leaves: strong high-frequency variation; the species colour varies slowly.
  const float leaves = Fbm(seed_ + 7, p.x(), p.y(), 1.6, 6, 0.65f, 2.0 * fp);
  const float species = Fbm(seed_ + 8, p.x(), p.y(), 40.0, 2, 0.5f);
  Rgb col = {0.09f + 0.05f * species, 0.20f + 0.06f * species, 0.07f};
  return Scale(col, std::max(0.2f, 1.0f + 0.6f * leaves));
}

Rgb Texturer::Albedo(const Hit& hit, double fp) const {
  switch (hit.kind) {
    case SurfaceKind::kGround:
      return GroundAlbedo(hit.point.head<2>(), fp);
    case SurfaceKind::kTree:
      return TreeAlbedo(hit.point, fp);
    case SurfaceKind::kRoof:
      return RoofAlbedo(scene_.buildings()[hit.building], hit.point, fp);
    case SurfaceKind::kWall:
      return WallAlbedo(scene_.buildings()[hit.building], hit.point, hit.normal, fp);
  }
  return {};
}

}  // namespace aerotri::synth
