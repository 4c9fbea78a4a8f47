#pragma once
// View selection for a project: cameras from the measured poses, the scene from the project's
// ground-plane height or DEM, and the result as JSON (aerotri-cli select, the GUI view graph).

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/project/option_schema.h"
#include "core/project/project.h"
#include "core/selection/selection.h"

namespace aerotri::pipeline {

// Cameras of the images that have a measured pose (GPS + attitude) and a known sensor.
struct ProjectCameras {
  std::vector<selection::SelectionCamera> cameras;
  std::vector<int> image_index;      // camera k -> index into Project::images
  std::vector<std::string> skipped;  // "image 'X': no measured pose" etc.
};
ProjectCameras CamerasOf(const Project& project, const geo::Georeference& georef);

struct ProjectSelectionOptions {
  selection::SelectionOptions selection;  // O_ij / angle thresholds, threads, view options
  dem::TinOptions tin{200000, 0.0};       // TIN simplification of the run's scene for selection

  // Reads the "selection" settings of the project over the defaults (ProjectSelectionSchema).
  static ProjectSelectionOptions FromProject(const Project& project);
  std::vector<std::string> Check() const;
};

// The one description of the "selection" section of a project's settings (docs/settings.md).
// FromProject reads it strictly: an unknown key or a wrong type names "settings.selection.KEY".
const schema::Schema<ProjectSelectionOptions>& ProjectSelectionSchema();

struct ProjectSelection {
  selection::SelectionResult result;  // camera indices = indices into `image_names`
  std::vector<std::string> image_names;
  std::vector<int> image_index;      // camera k -> index into Project::images
  double plane_z = 0.0;              // ENU z of the ground plane (scene "plane")
  size_t dem_faces = 0;              // TIN faces (scene "dem")
  std::vector<std::string> skipped;  // images without a usable pose
};

// Selects the views over the run's scene (pipeline::ProjectScene::ForSelection: the DEM TIN or
// the ground plane). Throws InputError when the project has no usable cameras. Reports
// progress; honours cancellation.
ProjectSelection SelectViewsForProject(const Project& project, const selection::Scene& scene,
                                       const ProjectSelectionOptions& options, Progress& progress);

// {"scene":..,"min_overlap":..,"max_angle_deg":..,"cameras":..,"candidates":..,
//  "pairs":[{"i","j","image_i","image_j","overlap","overlap_ij","overlap_ji","angle_deg"}]}
// with i, j indices into the project's images.
nlohmann::ordered_json SelectionToJson(const ProjectSelection& selection,
                                       const selection::SelectionOptions& options);

}  // namespace aerotri::pipeline
