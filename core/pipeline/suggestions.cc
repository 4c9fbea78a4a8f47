#include "core/pipeline/suggestions.h"

#include <cmath>
#include <cstdio>

#include "core/pipeline/run.h"
#include "core/pipeline/run_store.h"
#include "core/pipeline/scene.h"
#include "core/pipeline/settings.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

RunPoses AdjustedPoses(const Project& project, const geo::Georeference& georef,
                       const StoredRun& run) {
  RunPoses out;
  if (run.crs != project.crs) {
    // Poses in another CRS would put every suggestion off by the difference of the CRSs.
    out.warning = "run " + std::to_string(run.info.id) +
                  ": made in another CRS than the project now has; its adjusted poses are not used";
    return out;
  }
  // The ENU origin moves when images are added to a project without a fixed origin: carry the
  // run's poses into the current frame (exact, both frames are Cartesian).
  geo::LocalFrame::Transform now_from_run;
  if (!SameOrigin(run.origin, georef.frame().origin()))
    now_from_run = georef.frame().FromFrame(geo::LocalFrame(run.origin));
  for (const StoredCamera& c : run.cameras) {
    if (!c.adjusted || !project.FindImage(c.name)) continue;
    out.pose[c.name] = PoseInFrame(c.pose, now_from_run);
    if (c.sensor >= 0 && c.sensor < static_cast<int>(run.sensors.size()))
      out.intrinsics[c.name] = run.sensors[static_cast<size_t>(c.sensor)].intrinsics;
  }
  return out;
}

std::vector<sfm::SuggestionCamera> SuggestionCameras(const Project& project,
                                                     const geo::Georeference& georef,
                                                     const StoredRun* run) {
  RunPoses adjusted;
  if (run) adjusted = AdjustedPoses(project, georef, *run);
  if (!adjusted.warning.empty()) LogWarning(adjusted.warning);
  std::vector<sfm::SuggestionCamera> out;
  for (const Image& img : project.images) {
    const Sensor* sensor = project.FindSensor(img.sensor);
    if (!sensor) continue;
    sfm::SuggestionCamera cam{img.name, Pose(), sensor->intrinsics};
    if (auto it = adjusted.pose.find(img.name); it != adjusted.pose.end()) {
      cam.pose = it->second;
    } else {
      try {
        const std::optional<Pose> pose = MeasuredPose(project, img, georef);
        if (!pose) continue;
        cam.pose = *pose;
      } catch (const std::exception& e) {
        LogWarning("image '" + img.name + "': no pose: " + e.what());
        continue;
      }
    }
    if (auto it = adjusted.intrinsics.find(img.name); it != adjusted.intrinsics.end() &&
                                                      it->second.width == cam.intrinsics.width &&
                                                      it->second.height == cam.intrinsics.height)
      cam.intrinsics = it->second;
    out.push_back(std::move(cam));
  }
  return out;
}

std::optional<Eigen::Vector3d> SurveyedEnu(const geo::Georeference& georef,
                                           const ControlPoint& point) {
  if (!point.xyz.allFinite()) return std::nullopt;
  try {
    return georef.MapToEnu(point.xyz);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

sfm::CutSurface DemCutSurface(std::shared_ptr<const dem::DemSurface> surface, double sigma_z) {
  sfm::CutSurface s;
  s.intersect = [surface = std::move(surface)](
                    const Eigen::Vector3d& C,
                    const Eigen::Vector3d& d) -> std::optional<sfm::SurfaceHit> {
    const std::optional<dem::RayHit> hit = surface->IntersectRay(C, d);
    if (!hit) return std::nullopt;
    return sfm::SurfaceHit{hit->point, surface->FaceNormal(hit->face)};
  };
  s.sigma_z = sigma_z;
  s.name = "the DEM";
  return s;
}

double DemSigmaZ(const Project& project) {
  adjust::AdjustOptions a;
  try {
    a = RunOptionsFromProject(project).adjustment.adjust;
  } catch (const InputError&) {
    // The settings problem is reported by `check` and `run`; the defaults serve here.
  }
  return std::hypot(a.scene_sigma_m, a.scene_cell_sigma_m);
}

sfm::PointInput SuggestionInput(const ControlPoint& point,
                                const std::vector<sfm::SuggestionCamera>& cameras,
                                const std::optional<Eigen::Vector3d>& surveyed_enu,
                                const sfm::CutSurface* dem, const std::string& plane_name) {
  sfm::PointInput in;
  for (const Observation& o : point.observations)
    for (size_t c = 0; c < cameras.size(); ++c)
      if (cameras[c].image == o.image) {
        in.observations.push_back({static_cast<int>(c), o.px, o.sigma_px});
        break;
      }
  in.surveyed = surveyed_enu;
  in.surveyed_sigma = point.sigma;
  // One ray cut with the terrain removes most of the pose error along the image.
  const bool with_dem = dem && !dem->empty();
  if (with_dem) in.surface = *dem;
  if (surveyed_enu) {
    const std::string name = !plane_name.empty() ? plane_name
                             : with_dem          ? "the plane at the surveyed height"
                                                 : "the plane at the surveyed height (no DEM)";
    sfm::CutSurface plane = sfm::CutSurface::Plane(surveyed_enu->z(), point.sigma.z(), name);
    (with_dem ? in.fallback : in.surface) = std::move(plane);
  }
  return in;
}

PointSuggestions SuggestControlPoint(const Project& project, const StoredRun* run,
                                     const std::string& point_id) {
  const ControlPoint* cp = project.FindControlPoint(point_id);
  if (!cp)
    throw InputError(project.file.string() + ": control_points: no point '" + point_id + "'");
  const geo::Georeference georef = MakeGeoreference(project);
  const std::vector<sfm::SuggestionCamera> cameras = SuggestionCameras(project, georef, run);
  const std::optional<Eigen::Vector3d> surveyed = SurveyedEnu(georef, *cp);
  // One ray: cut it with the surface that knows the point's height better. A point surveyed in
  // height (a GCP: centimetres) keeps the plane at its surveyed height; the DEM (metres, and a
  // DSM sees roofs and trees) serves a point without a usable height or with a looser one. On
  // the demo survey a GCP seen once lands 2.9 px from truth with the plane, 4.9 px with the DEM.
  const double dem_sigma_z = project.dem ? DemSigmaZ(project) : 0.0;
  const bool height_known = surveyed && cp->sigma.z() <= dem_sigma_z;
  std::string plane_name;
  if (project.dem && height_known) {
    char why[120];
    std::snprintf(why, sizeof why,
                  "the plane at the surveyed height (sigma_z %.2f m; the DEM's %.1f m)",
                  cp->sigma.z(), dem_sigma_z);
    plane_name = why;
  }
  sfm::PointInput in = SuggestionInput(*cp, cameras, surveyed, nullptr, plane_name);
  PointSuggestions out;
  out.position = sfm::LocatePoint(cameras, in);
  if (project.dem && !height_known && out.position.source != sfm::PointSource::kTriangulated &&
      !in.observations.empty()) {
    try {
      const ProjectScene scene =
          BuildProjectScene(project, selection::SceneKind::kDem, Progress::Null());
      const sfm::CutSurface dem = DemCutSurface(scene.surface, dem_sigma_z);
      in = SuggestionInput(*cp, cameras, surveyed, &dem);
      out.position = sfm::LocatePoint(cameras, in);
    } catch (const InputError& e) {
      // The plane's answer stands; `check` names the DEM's problem.
      LogWarning(std::string("suggest: the DEM is not used: ") + e.what());
      if (!out.position.note.empty()) out.position.note += " (the DEM cannot be used)";
    }
  }
  out.images = sfm::SuggestInImages(cameras, out.position, in.observations);
  return out;
}

}  // namespace aerotri::pipeline
