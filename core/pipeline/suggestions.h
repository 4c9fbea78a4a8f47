#pragma once
// Control-point suggestions for a project (the adapter of core/sfm/point_suggestion.h): the
// project's cameras (measured GPS/INS poses, or a stored run's adjusted poses and intrinsics
// where the run adjusted the image), a control point's observations, and the single-ray cut
// with a horizontal plane at the point's surveyed height (its survey sigma_z). Used by
// `aerotri-cli suggest` and the GUI's Document.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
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

// The input of sfm::LocatePoint for a control point: its observations of images among the
// cameras, the surveyed position, and the plane at the surveyed height.
sfm::PointInput SuggestionInput(const ControlPoint& point,
                                const std::vector<sfm::SuggestionCamera>& cameras,
                                const std::optional<Eigen::Vector3d>& surveyed_enu);

struct PointSuggestions {
  sfm::PointPosition position;
  std::vector<sfm::Suggestion> images;  // ranked
};
// Throws InputError naming the project file when the point does not exist.
PointSuggestions SuggestControlPoint(const Project& project, const StoredRun* run,
                                     const std::string& point_id);

}  // namespace aerotri::pipeline
