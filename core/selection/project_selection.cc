#include "core/selection/project_selection.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::selection {
namespace {

template <typename T>
void ReadSetting(const nlohmann::json& s, const std::string& key, T* value,
                 const std::string& file) {
  if (!s.contains(key)) return;
  const auto& v = s.at(key);
  if (!v.is_number())
    throw InputError(Location{file, 0, "settings.selection." + key}, "must be a number");
  *value = v.get<T>();
}

}  // namespace

ProjectCameras CamerasOf(const Project& project, const geo::Georeference& georef) {
  ProjectCameras out;
  for (size_t k = 0; k < project.images.size(); ++k) {
    const Image& img = project.images[k];
    const Sensor* sensor = project.FindSensor(img.sensor);
    if (!sensor) {
      out.skipped.push_back("image '" + img.name + "': unknown sensor '" + img.sensor + "'");
      continue;
    }
    const std::optional<Pose> pose = MeasuredPose(project, img, georef);
    if (!pose) {
      out.skipped.push_back("image '" + img.name + "': no measured pose (GPS and attitude)");
      continue;
    }
    out.cameras.push_back({sensor->intrinsics, *pose});
    out.image_index.push_back(static_cast<int>(k));
  }
  return out;
}

ProjectSelectionOptions ProjectSelectionOptions::FromProject(const Project& project) {
  ProjectSelectionOptions o;
  if (project.settings.is_object() && project.settings.contains("selection")) {
    const auto& s = project.settings.at("selection");
    const std::string file = project.file.string();
    ReadSetting(s, "min_overlap", &o.selection.min_overlap, file);
    ReadSetting(s, "max_angle_deg", &o.selection.max_angle_deg, file);
    ReadSetting(s, "threads", &o.selection.threads, file);
    ReadSetting(s, "min_partners", &o.selection.min_partners, file);
    ReadSetting(s, "floor_overlap", &o.selection.floor_overlap, file);
    ReadSetting(s, "connect_max_angle_deg", &o.selection.connect_max_angle_deg, file);
    if (s.contains("connect_components")) {
      if (!s.at("connect_components").is_boolean())
        throw InputError(Location{file, 0, "settings.selection.connect_components"},
                         "must be true or false");
      o.selection.connect_components = s.at("connect_components").get<bool>();
    }
    ReadSetting(s, "dem_max_faces", &o.tin.max_faces, file);
    ReadSetting(s, "dem_max_error_m", &o.tin.max_error_m, file);
  }
  return o;
}

std::vector<std::string> ProjectSelectionOptions::Check() const {
  std::vector<std::string> p = selection.Check();
  for (auto& s : tin.Check()) p.push_back(s);
  return p;
}

ProjectSelection SelectViewsForProject(const Project& project, const Scene& scene,
                                       const ProjectSelectionOptions& options, Progress& progress) {
  if (const auto problems = options.Check(); !problems.empty())
    throw InputError(Location{project.file.string(), 0, "settings.selection"}, problems.front());
  const geo::Georeference georef = MakeGeoreference(project);
  ProjectCameras pc = CamerasOf(project, georef);
  if (pc.cameras.empty())
    throw InputError(Location{project.file.string(), 0, "images"},
                     "no image has a measured pose (GPS and attitude) and a known sensor");
  for (const auto& s : pc.skipped) LogWarning("view selection: skipping " + s);

  ProjectSelection out;
  out.skipped = pc.skipped;
  out.image_index = pc.image_index;
  for (int k : pc.image_index) out.image_names.push_back(project.images[k].name);
  out.plane_z = scene.plane_z;
  if (scene.kind == SceneKind::kDem && scene.dem) out.dem_faces = scene.dem->num_faces();
  out.result = SelectViews(pc.cameras, scene, options.selection, progress);
  return out;
}

nlohmann::ordered_json SelectionToJson(const ProjectSelection& s, const SelectionOptions& o) {
  nlohmann::ordered_json j;
  j["scene"] = SceneKindName(s.result.scene);
  j["min_overlap"] = o.min_overlap;
  j["max_angle_deg"] = o.max_angle_deg;
  j["min_partners"] = o.min_partners;
  j["floor_overlap"] = o.floor_overlap;
  j["connect_max_angle_deg"] = o.connect_max_angle_deg;
  j["connect_components"] = o.connect_components;
  j["cameras"] = s.result.cameras;
  j["candidates"] = s.result.candidates;
  j["evaluated"] = s.result.evaluated;
  if (s.result.scene == SceneKind::kDem)
    j["dem_faces"] = s.dem_faces;
  else
    j["plane_z_enu"] = s.plane_z;
  int components = 0;
  s.result.Components(&components);
  j["components"] = components;
  j["pairs_added_for_connectivity"] = s.result.AddedForConnectivity();
  j["pairs_added_min_partners"] = s.result.added_min_partners;
  j["pairs_added_components"] = s.result.added_components;
  auto& pairs = j["pairs"] = nlohmann::ordered_json::array();
  for (const auto& p : s.result.pairs) {
    nlohmann::ordered_json e;
    e["i"] = s.image_index[p.i];
    e["j"] = s.image_index[p.j];
    e["image_i"] = s.image_names[p.i];
    e["image_j"] = s.image_names[p.j];
    e["overlap"] = p.overlap;
    e["overlap_ij"] = p.overlap_ij;
    e["overlap_ji"] = p.overlap_ji;
    e["angle_deg"] = p.angle_deg;
    e["reason"] = PairReasonName(p.reason);
    pairs.push_back(std::move(e));
  }
  j["skipped"] = s.skipped;
  return j;
}

}  // namespace aerotri::selection
