#include "core/matching/stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "core/dem/surface.h"
#include "core/util/error.h"

namespace aerotri::matching {
namespace {

const char* const kSift = "SiftOptions";
const char* const kMatching = "MatchingOptions";

schema::Schema<SiftOptions> MakeSiftSchema() {
  using O = SiftOptions;
  const char* T = kSift;
  schema::Schema<O> s;
  s.Add(schema::Value("contrast_threshold", &O::contrast_threshold,
                      "SIFT contrast threshold (lower: more, weaker features)", T));
  s.Internal(&O::edge_threshold, T);  // Lowe's defaults: not settings
  s.Internal(&O::n_octave_layers, T);
  s.Internal(&O::sigma, T);
  s.Add(schema::Value("max_features", &O::max_features, "features kept per image", T));
  s.Internal(&O::tile_cap_factor, T);
  s.Add(schema::Value("min_scale_px", &O::min_scale_px, "smallest feature scale (0 = any)", T)
            .Unit("px"));
  s.Add(schema::Value("max_scale_px", &O::max_scale_px, "largest feature scale (0 = any)", T)
            .Unit("px"));
  s.Add(schema::Value("tile_size", &O::tile_size, "extraction tile edge", T).Unit("px"));
  s.Add(schema::Value("tile_overlap", &O::tile_overlap, "pixels read beyond each side of a tile", T)
            .Unit("px"));
  s.Add(schema::Mapped<O, DescriptorNormalization>(
      "root_sift", &O::normalization, schema::Kind::kBool,
      [](const DescriptorNormalization& n) {
        return nlohmann::json(n == DescriptorNormalization::kL1Root);
      },
      [](DescriptorNormalization& n, const nlohmann::json& v) {
        n = v.get<bool>() ? DescriptorNormalization::kL1Root : DescriptorNormalization::kL2;
      },
      "RootSIFT descriptors (false: unit L2 norm)", T));
  s.Add(schema::Value("num_threads", &O::num_threads,
                      "threads over the tiles of all images (0 = hardware)", T));
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

schema::Schema<MatchingOptions> MakeMatchingSchema() {
  using O = MatchingOptions;
  const char* T = kMatching;
  schema::Schema<DescriptorTestOptions> d;
  d.Add(schema::Value("max_distance", &DescriptorTestOptions::max_distance,
                      "absolute bound on the nearest unit-descriptor distance, (0, 2]",
                      "DescriptorTestOptions")
            .Range(0, 2));
  d.Add(schema::Value("max_ratio", &DescriptorTestOptions::max_ratio,
                      "Lowe ratio bound d1 / d2, (0, 1]", "DescriptorTestOptions")
            .Range(0, 1));
  schema::Schema<VerificationOptions> v;
  const char* V = "VerificationOptions";
  v.Add(schema::Value("max_sampson_px2", &VerificationOptions::max_sampson_px2,
                      "final inlier bound on the Sampson error", V)
            .Unit("px^2"));
  v.Internal(&VerificationOptions::confidence, V);  // RANSAC internals: not settings
  v.Internal(&VerificationOptions::max_iterations, V);
  v.Internal(&VerificationOptions::min_inliers, V);
  v.Internal(&VerificationOptions::use_usac, V);
  using R = PairRefinementOptions;
  const char* P = "PairRefinementOptions";
  schema::Schema<R> r;
  r.Internal(&R::reprojection_sigma_px, P);
  r.Internal(&R::huber_px, P);
  r.Add(schema::Value("position_sigma_m", &R::position_sigma_m,
                      "refinement: prior sigma of each camera centre coordinate", P)
            .Unit("m"));
  r.Add(schema::Value("rotation_sigma_deg", &R::rotation_sigma_deg,
                      "refinement: prior sigma of each rotation axis", P)
            .Unit("deg"));
  r.Add(schema::Value("scene_sigma_m", &R::scene_sigma_m,
                      "refinement: sigma of a point's height about the DEM", P)
            .Unit("m"));
  r.Internal(&R::max_iterations, P);
  r.Add(schema::Value("correction_neighbours", &R::correction_neighbours,
                      "refined scene: neighbours per correction cell (0 = the plain DEM)", P));
  r.Add(schema::Value("correction_cols", &R::correction_cols, "refined scene: cells across", P));
  r.Add(schema::Value("correction_rows", &R::correction_rows, "refined scene: cells down", P));
  r.Internal(&R::correction_min_angle_deg, P);
  schema::Schema<O> s;
  s.Nest("", &O::descriptor, d, T);
  s.Nest("", &O::verification, v, T);
  s.Add(schema::Value("primary_radius_px", &O::primary_radius_px,
                      "search radius of the primary set", T)
            .Unit("px"));
  s.Add(schema::Value("secondary_radius_px", &O::secondary_radius_px,
                      "search radius of the secondary set", T)
            .Unit("px"));
  s.Add(schema::Value("reconstructing_primary_radius_px", &O::reconstructing_primary_radius_px,
                      "the reconstructing matcher's primary radius", T)
            .Unit("px"));
  s.Add(schema::Value("epipolar_band_px", &O::epipolar_band_px,
                      "half width of the secondary epipolar band", T)
            .Unit("px"));
  s.Add(schema::Value("primary_count", &O::primary_count,
                      "features drawn for the primary set per pair", T));
  s.Internal(&O::bucket_cols, T);  // bucketing grid and coarse model: not settings
  s.Internal(&O::bucket_rows, T);
  s.Internal(&O::min_primary_matches, T);
  s.Internal(&O::coarse_threshold_px, T);
  s.Nest("", &O::refinement, r, T);
  s.Internal(&O::flann, T);  // the FLANN baseline's index parameters: not settings
  s.Add(schema::Value("num_threads", &O::num_threads,
                      "pairs matched concurrently (0 = hardware concurrency)", T));
  s.Add(schema::Value("seed", &O::seed, "seed of the bucketing draws", T));
  s.Check("", [](const O& o) { return o.Check(); });
  return s;
}

}  // namespace

const schema::Schema<SiftOptions>& SiftSchema() {
  static const schema::Schema<SiftOptions> s = MakeSiftSchema();
  return s;
}

const schema::Schema<MatchingOptions>& MatchingSchema() {
  static const schema::Schema<MatchingOptions> s = MakeMatchingSchema();
  return s;
}

DemScene::DemScene(std::shared_ptr<const dem::DemSurface> surface)
    : surface_(std::move(surface)), extent_(surface_->extent()) {
  const auto& v = surface_->vertices();
  const auto& faces = surface_->faces();
  if (faces.empty() || extent_.isEmpty()) return;
  const Eigen::Vector2d size = extent_.sizes();
  const double area = std::max(size.x() * size.y(), 1e-12);
  cell_ = std::max(std::sqrt(16.0 * area / double(faces.size())), 1e-6);
  cols_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));
  const double inf = std::numeric_limits<double>::infinity();
  cells_.assign(static_cast<size_t>(cols_) * rows_, SurfaceBound{inf, -inf, 0.0});
  for (const auto& f : faces) {
    const Eigen::Vector3d &a = v[f[0]], &b = v[f[1]], &c = v[f[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    // |grad h| of the face's plane; a face standing vertical (or folded) has no bound.
    const double slope = n.z() > 0 ? n.head<2>().norm() / n.z() : inf;
    const double lo = std::min({a.z(), b.z(), c.z()}), hi = std::max({a.z(), b.z(), c.z()});
    const int x0 = CellX(std::min({a.x(), b.x(), c.x()})),
              x1 = CellX(std::max({a.x(), b.x(), c.x()}));
    const int y0 = CellY(std::min({a.y(), b.y(), c.y()})),
              y1 = CellY(std::max({a.y(), b.y(), c.y()}));
    for (int r = y0; r <= y1; ++r)
      for (int col = x0; col <= x1; ++col) {
        SurfaceBound& cb = cells_[static_cast<size_t>(r) * cols_ + col];
        cb.min_z = std::min(cb.min_z, lo);
        cb.max_z = std::max(cb.max_z, hi);
        cb.max_slope = std::max(cb.max_slope, slope);
      }
  }
  all_ = Bound(extent_);
}

int DemScene::CellX(double x) const {
  return std::clamp(static_cast<int>(std::floor((x - extent_.min().x()) / cell_)), 0, cols_ - 1);
}

int DemScene::CellY(double y) const {
  return std::clamp(static_cast<int>(std::floor((y - extent_.min().y()) / cell_)), 0, rows_ - 1);
}

std::optional<SurfaceBound> DemScene::Bound(const Eigen::AlignedBox2d& box) const {
  if (cells_.empty() || !box.intersects(extent_)) return std::nullopt;
  if (all_ && box.contains(extent_)) return all_;
  const Eigen::AlignedBox2d in = box.intersection(extent_);
  const double inf = std::numeric_limits<double>::infinity();
  SurfaceBound out{inf, -inf, 0.0};
  const int x0 = CellX(in.min().x()), x1 = CellX(in.max().x());
  const int y0 = CellY(in.min().y()), y1 = CellY(in.max().y());
  for (int r = y0; r <= y1; ++r)
    for (int c = x0; c <= x1; ++c) {
      const SurfaceBound& cb = cells_[static_cast<size_t>(r) * cols_ + c];
      out.min_z = std::min(out.min_z, cb.min_z);
      out.max_z = std::max(out.max_z, cb.max_z);
      out.max_slope = std::max(out.max_slope, cb.max_slope);
    }
  if (!(out.min_z <= out.max_z)) return std::nullopt;
  return out;
}

std::optional<Eigen::Vector3d> DemScene::Intersect(const Eigen::Vector3d& origin,
                                                   const Eigen::Vector3d& direction) const {
  const auto hit = surface_->IntersectRay(origin, direction);
  if (!hit) return std::nullopt;
  return hit->point;
}

std::optional<double> DemScene::Height(double x, double y) const {
  return surface_->HeightAt(x, y);
}

nlohmann::json StatisticsToJson(const MatchingStatistics& s) {
  auto num = [](double v) { return v < 0 ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"method", s.method},
          {"pairs", s.pairs},
          {"pairs_verified", s.pairs_verified},
          {"timings_s",
           {{"matching", s.matching_s},
            {"adjustment", s.adjustment_s},
            {"verification", s.verification_s},
            {"wall", s.wall_s}}},
          {"correspondences_all", s.correspondences_all},
          {"correspondences_verified", s.correspondences_verified},
          {"prediction_error_px",
           {{"before_median", num(s.prediction_before_median_px)},
            {"after_median", num(s.prediction_after_median_px)}}},
          {"mean_observations_per_point", s.mean_observations_per_point},
          {"tracks", s.tracks}};
}

}  // namespace aerotri::matching
