#include "core/pipeline/truth.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/camera/attitude.h"
#include "core/project/truth_file.h"
#include "core/util/error.h"

namespace aerotri::pipeline {

const TruthCamera* Truth::FindCamera(const std::string& name) const {
  for (const auto& c : cameras)
    if (c.name == name) return &c;
  return nullptr;
}
const TruthPoint* Truth::FindPoint(const std::string& id) const {
  for (const auto& p : points)
    if (p.id == id) return &p;
  return nullptr;
}

Truth LoadTruth(const std::filesystem::path& file, const geo::Georeference& georef) {
  const std::string f = file.string();
  const truth_file::TruthFile tf = truth_file::ReadTruthFile(file);
  // Map -> ENU; a point the CRS cannot take (outside its area of use) names the item.
  auto to_enu = [&](const Eigen::Vector3d& map, const std::string& item) {
    try {
      return georef.MapToEnu(map);
    } catch (const InputError& e) {
      throw InputError(Location{f, 0, item}, e.what());
    }
  };
  Truth t;
  t.file = file;
  for (size_t i = 0; i < tf.cameras.size(); ++i) {
    const truth_file::Camera& c = tf.cameras[i];
    TruthCamera tc;
    tc.name = c.name;
    tc.pose.C = to_enu(c.xyz, "cameras[" + std::to_string(i) + "]");
    tc.pose.R_cam_from_world =
        CameraRotationFromOpk({c.omega_deg, c.phi_deg, c.kappa_deg}, georef.R_enu_from_grid(c.xyz));
    t.cameras.push_back(tc);
  }
  for (size_t i = 0; i < tf.points.size(); ++i)
    t.points.push_back(
        {tf.points[i].id, to_enu(tf.points[i].xyz, "points[" + std::to_string(i) + "]")});
  t.gsd_m = tf.gsd_m;
  if (tf.mounting) {
    Mounting mt;
    if (tf.mounting->lever_arm_gps_ins) mt.lever_arm_gps_ins = *tf.mounting->lever_arm_gps_ins;
    if (tf.mounting->lever_arm_ins_cam) mt.lever_arm_ins_cam = *tf.mounting->lever_arm_ins_cam;
    if (tf.mounting->boresight_deg) mt.boresight_deg = *tf.mounting->boresight_deg;
    t.mounting = mt;
    t.gps_bias = tf.mounting->gps_bias;
  }
  if (tf.gps_bias_m) t.gps_bias = tf.gps_bias_m;
  if (tf.sensor) {
    const truth_file::Sensor& s = *tf.sensor;
    t.sensor_params =
        std::array<double, kIntrinsicsParams>{s.f_px, s.cx, s.cy, s.k1, s.k2, s.k3, s.p1, s.p2};
  }
  return t;
}

std::vector<std::string> TruthCorrespondenceOptions::Check() const {
  std::vector<std::string> p;
  if (!(noise_px >= 0)) p.push_back("noise_px must be >= 0");
  if (points_per_image < 1) p.push_back("points_per_image must be >= 1");
  if (!(outlier_fraction >= 0 && outlier_fraction < 1))
    p.push_back("outlier_fraction must be in [0, 1)");
  return p;
}

Correspondences SynthesizeCorrespondences(const Project& project, const Truth& truth,
                                          double ground_z, const TruthCorrespondenceOptions& o,
                                          Progress& progress) {
  if (auto p = o.Check(); !p.empty())
    throw InputError(Location{"", 0, "truth correspondence options"}, p.front());
  Correspondences out;
  out.method = "truth-correspondences (test-only)";
  out.from_truth = true;
  const size_t n = project.images.size();
  out.keypoints.resize(n);
  std::vector<const TruthCamera*> cams(n, nullptr);
  std::vector<const Intrinsics*> ks(n, nullptr);
  std::vector<Intrinsics> true_k;  // per project sensor
  for (const Sensor& s : project.sensors) {
    Intrinsics k = s.intrinsics;
    if (truth.sensor_params) k.FromParams(truth.sensor_params->data());
    true_k.push_back(k);
  }
  for (size_t i = 0; i < n; ++i) {
    cams[i] = truth.FindCamera(project.images[i].name);
    const Sensor* s = project.FindSensor(project.images[i].sensor);
    ks[i] = s ? &true_k[size_t(s - project.sensors.data())] : nullptr;
    if (!cams[i] || !ks[i]) cams[i] = nullptr;
  }
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::map<std::pair<int, int>, size_t> pair_index;
  const int grid = std::max(1, int(std::lround(std::sqrt(double(o.points_per_image)))));
  for (size_t i = 0; i < n; ++i) {
    progress.Report(double(i) / double(n), "truth correspondences");
    progress.ThrowIfCancelled();
    if (!cams[i]) continue;
    const Intrinsics& k = *ks[i];
    for (int gy = 0; gy < grid; ++gy)
      for (int gx = 0; gx < grid; ++gx) {
        const Eigen::Vector2d seed((gx + u01(rng)) / grid * (k.width - 1),
                                   (gy + u01(rng)) / grid * (k.height - 1));
        const Eigen::Vector3d ray = PixelRay(k, cams[i]->pose, seed);
        if (ray.z() >= -1e-6) continue;
        const double t = (ground_z - cams[i]->pose.C.z()) / ray.z();
        if (t <= 0) continue;
        const Eigen::Vector3d X = cams[i]->pose.C + t * ray;
        // Every camera that sees X; the seeding camera must be the first of them so that each
        // point is created once (from the lowest image index that sees it).
        std::vector<std::pair<int, int>> views;  // image, keypoint index
        bool first = true;
        for (size_t c = 0; c < n && first; ++c) {
          if (!cams[c]) continue;
          const auto px = ProjectPoint(*ks[c], cams[c]->pose, X);
          if (!px || !ks[c]->Contains(*px, o.margin_px)) continue;
          if (c < i) first = false;
        }
        if (!first) continue;
        for (size_t c = 0; c < n; ++c) {
          if (!cams[c]) continue;
          const auto px = ProjectPoint(*ks[c], cams[c]->pose, X);
          if (!px || !ks[c]->Contains(*px, o.margin_px)) continue;
          // y first: the order GCC gave the former Vector2d(noise(rng), noise(rng)) (the
          // order of arguments is unspecified; clang differs).
          const double ny = noise(rng);
          Eigen::Vector2d m = *px + o.noise_px * Eigen::Vector2d(noise(rng), ny);
          if (u01(rng) < o.outlier_fraction) {
            const double a = 2 * M_PI * u01(rng), r = 10 + 30 * u01(rng);
            m += r * Eigen::Vector2d(std::cos(a), std::sin(a));
          }
          views.push_back({int(c), int(out.keypoints[c].size())});
          out.keypoints[c].push_back(m);
        }
        for (size_t a = 0; a < views.size(); ++a)
          for (size_t b = a + 1; b < views.size(); ++b) {
            const auto key = std::make_pair(views[a].first, views[b].first);
            auto it = pair_index.find(key);
            if (it == pair_index.end()) {
              it = pair_index.emplace(key, out.pairs.size()).first;
              out.pairs.push_back({key.first, key.second, {}});
            }
            out.pairs[it->second].matches.push_back({views[a].second, views[b].second});
            ++out.all;
          }
      }
  }
  out.verified = out.all;
  progress.Report(1.0, "truth correspondences");
  return out;
}

}  // namespace aerotri::pipeline
