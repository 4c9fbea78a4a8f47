#include "core/pipeline/truth.h"

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "core/camera/attitude.h"
#include "core/project/json_text.h"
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

namespace {

double Number(const nlohmann::json& j, const char* key, const std::string& file,
              const std::string& item) {
  if (!j.contains(key) || !j[key].is_number())
    throw InputError(Location{file, 0, item + "." + key}, "missing or not a number");
  return j[key].get<double>();
}

Eigen::Vector3d Vec3(const nlohmann::json& j, const std::string& file, const std::string& item) {
  if (!j.is_array() || j.size() != 3)
    throw InputError(Location{file, 0, item}, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    if (!j[i].is_number()) throw InputError(Location{file, 0, item}, "expected numbers");
    v[i] = j[i].get<double>();
  }
  return v;
}

}  // namespace

Truth LoadTruth(const std::filesystem::path& file, const geo::Georeference& georef) {
  const std::string f = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(Location{f, 0, ""}, "cannot open the truth file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(Location{f, 0, ""}, "cannot read the truth file");
  // Bad syntax and numbers beyond a double (1e400) name the line, column and item.
  const nlohmann::json j = json_text::ParseJsonText(text.str(), f);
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
  if (!j.is_object() || !j.contains("cameras") || !j["cameras"].is_array())
    throw InputError(Location{f, 0, "cameras"}, "missing array");
  for (size_t i = 0; i < j["cameras"].size(); ++i) {
    const auto& c = j["cameras"][i];
    const std::string item = "cameras[" + std::to_string(i) + "]";
    if (!c.contains("name") || !c["name"].is_string())
      throw InputError(Location{f, 0, item + ".name"}, "missing or not a string");
    const Eigen::Vector3d map(Number(c, "x", f, item), Number(c, "y", f, item),
                              Number(c, "z", f, item));
    const OmegaPhiKappa opk{Number(c, "omega", f, item), Number(c, "phi", f, item),
                            Number(c, "kappa", f, item)};
    TruthCamera tc;
    tc.name = c["name"].get<std::string>();
    tc.pose.C = to_enu(map, item);
    tc.pose.R_cam_from_world = CameraRotationFromOpk(opk, georef.R_enu_from_grid(map));
    t.cameras.push_back(tc);
  }
  if (j.contains("points") && j["points"].is_array())
    for (size_t i = 0; i < j["points"].size(); ++i) {
      const auto& p = j["points"][i];
      const std::string item = "points[" + std::to_string(i) + "]";
      TruthPoint tp;
      if (p.contains("id") && p["id"].is_string())
        tp.id = p["id"].get<std::string>();
      else if (p.contains("id") && p["id"].is_number_integer())
        tp.id = std::to_string(p["id"].get<long long>());
      else
        throw InputError(Location{f, 0, item + ".id"}, "missing");
      tp.X =
          to_enu({Number(p, "x", f, item), Number(p, "y", f, item), Number(p, "z", f, item)}, item);
      t.points.push_back(tp);
    }
  if (j.contains("gsd_m") && j["gsd_m"].is_number()) t.gsd_m = j["gsd_m"].get<double>();
  if (j.contains("mounting") && j["mounting"].is_object()) {
    const auto& m = j["mounting"];
    Mounting mt;
    if (m.contains("lever_arm_gps_ins"))
      mt.lever_arm_gps_ins = Vec3(m["lever_arm_gps_ins"], f, "mounting.lever_arm_gps_ins");
    if (m.contains("lever_arm_ins_cam"))
      mt.lever_arm_ins_cam = Vec3(m["lever_arm_ins_cam"], f, "mounting.lever_arm_ins_cam");
    if (m.contains("boresight_deg"))
      mt.boresight_deg = Vec3(m["boresight_deg"], f, "mounting.boresight_deg");
    t.mounting = mt;
    if (m.contains("gps_bias")) t.gps_bias = Vec3(m["gps_bias"], f, "mounting.gps_bias");
  }
  for (const char* key : {"gps_bias", "gps_bias_m"})
    if (j.contains(key) && j[key].is_array()) t.gps_bias = Vec3(j[key], f, key);
  if (j.contains("sensor") && j["sensor"].is_object()) {
    const auto& s = j["sensor"];
    std::array<double, kIntrinsicsParams> p{};
    const char* names[kIntrinsicsParams] = {"f_px", "cx", "cy", "k1", "k2", "k3", "p1", "p2"};
    for (int i = 0; i < kIntrinsicsParams; ++i) p[i] = Number(s, names[i], f, "sensor");
    t.sensor_params = p;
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
