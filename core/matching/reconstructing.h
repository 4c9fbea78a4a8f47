#pragma once
// The reconstructing matcher: incremental matching in view-selection order against a growing
// set of scene points.
//
// Images are visited in a greedy view-selection order (start: the image with most pairs; next:
// the unvisited image with most pairs to visited images). The first image seeds the point set
// by back-projecting all its features onto the scene (DEM/plane). For every next image j:
//   1. every point visible from j's current pose (measured, or moved with its group) is
//      predicted in j;
//   2. primary set: bucketing over the predictions, points with more observations first,
//      matched inside reconstructing_primary_radius_px (750 px);
//   3. bundle adjustment of the current camera only (pose prior + reprojection against the
//      fixed points, refine.h RefineSinglePose); when the image belongs to a camera group
//      (MatchImage::group), of the whole group as one rigid body (RefineGroupPoses) over this
//      image's primary matches and the matched observations of the members visited before;
//      all members move, so the members visited later are predicted from the adjusted pose;
//   4. secondary set: all remaining visible points predicted with the refined pose, window
//      secondary_radius_px and the epipolar band to the point's first observation;
//   5. verification per source image (the point's first view) by RANSAC F, Sampson bound;
//   6. verified points gain the observation and are re-triangulated (core/sfm) with all their
//      views; j's unmatched features become new points back-projected onto the scene.
// At the end single-view points are removed; the remaining points are the tracks. Pairwise
// matches (first view, j) are reported per image pair for storage and statistics.

#include <vector>

#include "core/matching/matcher.h"

namespace aerotri::matching {

struct ReconstructingRun {
  MatchingRun run;            // per-pair results (verified matches) + statistics
  std::vector<int> order;     // visiting order (indices into images)
  std::vector<Pose> refined;  // per image: pose after its (camera or group) adjustment
  // Tracks: per point, (image index, feature index) observations, >= 2 each.
  std::vector<std::vector<std::pair<int, uint32_t>>> tracks;
};

// pairs: the view-selection adjacency (which images overlap). Throws InputError for invalid
// pairs; Cancelled when asked to stop (checked per image).
ReconstructingRun MatchReconstructing(const std::vector<MatchImage>& images,
                                      const std::vector<std::pair<int, int>>& pairs,
                                      const SceneModel& scene, const MatchingOptions& options,
                                      Progress& progress);

}  // namespace aerotri::matching
