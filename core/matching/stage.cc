#include "core/matching/stage.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/dem/surface.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::matching {
namespace {

const nlohmann::json* Section(const Project& p, const char* stage) {
  if (!p.settings.is_object()) return nullptr;
  const auto it = p.settings.find(stage);
  if (it == p.settings.end() || it->is_null()) return nullptr;
  if (!it->is_object())
    throw InputError(Location{p.file.string(), 0, std::string("settings.") + stage},
                     "must be an object");
  return &*it;
}

template <typename T>
void Read(const Project& p, const nlohmann::json* s, const char* stage, const char* key, T* out) {
  if (!s) return;
  const auto it = s->find(key);
  if (it == s->end() || it->is_null()) return;
  const Location where{p.file.string(), 0, std::string("settings.") + stage + "." + key};
  if constexpr (std::is_same_v<T, bool>) {
    if (!it->is_boolean()) throw InputError(where, "must be true or false");
  } else {
    if (!it->is_number()) throw InputError(where, "must be a number");
  }
  *out = it->get<T>();
}

}  // namespace

SiftOptions SiftOptionsFromProject(const Project& p) {
  SiftOptions o;
  const auto* s = Section(p, "features");
  Read(p, s, "features", "contrast_threshold", &o.contrast_threshold);
  Read(p, s, "features", "max_features", &o.max_features);
  Read(p, s, "features", "tile_size", &o.tile_size);
  Read(p, s, "features", "tile_overlap", &o.tile_overlap);
  Read(p, s, "features", "min_scale_px", &o.min_scale_px);
  Read(p, s, "features", "max_scale_px", &o.max_scale_px);
  Read(p, s, "features", "num_threads", &o.num_threads);
  bool root = false;
  Read(p, s, "features", "root_sift", &root);
  if (root) o.normalization = DescriptorNormalization::kL1Root;
  const auto problems = o.Check();
  if (!problems.empty())
    throw InputError(Location{p.file.string(), 0, "settings.features"}, problems.front());
  return o;
}

MatchingOptions MatchingOptionsFromProject(const Project& p) {
  MatchingOptions o;
  const auto* s = Section(p, "matching");
  Read(p, s, "matching", "max_distance", &o.descriptor.max_distance);
  Read(p, s, "matching", "max_ratio", &o.descriptor.max_ratio);
  Read(p, s, "matching", "primary_radius_px", &o.primary_radius_px);
  Read(p, s, "matching", "secondary_radius_px", &o.secondary_radius_px);
  Read(p, s, "matching", "reconstructing_primary_radius_px", &o.reconstructing_primary_radius_px);
  Read(p, s, "matching", "epipolar_band_px", &o.epipolar_band_px);
  Read(p, s, "matching", "primary_count", &o.primary_count);
  Read(p, s, "matching", "max_sampson_px2", &o.verification.max_sampson_px2);
  Read(p, s, "matching", "num_threads", &o.num_threads);
  Read(p, s, "matching", "seed", &o.seed);
  Read(p, s, "matching", "position_sigma_m", &o.refinement.position_sigma_m);
  Read(p, s, "matching", "rotation_sigma_deg", &o.refinement.rotation_sigma_deg);
  Read(p, s, "matching", "scene_sigma_m", &o.refinement.scene_sigma_m);
  Read(p, s, "matching", "correction_neighbours", &o.refinement.correction_neighbours);
  Read(p, s, "matching", "correction_cols", &o.refinement.correction_cols);
  Read(p, s, "matching", "correction_rows", &o.refinement.correction_rows);
  const auto problems = o.Check();
  if (!problems.empty())
    throw InputError(Location{p.file.string(), 0, "settings.matching"}, problems.front());
  return o;
}

std::vector<ImageToExtract> ImagesToExtract(const Project& project) {
  std::vector<ImageToExtract> out;
  for (const Image& im : project.images) out.push_back({im.name, project.Resolve(im.path)});
  return out;
}

DemScene::DemScene(std::shared_ptr<const dem::DemSurface> surface) : surface_(std::move(surface)) {}

std::optional<Eigen::Vector3d> DemScene::Intersect(const Eigen::Vector3d& origin,
                                                   const Eigen::Vector3d& direction) const {
  const auto hit = surface_->IntersectRay(origin, direction);
  if (!hit) return std::nullopt;
  return hit->point;
}

std::optional<double> DemScene::Height(double x, double y) const {
  return surface_->HeightAt(x, y);
}

MatchingInputs PrepareMatching(const Project& project, const Workspace& workspace,
                               std::unique_ptr<SceneModel> scene, double plane_height,
                               Progress& progress, double camera_group_max_span_s) {
  if (!scene) throw InternalError("PrepareMatching: no scene");
  MatchingInputs in;
  const geo::Georeference georef = MakeGeoreference(project);
  struct Cam {
    int index;
    Intrinsics k;
    Pose pose;
  };
  std::vector<Cam> cams;
  for (size_t i = 0; i < project.images.size(); ++i) {
    const Image& im = project.images[i];
    const Sensor* sensor = project.FindSensor(im.sensor);
    const auto pose = MeasuredPose(project, im, georef);
    if (!sensor || !pose) {
      LogWarning("matching: image '" + im.name + "' skipped (" +
                 (sensor ? "no measured pose: GPS and attitude" : "no sensor") + ")");
      continue;
    }
    if (workspace.FeatureCount(im.name) == 0 && !workspace.FeatureSettingsHash(im.name)) {
      LogWarning("matching: image '" + im.name + "' skipped (no features; run features first)");
      continue;
    }
    cams.push_back({static_cast<int>(i), sensor->intrinsics, *pose});
  }
  in.plane_height = plane_height;
  in.scene = std::move(scene);
  const std::vector<int> groups = CameraGroupIndices(project, camera_group_max_span_s);
  for (size_t k = 0; k < cams.size(); ++k) {
    progress.ThrowIfCancelled();
    const Image& im = project.images[cams[k].index];
    in.images.push_back(
        MatchImage::Make(im.name, cams[k].k, cams[k].pose, workspace.ReadFeatures(im.name)));
    in.images.back().group = groups[cams[k].index];
    in.project_index.push_back(cams[k].index);
    progress.Report(double(k + 1) / cams.size(), "loading features");
  }
  return in;
}

std::vector<std::pair<int, int>> OverlappingPairs(const std::vector<MatchImage>& images,
                                                  double plane_height, double min_overlap) {
  auto fraction = [plane_height](const MatchImage& a, const MatchImage& b) {
    // Grid of image a intersected with the plane, projected into b (rays that miss the plane
    // in front of a count as outside).
    int inside = 0, total = 0;
    for (int gy = 0; gy < 12; ++gy)
      for (int gx = 0; gx < 16; ++gx) {
        ++total;
        const Eigen::Vector2d x((gx + 0.5) * a.intrinsics.width / 16.0,
                                (gy + 0.5) * a.intrinsics.height / 12.0);
        const Eigen::Vector3d ray = UndistortedPixelRay(a.K_inv, a.pose, x);
        if (!(ray.z() < 0) || a.pose.C.z() <= plane_height) continue;
        const Eigen::Vector3d X = a.pose.C + (plane_height - a.pose.C.z()) / ray.z() * ray;
        const auto y = ProjectUndistorted(b.K, b.pose, X);
        if (y && b.Contains(*y)) ++inside;
      }
    return static_cast<double>(inside) / total;
  };
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < static_cast<int>(images.size()); ++i)
    for (int j = i + 1; j < static_cast<int>(images.size()); ++j)
      if (std::min(fraction(images[i], images[j]), fraction(images[j], images[i])) >= min_overlap)
        pairs.emplace_back(i, j);
  return pairs;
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
