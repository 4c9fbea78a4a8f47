#pragma once
// The matching stage on a project: preparing images (intrinsics, measured poses, stored
// features, undistorted positions), the scene (DEM TIN or ground plane), candidate pairs, and
// the statistics in report.json form (DESIGN.md §6 "matching").
//
// Settings (Project::settings, all optional; defaults = the options structs' defaults): the
// sections "features" (SiftSchema) and "matching" (MatchingSchema); docs/settings.md lists
// their keys. An unknown key or a value of the wrong type or range throws InputError naming
// "settings.<stage>.<key>" (option_schema.h).

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/features/sift.h"
#include "core/matching/matcher.h"
#include "core/project/option_schema.h"
#include "core/project/project.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::dem {
class DemSurface;
}

namespace aerotri::matching {

// The one description of the "features" and "matching" sections.
const schema::Schema<SiftOptions>& SiftSchema();
const schema::Schema<MatchingOptions>& MatchingSchema();

SiftOptions SiftOptionsFromProject(const Project& project);
MatchingOptions MatchingOptionsFromProject(const Project& project);

// Images of the project with their files, for ExtractFeatures.
std::vector<ImageToExtract> ImagesToExtract(const Project& project);

// A SceneModel over a DEM TIN (core/dem), ENU metres. Thread-safe (the TIN is immutable).
class DemScene final : public SceneModel {
 public:
  explicit DemScene(std::shared_ptr<const dem::DemSurface> surface);
  std::optional<Eigen::Vector3d> Intersect(const Eigen::Vector3d& origin,
                                           const Eigen::Vector3d& direction) const override;
  std::optional<double> Height(double x, double y) const override;
  std::string Name() const override { return "dem"; }

 private:
  std::shared_ptr<const dem::DemSurface> surface_;
};

struct MatchingInputs {
  std::vector<MatchImage> images;     // images with a measured pose and stored features
  std::vector<int> project_index;     // index of images[k] in project.images
  double plane_height = 0;            // ground plane, ENU z
  std::unique_ptr<SceneModel> scene;  // the run's scene (DEM or ground plane)
};

// Loads everything the matchers need over the run's scene (pipeline::BuildProjectScene: the
// DEM TIN or the ground plane, and the plane height in ENU z). Images without a measured pose
// or without stored features are skipped with a warning.
// MatchImage::group: the images of an Image::group whose exposure times all exist and span at
// most camera_group_max_span_s (a rig or sweep camera; strips and flights span far more).
MatchingInputs PrepareMatching(const Project& project, const Workspace& workspace,
                               std::unique_ptr<SceneModel> scene, double plane_height,
                               Progress& progress, double camera_group_max_span_s = 2.0);

// DESIGN.md §6 "matching" object (+ timings and pair counts).
nlohmann::json StatisticsToJson(const MatchingStatistics& s);

}  // namespace aerotri::matching
