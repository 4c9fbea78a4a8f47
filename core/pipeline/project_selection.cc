#include "core/pipeline/project_selection.h"

#include <algorithm>
#include <cmath>

#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {
namespace {

schema::Schema<ProjectSelectionOptions> MakeSchema() {
  const char* T = "selection::SelectionOptions";
  schema::Schema<selection::SelectionOptions> sel;
  sel.Add(schema::Value("min_overlap", &selection::SelectionOptions::min_overlap,
                        "pairs with an overlap O_ij of at least this are matched", T));
  sel.Add(schema::Value("max_angle_deg", &selection::SelectionOptions::max_angle_deg,
                        "and a viewing-direction angle of at most this", T)
              .Unit("deg"));
  sel.Add(schema::Value("min_partners", &selection::SelectionOptions::min_partners,
                        "partners every image keeps (from the pool), >= 0", T));
  sel.Add(schema::Value("floor_overlap", &selection::SelectionOptions::floor_overlap,
                        "pool: O_ij > floor_overlap, in [0, 1)", T));
  sel.Add(schema::Value("connect_max_angle_deg",
                        &selection::SelectionOptions::connect_max_angle_deg,
                        "pool: angle <= this, in (0, 180]", T)
              .Unit("deg"));
  sel.Add(schema::Value("connect_components", &selection::SelectionOptions::connect_components,
                        "join components by their best pool pair", T));
  sel.Add(
      schema::Value("threads", &selection::SelectionOptions::threads, "threads (0 = hardware)", T));
  sel.Internal(&selection::SelectionOptions::view, T);  // view geometry (dem/view.h): not a setting
  schema::Schema<dem::TinOptions> tin;
  tin.Add(schema::Value("dem_max_faces", &dem::TinOptions::max_faces,
                        "TIN of the DEM for view selection: faces at most (0 = no limit)",
                        "TinOptions"));
  tin.Add(schema::Value("dem_max_error_m", &dem::TinOptions::max_error_m,
                        "TIN of the DEM for view selection: height error at most (0 = none)",
                        "TinOptions")
              .Unit("m"));
  schema::Schema<ProjectSelectionOptions> s;
  s.Nest("", &ProjectSelectionOptions::selection, sel, "ProjectSelectionOptions");
  s.Nest("", &ProjectSelectionOptions::tin, tin, "ProjectSelectionOptions");
  return s;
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

const schema::Schema<ProjectSelectionOptions>& ProjectSelectionSchema() {
  static const schema::Schema<ProjectSelectionOptions> s = MakeSchema();
  return s;
}

ProjectSelectionOptions ProjectSelectionOptions::FromProject(const Project& project) {
  ProjectSelectionOptions o;
  if (project.settings.is_object())
    if (const auto it = project.settings.find("selection");
        it != project.settings.end() && !it->is_null())
      schema::Read(ProjectSelectionSchema(), *it, &o, project.file.string(), "settings.selection");
  return o;
}

std::vector<std::string> ProjectSelectionOptions::Check() const {
  std::vector<std::string> p = selection.Check();
  for (auto& s : tin.Check()) p.push_back(s);
  return p;
}

ProjectSelection SelectViewsForProject(const Project& project, const selection::Scene& scene,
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
  if (scene.kind == selection::SceneKind::kDem && scene.dem) out.dem_faces = scene.dem->num_faces();
  out.result = selection::SelectViews(pc.cameras, scene, options.selection, progress);
  return out;
}

nlohmann::ordered_json SelectionToJson(const ProjectSelection& s,
                                       const selection::SelectionOptions& o) {
  nlohmann::ordered_json j;
  j["scene"] = selection::SceneKindName(s.result.scene);
  j["min_overlap"] = o.min_overlap;
  j["max_angle_deg"] = o.max_angle_deg;
  j["min_partners"] = o.min_partners;
  j["floor_overlap"] = o.floor_overlap;
  j["connect_max_angle_deg"] = o.connect_max_angle_deg;
  j["connect_components"] = o.connect_components;
  j["cameras"] = s.result.cameras;
  j["candidates"] = s.result.candidates;
  j["evaluated"] = s.result.evaluated;
  if (s.result.scene == selection::SceneKind::kDem)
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
    e["reason"] = selection::PairReasonName(p.reason);
    pairs.push_back(std::move(e));
  }
  j["skipped"] = s.skipped;
  return j;
}

}  // namespace aerotri::pipeline
