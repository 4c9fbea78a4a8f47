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

dem::VerticalDatum ToDemVertical(DemRef::Vertical v) {
  return v == DemRef::Vertical::kEgm96 ? dem::VerticalDatum::kEgm96
                                       : dem::VerticalDatum::kEllipsoidal;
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
  for (auto& s : dem.Check()) p.push_back(s);
  for (auto& s : tin.Check()) p.push_back(s);
  return p;
}

ProjectSelection SelectViewsForProject(const Project& project, SceneKind scene,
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

  // The ground plane: the project's height at the block centre, in ENU.
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& c : pc.cameras) centre += c.pose.C;
  centre /= static_cast<double>(pc.cameras.size());
  auto PlaneZ = [&](double map_height) {
    Eigen::Vector3d map = georef.EnuToMap({centre.x(), centre.y(), 0.0});
    map.z() = map_height;
    return georef.MapToEnu(map).z();
  };
  if (project.ground_plane_height) {
    out.plane_z = PlaneZ(*project.ground_plane_height);
  } else if (scene == SceneKind::kPlane) {
    LogWarning("view selection: the project has no ground_plane_height; using height 0");
    out.plane_z = PlaneZ(0.0);
  }

  Scene sc = Scene::Plane(out.plane_z);
  std::optional<dem::DemSurface> surface;
  auto sub_sel = progress.Sub(scene == SceneKind::kDem ? 0.4 : 0.0, 1.0, "view selection");
  if (scene == SceneKind::kDem) {
    if (!project.dem)
      throw InputError(Location{project.file.string(), 0, "dem"},
                       "scene 'dem' needs a DEM in the project (\"dem\": {\"path\": ..})");
    const std::string path = project.Resolve(project.dem->path).string();
    const dem::VerticalDatum vertical = ToDemVertical(project.dem->vertical);
    // Without a ground-plane height, the terrain height at the block centre stands in for it.
    if (!project.ground_plane_height) {
      const dem::EnuBox small(centre.head<2>().array() - 50.0, centre.head<2>().array() + 50.0);
      dem::DemLoadOptions lo;
      lo.margin_m = 0;
      const dem::DemGrid g =
          dem::LoadDem(path, vertical, georef.frame(), small, lo, Progress::Null());
      out.plane_z = *g.HeightAt(centre.x(), centre.y());
    }
    // Region of interest: the cameras' views of the ground plane with a short horizon cut.
    dem::ViewOptions roi_view = options.selection.view;
    roi_view.horizon_range_factor = std::min(roi_view.horizon_range_factor, 3.0);
    dem::EnuBox roi;
    for (const auto& c : pc.cameras) {
      roi.extend(c.pose.C.head<2>().eval());
      const dem::SceneView v = dem::ViewPlane(c.intrinsics, c.pose, out.plane_z, roi_view);
      if (v.valid) roi.extend(v.box);
    }
    auto sub_dem = progress.Sub(0.0, 0.3, "DEM");
    const dem::DemGrid grid =
        dem::LoadDem(path, vertical, georef.frame(), roi, options.dem, *sub_dem);
    auto sub_tin = progress.Sub(0.3, 0.4, "TIN");
    surface = dem::DemSurface::FromGrid(grid, options.tin, *sub_tin);
    out.dem_faces = surface->num_faces();
    sc = Scene::Dem(*surface);
  }
  out.result = SelectViews(pc.cameras, sc, options.selection, *sub_sel);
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
