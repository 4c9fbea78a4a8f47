#pragma once
// Control-point suggestions for a project (the adapter of core/sfm/point_suggestion.h): the
// project's cameras (measured GPS/INS poses, or a stored run's adjusted poses and intrinsics
// where the run adjusted the image), a control point's observations, and the single-ray cut
// with the project's scene surface: the DEM's TIN (pipeline::BuildProjectScene) with the DEM's
// vertical sigma (the adjustment's scene_sigma_m and scene_cell_sigma_m combined), else, when
// the project has no DEM or the ray misses it, a horizontal plane at the point's surveyed height
// (its survey sigma_z). Used by `aerotri-cli suggest` and the GUI's Document.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/dem/surface.h"
#include "core/geo/georeference.h"
#include "core/project/project.h"
#include "core/sfm/point_suggestion.h"

namespace aerotri::pipeline {

struct StoredRun;

// A run's adjusted poses (in the project's current ENU frame: the run's origin may differ) and
// intrinsics, per image name, for the images of `project` the run adjusted. Empty with a
// warning when the run was made in another CRS than the project now has.
struct RunPoses {
  std::map<std::string, Pose> pose;
  std::map<std::string, Intrinsics> intrinsics;
  std::string warning;
};
RunPoses AdjustedPoses(const Project& project, const geo::Georeference& georef,
                       const StoredRun& run);

// Every image with a pose and a sensor; run may be null (measured poses). An adjusted sensor is
// used only while the image still has the size the run adjusted.
std::vector<sfm::SuggestionCamera> SuggestionCameras(const Project& project,
                                                     const geo::Georeference& georef,
                                                     const StoredRun* run);

// The surveyed point in ENU; nullopt if not finite or not convertible.
std::optional<Eigen::Vector3d> SurveyedEnu(const geo::Georeference& georef,
                                           const ControlPoint& point);

// A DEM's TIN as the surface of a single-ray cut (exact ray intersection, the face's normal),
// named "the DEM", with vertical sigma sigma_z (metres).
sfm::CutSurface DemCutSurface(std::shared_ptr<const dem::DemSurface> surface, double sigma_z);

// The DEM's vertical sigma for the cut: hypot(scene_sigma_m, scene_cell_sigma_m) of the
// project's adjustment settings (their defaults when the settings do not parse).
double DemSigmaZ(const Project& project);

// The input of sfm::LocatePoint for a control point: its observations of images among the
// cameras, the surveyed position, and the surface for a single ray: `dem` (may be null or
// empty) with the plane at the surveyed height as the fallback, else that plane alone.
// `plane_name` names that plane in the position's note (default: why there is no DEM cut).
sfm::PointInput SuggestionInput(const ControlPoint& point,
                                const std::vector<sfm::SuggestionCamera>& cameras,
                                const std::optional<Eigen::Vector3d>& surveyed_enu,
                                const sfm::CutSurface* dem = nullptr,
                                const std::string& plane_name = {});

struct PointSuggestions {
  sfm::PointPosition position;
  std::vector<sfm::Suggestion> images;  // ranked
};
// A point seen in one image of a project with a DEM is cut with the DEM (the scene is built
// only then). Throws InputError naming the project file when the point does not exist.
PointSuggestions SuggestControlPoint(const Project& project, const StoredRun* run,
                                     const std::string& point_id);

}  // namespace aerotri::pipeline
