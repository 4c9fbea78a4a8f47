#pragma once
// The scene of a run (DESIGN.md §2): the one approximation of the terrain that view selection,
// guided matching, the adjustment's scene term and the GUI's Scene 3D share.
//
// BuildProjectScene is the only place that turns a project into a scene. It decides, once:
//  - the kind: the DEM when the project has one and the caller asks for it, else the plane;
//  - the plane height (ENU z at the block centre): the project's ground_plane_height, else the
//    mean of the DEM's real samples under the block, else a height estimated by the caller
//    (from the first matches, EstimateGroundFromMatches below), else an InputError
//    that names the fixes;
//  - the region of the DEM to load: the terrain the block can see. Each camera's view frustum is
//    cut with the lowest terrain under the block (a first coarse load of the DEM gives it), the
//    far end of oblique views is cut at `horizon_range_factor` heights, and every footprint is
//    grown by the pose uncertainty (3 sigma of the GPS position plus 3 sigma of the attitude
//    over the slant range). A DEM clipped to the block is fine: outside the DEM the scene
//    continues as the plane that dem::LoadDem fits to the DEM's edge, and each image whose
//    footprint lies partly outside gets a warning naming the fraction.
//  - the ENU placement (the project's Georeference) and the vertical datum (project "dem").
//
// Thread safety: a built ProjectScene is immutable; the adapters it hands out are thread-safe.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/adjust/scene.h"
#include "core/dem/raster.h"
#include "core/dem/surface.h"
#include "core/geo/georeference.h"
#include "core/matching/geometry.h"
#include "core/project/project.h"
#include "core/selection/selection.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::pipeline {

struct SceneOptions {
  // The DEM's region: rays farther than this many heights above the ground are cut away.
  double horizon_range_factor = 3.0;
  // Margin around the region (DEM samples just outside the footprints keep the TIN's edge
  // faces whole), metres.
  double margin_m = 50.0;
  // Pose uncertainty used to grow the footprints when an image states none: metres, degrees.
  double default_position_sigma_m = 5.0;
  double default_attitude_sigma_deg = 2.0;
  // DEM grid spacing, metres (0 = native).
  double spacing_m = 0.0;
  // The TIN for view selection is simplified (settings.selection.dem_max_faces,
  // dem_max_error_m); the full TIN serves matching and the adjustment, whose accuracy depends
  // on it.
  dem::TinOptions selection_tin{200000, 0.0};
  // A footprint with more than this fraction outside the DEM is named in a warning.
  double warn_outside_fraction = 0.01;

  std::vector<std::string> Check() const;
};

struct ProjectScene {
  selection::SceneKind kind = selection::SceneKind::kPlane;
  double plane_z = 0.0;      // ENU z of the ground plane (set for both kinds)
  std::string plane_source;  // how plane_z was found, for the report
  // kDem: the grid in ENU, its full TIN and a simplified TIN for view selection (the same object
  // when the full one is small enough).
  std::shared_ptr<const dem::DemGrid> grid;
  std::shared_ptr<const dem::DemSurface> surface;
  std::shared_ptr<const dem::DemSurface> selection_surface;
  std::string dem_path;
  dem::DemLoadReport dem_report;
  dem::EnuBox region;  // XY region the DEM was loaded over
  // Per image (project index): fraction of its footprint outside the DEM (-1: not computed).
  std::vector<double> outside_fraction;
  std::vector<std::string> warnings;  // also logged

  std::string Name() const { return selection::SceneKindName(kind); }
  selection::Scene ForSelection() const;
  std::unique_ptr<matching::SceneModel> ForMatching() const;
  std::unique_ptr<adjust::SceneSurface> ForAdjustment() const;
};

// Builds the scene of a run. kind kDem needs a DEM in the project (InputError otherwise).
// estimated_plane_z: a ground height (ENU z) estimated from matches, used only when the
// project states none and there is no DEM. Throws InputError when no plane height can be
// found, naming the fixes. Reports progress; throws Cancelled.
ProjectScene BuildProjectScene(const Project& project, const geo::Georeference& georef,
                               selection::SceneKind kind, const SceneOptions& options,
                               Progress& progress,
                               std::optional<double> estimated_plane_z = std::nullopt);

// The same with the project's own georeference and settings (selection.dem_max_faces,
// dem_max_error_m), the kind defaulting to DefaultSceneKind: for the commands and GUI views that
// run one stage (select, bench-matching, the view graph, Scene 3D). With a workspace, a project
// with neither DEM nor ground height gets the height from EstimateGroundFromMatches (features
// are extracted into the workspace if missing), as `run` does.
ProjectScene BuildProjectScene(const Project& project, std::optional<selection::SceneKind> kind,
                               Progress& progress, Workspace* workspace = nullptr);

// A ground height for a block with neither a DEM nor a stated height (EXIF-only UAV blocks):
// SIFT features (extracted into the workspace if missing), an unguided FLANN pass on the
// closest image pairs (horizontal distance of the measured centres, up to max_pairs), and the
// median ENU z of the verified matches triangulated with the measured poses. Rough attitudes
// tilt the rays, but the median over hundreds of points of several pairs is good to a few
// percent of the flying height, which is what a guided matcher's first prediction needs.
// nullopt (with a warning) when fewer than min_points triangulate.
struct GroundEstimate {
  double plane_z = 0;
  size_t points = 0, pairs = 0;
};
std::optional<GroundEstimate> EstimateGroundFromMatches(const Project& project,
                                                        Workspace& workspace, Progress& progress,
                                                        int max_pairs = 12, size_t min_points = 20);

// The median DEM height (ENU z) under camera centres, from a coarse look at the DEM over their
// box (+ 100 m): the plane the scene and `check` cut footprints with when the project states no
// ground height. nullopt without centres. Throws InputError when the box does not touch the DEM.
std::optional<double> TerrainUnderCameras(const std::string& dem_path, dem::VerticalDatum vertical,
                                          const geo::LocalFrame& frame,
                                          const std::vector<Eigen::Vector3d>& centres,
                                          Progress& progress);

// The scene kind a project suggests: the DEM when it has one.
selection::SceneKind DefaultSceneKind(const Project& project);

// The DEM (TIN) as a scene surface for the adjustment (Euclidean signed distance via the CGAL
// AABB tree).
class DemSceneSurface : public adjust::SceneSurface {
 public:
  explicit DemSceneSurface(std::shared_ptr<const dem::DemSurface> surface)
      : surface_(std::move(surface)) {}
  double SignedDistance(const Eigen::Vector3d& X, Eigen::Vector3d* gradient) const override;
  const dem::DemSurface& surface() const { return *surface_; }

 private:
  std::shared_ptr<const dem::DemSurface> surface_;
};

}  // namespace aerotri::pipeline
