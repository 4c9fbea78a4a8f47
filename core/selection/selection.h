#pragma once
// Pose-based view selection: which image pairs overlap enough, under a similar enough viewing
// direction, to be worth matching.
//
// For cameras i and j, R_j^i is the part of the scene visible in j that camera i also sees,
// clipped to i's image and with hidden regions removed (core/dem/view.h). With A_i the area of
// image i and a(.) areas in image i (normalised image units, proportional to pixels):
//   O_ij     = min(a(R_j^i) / A_i, a(R_i^j) / A_j)
//   alpha_ij = angle between the optical axes of i and j
// A pair is selected when O_ij > min_overlap and alpha_ij <= max_angle_deg (the thresholds,
// 0.3 and 30 deg by default).
//
// The connectivity rule then adds pairs the thresholds missed, from the pool of measured pairs
// with O_ij > floor_overlap and alpha_ij <= connect_max_angle_deg (0.1 and 65 deg):
//  1. partners: in order of falling O_ij, a pool pair is added while one of its two images has
//     fewer than min_partners (2) selected partners. So every image ends with at least
//     min_partners partners where the pool has them, and they are its best-overlapping ones
//     beyond those the thresholds already gave it.
//  2. components: Kruskal over the rest of the pool by falling O_ij (a maximum spanning forest
//     over overlap between the components): a pair is added when it joins two components,
//     until no pool pair joins two components. Blocks whose footprints do not overlap by more
//     than floor_overlap stay separate components: nothing is invented.
// Each ViewPair says which rule selected it (ViewPair::reason).
//
// The view angle. alpha_ij stays the angle between the optical axes (the thesis' definition).
// The alternative, the angle between the two rays to the overlap's centre (the intersection
// angle), was considered and rejected: for converging obliques that look at one area it is
// nearly the same as the axis angle (so it does not rescue them), and for nadir strips it grows
// with the base (about 44 deg for two nadir images at 27 % side overlap, whose images of flat
// ground are similarities of each other and match perfectly). What decides whether SIFT matches
// a pair is how differently the two images distort the shared ground patch; for a four-heading
// oblique cross at tilt t the axes differ by up to 2t (60 deg at t = 30 deg) while the ground
// patch is distorted by only 1/cos^2(t) (1.33) in the worst, 90-deg-heading case and not at all
// between opposite headings (same foreshortening axis, 180 deg rotation that SIFT's rotation
// invariance absorbs). SIFT stays reliable up to such a transition tilt of about 2 (Morel & Yu,
// ASIFT, SIAM J. Imaging Sci. 2009). Hence the connectivity rule keeps the axis angle but with
// a relaxed limit: 65 deg admits a 30-deg oblique cross (41-60 deg between headings) and the
// 90-deg-heading pairs of a 45-deg cross (60 deg), and still rejects pairs looking at the
// ground from opposite sides at 45 deg tilt (90 deg), whose facades and occlusions differ.
//
// Cost: one view per camera (O(n)), candidate pairs from intersecting the views' XY boxes
// (CGAL box_intersection_d, O(n log n + k)), then the k candidates evaluated on all cores.
//
// The scene is either the ground plane z = h (ENU) or a DEM TIN. Inputs are plain cameras
// (intrinsics + pose in the computation frame); pipeline::SelectViewsForProject()
// (core/pipeline/project_selection.h) builds them from a project.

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
  // The connectivity rule (see above). min_partners = 0 and connect_components = false give the
  // thresholds alone.
  int min_partners = 2;                 // partners every image keeps (from the pool), >= 0
  double floor_overlap = 0.1;           // pool: O_ij > floor_overlap, in [0, 1)
  double connect_max_angle_deg = 65.0;  // pool: alpha_ij <= this, in (0, 180]
  bool connect_components = true;       // join components by their best pool pair
  // Worker threads; 0 = all hardware threads.
  int threads = 0;
  // How views are formed (near plane, horizon cut, border sampling).
  dem::ViewOptions view;

  std::vector<std::string> Check() const;
};

// Why a pair was selected.
enum class PairReason {
  kThresholds,   // O_ij > min_overlap and alpha_ij <= max_angle_deg
  kMinPartners,  // connectivity rule 1: an image had fewer than min_partners partners
  kComponents,   // connectivity rule 2: joins two components of the geometry graph
};
const char* PairReasonName(PairReason reason);  // "thresholds" | "min_partners" | "components"
// The reason of a PairReasonName() string; false when `name` is none of them.
bool PairReasonFromName(const std::string& name, PairReason* reason);

struct ViewPair {
  int i = 0, j = 0;         // camera indices, i < j
  double overlap = 0.0;     // O_ij
  double overlap_ij = 0.0;  // a(R_j^i) / A_i
  double overlap_ji = 0.0;  // a(R_i^j) / A_j
  double angle_deg = 0.0;   // alpha_ij
  PairReason reason = PairReason::kThresholds;
  bool added_for_connectivity() const { return reason != PairReason::kThresholds; }
};

struct SelectionResult {
  SceneKind scene = SceneKind::kPlane;
  size_t cameras = 0;
  std::vector<ViewPair> pairs;      // selected pairs, sorted by (i, j)
  size_t candidates = 0;            // pairs whose view boxes intersect
  size_t evaluated = 0;             // candidates within the (wider) angle limit, measured
  size_t cameras_without_view = 0;  // cameras that see nothing of the scene
  size_t added_min_partners = 0;    // pairs with reason kMinPartners
  size_t added_components = 0;      // pairs with reason kComponents
  double seconds_views = 0.0, seconds_pairs = 0.0;

  // Pairs the connectivity rule added (added_min_partners + added_components).
  size_t AddedForConnectivity() const { return added_min_partners + added_components; }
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
