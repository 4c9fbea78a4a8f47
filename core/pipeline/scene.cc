#include "core/pipeline/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/dem/view.h"
#include "core/features/sift.h"
#include "core/matching/stage.h"
#include "core/pipeline/feature_store.h"
#include "core/pipeline/matching_inputs.h"
#include "core/pipeline/project_selection.h"
#include "core/sfm/triangulation.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {
namespace {

struct SceneCamera {
  int image = 0;  // project index
  Intrinsics k;
  Pose pose;
  double sigma_xy_m = 0;  // horizontal position sigma
  double sigma_att_rad = 0;
};

// The cameras view selection uses (pipeline::CamerasOf), with their pose sigmas.
std::vector<SceneCamera> CamerasOf(const Project& project, const geo::Georeference& georef,
                                   const SceneOptions& o) {
  const pipeline::ProjectCameras pc = pipeline::CamerasOf(project, georef);
  std::vector<SceneCamera> out;
  for (size_t k = 0; k < pc.cameras.size(); ++k) {
    const Image& im = project.images[pc.image_index[k]];
    SceneCamera c;
    c.image = pc.image_index[k];
    c.k = pc.cameras[k].intrinsics;
    c.pose = pc.cameras[k].pose;
    c.sigma_xy_m = im.gps ? im.gps->sigma.head<2>().maxCoeff() : o.default_position_sigma_m;
    c.sigma_att_rad =
        (im.attitude ? im.attitude->sigma_deg.maxCoeff() : o.default_attitude_sigma_deg) * M_PI /
        180.0;
    out.push_back(c);
  }
  return out;
}

Eigen::Vector3d Centre(const std::vector<SceneCamera>& cams) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& cam : cams) c += cam.pose.C;
  return cams.empty() ? c : Eigen::Vector3d(c / double(cams.size()));
}

// What a camera can see of the terrain above plane_z: the camera centre and its image border
// cut with the plane (rays beyond the horizon cut end there), grown by the pose uncertainty.
dem::EnuBox FootprintBox(const SceneCamera& cam, double plane_z, const SceneOptions& o) {
  dem::EnuBox box;
  box.extend(cam.pose.C.head<2>().eval());
  const double height = std::max(1.0, cam.pose.C.z() - plane_z);
  const double max_range = o.horizon_range_factor * height;
  double slant = height;
  for (const Eigen::Vector2d& n : dem::ImageRegion(cam.k, 8)) {
    const Eigen::Vector3d d =
        (cam.pose.R_cam_from_world.transpose() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
    Eigen::Vector2d xy = cam.pose.C.head<2>();
    const Eigen::Vector2d dxy = d.head<2>();
    if (d.z() < -1e-9) {
      const double t = (plane_z - cam.pose.C.z()) / d.z();
      xy = cam.pose.C.head<2>() + t * dxy;
    }
    const double r = (xy - cam.pose.C.head<2>()).norm();
    if (!(d.z() < -1e-9) || r > max_range) {
      if (dxy.norm() < 1e-12) continue;
      xy = cam.pose.C.head<2>() + max_range * dxy.normalized();
    }
    slant = std::max(slant, std::hypot((xy - cam.pose.C.head<2>()).norm(), height));
    box.extend(xy);
  }
  const double grow =
      3.0 * cam.sigma_xy_m + slant * std::tan(std::min(1.2, 3.0 * cam.sigma_att_rad));
  box.extend(box.min() - Eigen::Vector2d(grow, grow));
  box.extend(box.max() + Eigen::Vector2d(grow, grow));
  return box;
}

dem::VerticalDatum VerticalOf(const DemRef& d) {
  return d.vertical == DemRef::Vertical::kEgm96 ? dem::VerticalDatum::kEgm96
                                                : dem::VerticalDatum::kEllipsoidal;
}

// Every k-th node of a grid (spacing k times larger; the last row and column clamp to the
// grid's edge, which moves them by less than one coarse cell).
dem::DemGrid Decimate(const dem::DemGrid& g, int k) {
  const int nc = int(std::ceil((g.cols() - 1) / double(k))) + 1;
  const int nr = int(std::ceil((g.rows() - 1) / double(k))) + 1;
  std::vector<double> z(size_t(nc) * nr);
  std::vector<uint8_t> covered(size_t(nc) * nr);
  for (int r = 0; r < nr; ++r)
    for (int c = 0; c < nc; ++c) {
      const int gc = std::min(c * k, g.cols() - 1), gr = std::min(r * k, g.rows() - 1);
      z[size_t(r) * nc + c] = g.z(gc, gr);
      covered[size_t(r) * nc + c] = g.Covered(gc, gr) ? 1 : 0;
    }
  return dem::DemGrid(g.x0(), g.y0(), g.spacing() * k, nc, nr, std::move(z), std::move(covered));
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The DEM over a box at about 1/100 of its size (at least 5 m), quietly: a first look at the
// terrain before the real load.
dem::DemGrid CoarseLook(const std::string& path, dem::VerticalDatum vertical,
                        const geo::LocalFrame& frame, const dem::EnuBox& box, Progress& progress) {
  dem::DemLoadOptions lo;
  lo.margin_m = 0;
  lo.log_plane = false;  // the real load logs the plane continuation
  lo.spacing_m = std::max(5.0, box.sizes().maxCoeff() / 100.0);
  return dem::LoadDem(path, vertical, frame, box, lo, progress);
}

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<std::string> SceneOptions::Check() const {
  std::vector<std::string> p;
  if (!(horizon_range_factor > 1)) p.push_back("scene.horizon_range_factor must be > 1");
  if (!(margin_m >= 0)) p.push_back("scene.margin_m must be >= 0");
  if (!(default_position_sigma_m >= 0) || !(default_attitude_sigma_deg >= 0))
    p.push_back("scene default sigmas must be >= 0");
  if (!(spacing_m >= 0)) p.push_back("scene.spacing_m must be >= 0");
  for (auto& s : selection_tin.Check()) p.push_back(s);
  return p;
}

selection::SceneKind DefaultSceneKind(const Project& project) {
  return project.dem ? selection::SceneKind::kDem : selection::SceneKind::kPlane;
}

// The ENU z of a project-CRS height at the block centre.
static double PlaneZFromProjectHeight(const geo::Georeference& georef,
                                      const Eigen::Vector3d& centre, double map_height) {
  Eigen::Vector3d map = georef.EnuToMap(Eigen::Vector3d(centre.x(), centre.y(), 0));
  map.z() = map_height;
  return georef.MapToEnu(map).z();
}

selection::Scene ProjectScene::ForSelection() const {
  if (kind == selection::SceneKind::kDem && selection_surface)
    return selection::Scene::Dem(*selection_surface);
  return selection::Scene::Plane(plane_z);
}

std::unique_ptr<matching::SceneModel> ProjectScene::ForMatching() const {
  if (kind == selection::SceneKind::kDem && surface)
    return std::make_unique<matching::DemScene>(surface);
  return std::make_unique<matching::PlaneScene>(plane_z);
}

std::unique_ptr<adjust::SceneSurface> ProjectScene::ForAdjustment() const {
  if (kind == selection::SceneKind::kDem && surface)
    return std::make_unique<DemSceneSurface>(surface);
  return std::make_unique<adjust::PlaneSurface>(plane_z);
}

double DemSceneSurface::SignedDistance(const Eigen::Vector3d& X, Eigen::Vector3d* gradient) const {
  const double d = surface_->SignedDistance(X);
  if (gradient) {
    const Eigen::Vector3d v = X - surface_->ClosestPoint(X);
    const double n = v.norm();
    // Gradient of the signed distance: the unit vector from the closest point, oriented so that
    // moving along it increases the signed distance.
    *gradient =
        n > 1e-9 ? Eigen::Vector3d((d >= 0 ? 1.0 : -1.0) * v / n) : Eigen::Vector3d::UnitZ();
  }
  return d;
}

std::optional<double> TerrainUnderCameras(const std::string& dem_path, dem::VerticalDatum vertical,
                                          const geo::LocalFrame& frame,
                                          const std::vector<Eigen::Vector3d>& centres,
                                          Progress& progress) {
  if (centres.empty()) return std::nullopt;
  dem::EnuBox box;
  for (const auto& c : centres) box.extend(c.head<2>().eval());
  box.extend(box.min() - Eigen::Vector2d(100, 100));
  box.extend(box.max() + Eigen::Vector2d(100, 100));
  const dem::DemGrid g = CoarseLook(dem_path, vertical, frame, box, progress);
  std::vector<double> nadir;
  for (const auto& c : centres)
    if (auto z = g.HeightAt(c.x(), c.y())) nadir.push_back(*z);
  if (nadir.empty()) return std::nullopt;
  return Median(nadir);
}

namespace {

// The mean height of the DEM's real samples (not the plane continuation); fallback without any.
double MeanCoveredHeight(const dem::DemGrid& grid, double fallback) {
  double sum = 0;
  size_t n = 0;
  for (int r = 0; r < grid.rows(); ++r)
    for (int c = 0; c < grid.cols(); ++c)
      if (grid.Covered(c, r)) {
        sum += grid.z(c, r);
        ++n;
      }
  return n == 0 ? fallback : sum / double(n);
}

// Steps 1 and 2 of the DEM load (scene.h): a coarse look for the lowest terrain the cameras can
// see, then the grid over every frustum cut with it. Sets s.dem_path, s.region, s.dem_report and
// s.grid; sets plane (and s.plane_source) from the DEM when it is not yet known.
void LoadSceneDem(const Project& project, const geo::Georeference& georef,
                  const std::vector<SceneCamera>& cams, const SceneOptions& options,
                  Progress& progress, std::optional<double>& plane, ProjectScene& s) {
  s.dem_path = project.Resolve(project.dem->path).string();
  const dem::VerticalDatum vertical = VerticalOf(*project.dem);
  // 1. Coarse: the terrain under the block, for the lowest height the cameras can see.
  std::vector<Eigen::Vector3d> centres;
  for (const auto& c : cams) centres.push_back(c.pose.C);
  auto sub_block = progress.Sub(0.0, 0.05, "DEM (block): ");
  const double z0 = plane.value_or(
      TerrainUnderCameras(s.dem_path, vertical, georef.frame(), centres, *sub_block).value_or(0));
  dem::EnuBox first;
  for (const auto& c : cams) first.extend(FootprintBox(c, z0, options));
  auto sub_feet = progress.Sub(0.05, 0.1, "DEM (footprints): ");
  const double z_low =
      std::min(z0, CoarseLook(s.dem_path, vertical, georef.frame(), first, *sub_feet).min_z());
  // 2. The region: every frustum cut with the lowest terrain it can meet.
  for (const auto& c : cams) s.region.extend(FootprintBox(c, z_low, options));
  dem::DemLoadOptions lo;
  lo.margin_m = options.margin_m;
  lo.spacing_m = options.spacing_m;
  auto sub_dem = progress.Sub(0.1, 0.5, "DEM: ");
  auto grid = std::make_shared<dem::DemGrid>(
      dem::LoadDem(s.dem_path, vertical, georef.frame(), s.region, lo, *sub_dem, &s.dem_report));
  if (!plane) {
    plane = MeanCoveredHeight(*grid, z0);
    s.plane_source = "the mean height of the DEM under the block";
  }
  s.grid = grid;
  LogInfo("scene: DEM " + s.dem_path + " over " + Fmt("%.0f", s.region.sizes().x()) + " x " +
          Fmt("%.0f", s.region.sizes().y()) + " m, " + std::to_string(grid->cols()) + " x " +
          std::to_string(grid->rows()) + " nodes at " + Fmt("%.2f", grid->spacing()) + " m, " +
          Fmt("%.1f", 100.0 * grid->uncovered_nodes() / double(grid->values().size())) +
          "% plane continuation");
}

// The full TIN of s.grid and the one for view selection (simplified per options.selection_tin,
// or the same object). Sets s.surface and s.selection_surface.
void BuildSceneTins(const SceneOptions& options, Progress& progress, ProjectScene& s) {
  const dem::DemGrid& grid = *s.grid;
  auto sub_tin = progress.Sub(0.5, 0.85, "TIN: ");
  auto surface = std::make_shared<const dem::DemSurface>(
      dem::DemSurface::FromGrid(grid, dem::TinOptions{}, *sub_tin));
  s.surface = surface;
  const dem::TinOptions& st = options.selection_tin;
  if ((st.max_faces > 0 && surface->num_faces() > st.max_faces) || st.max_error_m > 0) {
    // Edge-collapse simplification of a million faces takes minutes; a grid of every k-th
    // node first brings it near the target, and the collapse does the rest.
    int k = 1;
    while (st.max_faces > 0 &&
           2.0 * std::ceil(grid.cols() / double(k)) * std::ceil(grid.rows() / double(k)) >
               2.0 * double(st.max_faces))
      ++k;
    const dem::DemGrid coarse = k > 1 ? Decimate(grid, k) : grid;
    auto sub_sel = progress.Sub(0.85, 0.95, "TIN (view selection): ");
    s.selection_surface =
        std::make_shared<const dem::DemSurface>(dem::DemSurface::FromGrid(coarse, st, *sub_sel));
  } else {
    s.selection_surface = surface;
  }
}

// Step 3: how much of each footprint the DEM covers (the rest is the plane continuation), a
// 12 x 9 lattice of rays per image. Sets s.outside_fraction and warns per options.
void MeasureFootprintCoverage(const Project& project, const std::vector<SceneCamera>& cams,
                              const SceneOptions& options, Progress& progress, ProjectScene& s) {
  auto sub = progress.Sub(0.95, 1.0, "coverage: ");
  ProgressCounter counter(*sub, cams.size(), "footprints");
  for (const auto& c : cams) {
    progress.ThrowIfCancelled();
    int total = 0, outside = 0;
    for (int gy = 0; gy < 9; ++gy)
      for (int gx = 0; gx < 12; ++gx) {
        const Eigen::Vector2d px((gx + 0.5) * c.k.width / 12.0, (gy + 0.5) * c.k.height / 9.0);
        const Eigen::Vector3d d = c.pose.R_cam_from_world.transpose() * c.k.Unproject(px);
        ++total;
        const auto hit = s.surface->IntersectRay(c.pose.C, d);
        if (!hit || !s.grid->CoveredAt(hit->point.x(), hit->point.y())) ++outside;
      }
    const double f = double(outside) / total;
    s.outside_fraction[c.image] = f;
    if (f > options.warn_outside_fraction) {
      s.warnings.push_back("image '" + project.images[c.image].name + "': " + Fmt("%.0f", 100 * f) +
                           "% of its footprint lies outside the DEM; the scene continues "
                           "there as a plane fitted to the DEM's edge");
      LogWarning("scene: " + s.warnings.back());
    }
    counter.Tick();
  }
}

}  // namespace

ProjectScene BuildProjectScene(const Project& project, const geo::Georeference& georef,
                               selection::SceneKind kind, const SceneOptions& options,
                               Progress& progress, std::optional<double> estimated_plane_z) {
  if (const auto p = options.Check(); !p.empty())
    throw InputError(Location{project.file.string(), 0, "scene options"}, p.front());
  const std::vector<SceneCamera> cams = CamerasOf(project, georef, options);
  if (cams.empty())
    throw InputError(Location{project.file.string(), 0, "images"},
                     "no image has a measured pose (GPS and attitude) and a known sensor, so "
                     "there is no block to build a scene for (run `aerotri-cli check`)");
  ProjectScene s;
  s.kind = kind;
  s.outside_fraction.assign(project.images.size(), -1.0);
  std::optional<double> plane;
  if (project.ground_plane_height) {
    plane = PlaneZFromProjectHeight(georef, Centre(cams), *project.ground_plane_height);
    s.plane_source =
        "the project's ground_plane_height (" + Fmt("%.2f", *project.ground_plane_height) + " m)";
  }

  const bool want_dem = kind == selection::SceneKind::kDem;
  if (want_dem && !project.dem)
    throw InputError(Location{project.file.string(), 0, "dem"},
                     "scene 'dem' needs a DEM in the project (\"dem\": {\"path\": ..}, or "
                     "aerotri-cli new --dem FILE --dem-vertical egm96|ellipsoidal); use "
                     "--scene plane otherwise");
  // A plane scene of a project with a DEM takes its height from the DEM when none is given.
  if (project.dem && (want_dem || (!plane && !estimated_plane_z))) {
    LoadSceneDem(project, georef, cams, options, progress, plane, s);
    if (want_dem) BuildSceneTins(options, progress, s);
  }
  if (!plane && estimated_plane_z) {
    plane = *estimated_plane_z;
    s.plane_source = "estimated from the first matches (median height of triangulated points)";
  }
  if (!plane)
    throw InputError(Location{project.file.string(), 0, "ground_plane_height"},
                     "the scene needs a ground height or a DEM: set it with aerotri-cli new "
                     "--ground-height H (project CRS heights) or \"ground_plane_height\" in "
                     "project.json, or add a DEM (--dem FILE --dem-vertical egm96|ellipsoidal)");
  s.plane_z = *plane;
  if (!want_dem) s.grid.reset();
  if (s.surface) MeasureFootprintCoverage(project, cams, options, progress, s);
  progress.Report(1.0, "scene ready");
  return s;
}

ProjectScene BuildProjectScene(const Project& project, std::optional<selection::SceneKind> kind,
                               Progress& progress, Workspace* workspace) {
  const geo::Georeference georef = MakeGeoreference(project);
  SceneOptions o;
  o.selection_tin = pipeline::ProjectSelectionOptions::FromProject(project).tin;
  std::optional<double> estimated;
  if (workspace && !project.dem && !project.ground_plane_height) {
    auto sub = progress.Sub(0.0, 0.9, "ground height: ");
    if (const auto g = EstimateGroundFromMatches(project, *workspace, *sub)) estimated = g->plane_z;
  }
  auto sub = progress.Sub(estimated ? 0.9 : 0.0, 1.0, "scene: ");
  return BuildProjectScene(project, georef, kind.value_or(DefaultSceneKind(project)), o, *sub,
                           estimated);
}

std::optional<GroundEstimate> EstimateGroundFromMatches(const Project& project,
                                                        Workspace& workspace, Progress& progress,
                                                        int max_pairs, size_t min_points) {
  auto p_features = progress.Sub(0.0, 0.7, "features: ");
  ExtractFeatures(ImagesToExtract(project), workspace, SiftOptionsFromProject(project),
                  *p_features);
  // The scene is not used by the unguided matcher; the plane only satisfies the interface.
  auto p_prepare = progress.Sub(0.7, 0.75, "prepare: ");
  const MatchingInputs in = PrepareMatching(
      project, workspace, std::make_unique<matching::PlaneScene>(0.0), 0.0, *p_prepare);
  const int n = int(in.images.size());
  std::vector<std::tuple<double, int, int>> by_distance;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      by_distance.emplace_back((in.images[i].pose.C - in.images[j].pose.C).head<2>().norm(), i, j);
  std::sort(by_distance.begin(), by_distance.end());
  std::vector<std::pair<int, int>> pairs;
  for (const auto& [d, i, j] : by_distance) {
    if (int(pairs.size()) >= max_pairs) break;
    if (d > 0.01) pairs.emplace_back(i, j);
  }
  if (pairs.empty()) return std::nullopt;
  auto p_match = progress.Sub(0.75, 1.0, "ground height: ");
  const matching::MatchingRun run =
      matching::MatchPairs(in.images, pairs, matching::MatcherKind::kFlannKdTree, nullptr, 0.0,
                           MatchingOptionsFromProject(project), *p_match);
  std::vector<double> zs;
  sfm::TriangulationOptions to;
  to.min_angle_deg = 1.0;
  size_t pairs_used = 0;
  for (const matching::PairResult& pr : run.pairs) {
    if (!pr.ok) continue;
    const matching::MatchImage* a = nullptr;
    const matching::MatchImage* b = nullptr;
    for (const auto& im : in.images) {
      if (im.name == pr.matches.image1) a = &im;
      if (im.name == pr.matches.image2) b = &im;
    }
    if (!a || !b) continue;
    ++pairs_used;
    for (const FeatureMatch& m : pr.matches.matches) {
      const Keypoint& ka = a->features.keypoints[m.index1];
      const Keypoint& kb = b->features.keypoints[m.index2];
      const sfm::TriangulatedPoint t = sfm::TriangulatePoint(
          {{&a->intrinsics, &a->pose, {ka.x, ka.y}}, {&b->intrinsics, &b->pose, {kb.x, kb.y}}}, to);
      if (t.ok() && t.X.z() < std::min(a->pose.C.z(), b->pose.C.z())) zs.push_back(t.X.z());
    }
  }
  progress.Report(1.0, "ground height");
  if (zs.size() < min_points) {
    LogWarning("ground height: only " + std::to_string(zs.size()) +
               " points triangulated from the closest image pairs; no estimate");
    return std::nullopt;
  }
  GroundEstimate g;
  g.plane_z = Median(zs);
  g.points = zs.size();
  g.pairs = pairs_used;
  LogInfo("ground height estimated from " + std::to_string(g.points) + " points of " +
          std::to_string(g.pairs) + " image pairs: ENU z " + Fmt("%.2f", g.plane_z) + " m");
  return g;
}

}  // namespace aerotri::pipeline
