#pragma once
// Pose-based view selection: which image pairs overlap enough, under a similar enough viewing
// direction, to be worth matching.
//
// For cameras i and j, R_j^i is the part of the scene visible in j that camera i also sees,
// clipped to i's image and with hidden regions removed (core/dem/view.h). With A_i the area of
// image i and a(.) areas in image i (normalised image units, proportional to pixels):
//   O_ij     = min(a(R_j^i) / A_i, a(R_i^j) / A_j)
//   alpha_ij = angle between the optical axes of i and j
// A pair is selected when O_ij > min_overlap and alpha_ij <= max_angle_deg.
//
// Cost: one view per camera (O(n)), candidate pairs from intersecting the views' XY boxes
// (CGAL box_intersection_d, O(n log n + k)), then the k candidates evaluated on all cores.
//
// The scene is either the ground plane z = h (ENU) or a DEM TIN. Inputs are plain cameras
// (intrinsics + pose in the computation frame); SelectViewsForProject() in project_selection.h
// builds them from a project.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/dem/surface.h"
#include "core/dem/view.h"
#include "core/util/progress.h"

namespace aerotri::selection {

enum class SceneKind { kPlane, kDem };
const char* SceneKindName(SceneKind kind);  // "plane" | "dem"

// The scene approximation. For kDem, `dem` must outlive the selection.
struct Scene {
  SceneKind kind = SceneKind::kPlane;
  double plane_z = 0.0;                  // ENU z of the ground plane (kPlane)
  const dem::DemSurface* dem = nullptr;  // kDem
  static Scene Plane(double z) { return {SceneKind::kPlane, z, nullptr}; }
  static Scene Dem(const dem::DemSurface& s) { return {SceneKind::kDem, 0.0, &s}; }
};

struct SelectionCamera {
  Intrinsics intrinsics;
  Pose pose;
};

struct SelectionOptions {
  // Minimum overlap O_ij (fraction of the image area, exclusive).
  double min_overlap = 0.3;
  // Maximum angle between the viewing directions, degrees (inclusive).
  double max_angle_deg = 30.0;
  // Worker threads; 0 = all hardware threads.
  int threads = 0;
  // How views are formed (near plane, horizon cut, border sampling).
  dem::ViewOptions view;

  std::vector<std::string> Check() const;
};

struct ViewPair {
  int i = 0, j = 0;         // camera indices, i < j
  double overlap = 0.0;     // O_ij
  double overlap_ij = 0.0;  // a(R_j^i) / A_i
  double overlap_ji = 0.0;  // a(R_i^j) / A_j
  double angle_deg = 0.0;   // alpha_ij
};

struct SelectionResult {
  SceneKind scene = SceneKind::kPlane;
  size_t cameras = 0;
  std::vector<ViewPair> pairs;      // selected pairs, sorted by (i, j)
  size_t candidates = 0;            // pairs whose view boxes intersect
  size_t evaluated = 0;             // candidates that passed the angle test and were measured
  size_t cameras_without_view = 0;  // cameras that see nothing of the scene
  double seconds_views = 0.0, seconds_pairs = 0.0;

  // The geometry graph: for each camera, its selected neighbours (ascending).
  std::vector<std::vector<int>> Neighbours() const;
  // Dense adjacency matrix (cameras x cameras, 1 = selected). For small blocks and display.
  std::vector<std::vector<unsigned char>> AdjacencyMatrix() const;
  // Connected components of the geometry graph: component id per camera (0-based).
  std::vector<int> Components(int* count = nullptr) const;
};

// One camera's view of the scene (public for the GUI: footprints, and for tests).
dem::SceneView ViewOf(const SelectionCamera& camera, const Scene& scene,
                      const dem::ViewOptions& options);

// Overlap fractions of two views: returns {a(R_j^i)/A_i, a(R_i^j)/A_j}.
std::pair<double, double> PairOverlap(const SelectionCamera& ci, const dem::SceneView& vi,
                                      const SelectionCamera& cj, const dem::SceneView& vj);

// Runs the selection. Throws InputError when options fail Check() or the scene is kDem without
// a surface. Reports progress; throws Cancelled when cancelled.
SelectionResult SelectViews(const std::vector<SelectionCamera>& cameras, const Scene& scene,
                            const SelectionOptions& options, Progress& progress);

// Candidate pairs (i < j) whose boxes intersect, via CGAL box_intersection_d. Empty boxes are
// skipped. Sorted by (i, j).
std::vector<std::pair<int, int>> IntersectingBoxes(const std::vector<dem::EnuBox>& boxes);

}  // namespace aerotri::selection
