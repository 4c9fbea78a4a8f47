#pragma once
// Pairwise feature matching: the FLANN baseline and the guided matchers (homography, DEM).
//
// Guided matching predicts where a feature of image 1 must appear in image 2 from the measured
// poses and a scene approximation, and searches only a window around the prediction, so the
// cost per feature no longer grows with the image size:
//   1. primary set: features drawn by bucketing over the overlap (bucketing.h), each matched
//      by exact nearest neighbour inside primary_radius_px of the prediction;
//   2. refinement: homography matcher — a robust homography and F from the primary matches;
//      DEM matcher — a two-view bundle adjustment of both poses against the DEM over the
//      primary matches (reprojection + pose prior + scene error, refine.h), F separately, and
//      a refined scene: the DEM corrected locally by the height residuals of the primary
//      matches triangulated with the refined poses (height_correction.h);
//   3. secondary set: all remaining overlap features, predicted with the refined model, window
//      secondary_radius_px AND a band of epipolar_band_px around the epipolar line of F;
//   4. verification: RANSAC F over all matches, Sampson error < max_sampson_px2.
// The baseline (flann.h) matches every feature against a FLANN index of the other image with
// the same descriptor tests and the same verification.
//
// Coordinates: keypoints are undistorted once (MatchImage::points) and all geometry works in
// undistorted pixels (geometry.h). Matches refer to keypoint indices of the stored FeatureSets.
// Thread safety: MatchPair* functions are reentrant; MatchImage is read-only during matching.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/camera/intrinsics.h"
#include "core/camera/pose.h"
#include "core/matching/descriptor_search.h"
#include "core/matching/geometry.h"
#include "core/matching/kdtree2d.h"
#include "core/matching/verification.h"
#include "core/store/workspace.h"
#include "core/util/progress.h"

namespace aerotri::matching {

enum class MatcherKind {
  kFlannKdTree,
  kFlannKMeans,
  kFlannAuto,
  kHomography,
  kDem,
  kReconstructing
};
// "flann-kdtree", "flann-kmeans", "flann-auto", "homography", "dem", "reconstructing".
const char* MatcherName(MatcherKind kind);
std::optional<MatcherKind> ParseMatcher(const std::string& name);  // also "flann" = kd-tree
// Every matcher, in the one order the CLI, the GUI, the settings and messages list them.
inline constexpr MatcherKind kMatcherKinds[] = {
    MatcherKind::kFlannKdTree, MatcherKind::kFlannKMeans, MatcherKind::kFlannAuto,
    MatcherKind::kHomography,  MatcherKind::kDem,         MatcherKind::kReconstructing};
// MatcherName of each kMatcherKinds, and the same joined with ", " (for messages).
std::vector<std::string> MatcherNames();
std::string MatcherNameList();

struct FlannOptions {
  int kdtree_trees = 4;                   // randomized kd-trees (FLANN KDTreeIndexParams)
  int kmeans_branching = 32;              // hierarchical k-means branching factor
  int kmeans_iterations = 11;             // k-means iterations per level
  int checks = 128;                       // leaves visited per query (accuracy/speed trade-off)
  double target_precision = 0.9;          // auto-tuned index: wanted fraction of exact neighbours
  double autotune_sample_fraction = 0.1;  // auto-tuned index: descriptors used for tuning
};

struct PairRefinementOptions {
  double reprojection_sigma_px = 1.0;  // std. dev. of keypoint positions, pixels
  double huber_px = 3.0;               // Huber threshold on whitened reprojection residuals
  double position_sigma_m = 5.0;       // prior std. dev. of each camera centre coordinate, m
  double rotation_sigma_deg = 1.0;     // prior std. dev. of each rotation axis, degrees
  double scene_sigma_m = 3.0;          // std. dev. of a point's height about the DEM, m
  int max_iterations = 50;             // Levenberg-Marquardt iterations
  // Refined scene (height_correction.h): the DEM shifted locally by the median height residual
  // of the nearest primary matches triangulated with the refined poses, on a grid of
  // correction_cols x correction_rows cells over image 1. 0 neighbours = the plain DEM.
  // Median of 3 on a 32 x 24 grid: on the demo survey (urban, 90 m DEM) the DEM's error varies
  // over tens of metres, so the correction must stay local; 3 still rejects a single sample on
  // a roof (demo, 1,500 primaries: after/before 0.20; 9 on 16 x 12: 0.55).
  int correction_neighbours = 3;
  int correction_cols = 32, correction_rows = 24;
  double correction_min_angle_deg = 1.0;  // rays intersecting at a smaller angle are no sample
};

struct MatchingOptions {
  DescriptorTestOptions descriptor;                 // distance 0.5, ratio 0.6 on unit descriptors
  VerificationOptions verification;                 // Sampson < 0.25 px^2
  double primary_radius_px = 200.0;                 // search radius of the primary set, pixels
  double secondary_radius_px = 100.0;               // search radius of the secondary set, pixels
  double reconstructing_primary_radius_px = 750.0;  // reconstructing matcher's primary radius
  double epipolar_band_px = 15.0;  // half width of the secondary epipolar band, pixels
  // Features drawn for the primary set per pair. Real images match only ~25 % of the draws
  // (ratio test in a 200 px window); the DEM matcher's refined scene needs the density.
  int primary_count = 1500;
  int bucket_cols = 10;  // bucketing grid over image 1 for the primary draw
  int bucket_rows = 10;
  int min_primary_matches = 12;  // fewer -> the pair fails (no refinement possible)
  // RANSAC threshold (px) of the coarse H / F from the primary set; loose, because the
  // primary matches only steer the secondary search.
  double coarse_threshold_px = 3.0;
  PairRefinementOptions refinement;
  FlannOptions flann;
  int num_threads = 0;  // pairs matched concurrently; 0 = hardware concurrency
  uint64_t seed = 1;    // bucketing draws

  std::vector<std::string> Check() const;
};

// One image prepared for matching.
struct MatchImage {
  std::string name;
  Intrinsics intrinsics;
  Pose pose;  // measured (GPS/INS) pose, ENU
  FeatureSet features;
  std::vector<Eigen::Vector2f> points;  // undistorted keypoint positions, pixels
  KdTree2D tree;                        // over points
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity(), K_inv = Eigen::Matrix3d::Identity();
  // Camera group (Image::group: rig, sweep camera) as an index, -1 = none. Members of a group
  // have mutually rigid measured poses; the reconstructing matcher adjusts them together.
  int group = -1;

  static MatchImage Make(std::string name, const Intrinsics& intrinsics, const Pose& pose,
                         FeatureSet features);
  bool Contains(const Eigen::Vector2d& undistorted_px, double margin = 0) const;
};

struct PairResult {
  PairMatches matches;                  // verified matches (matches.verified = true when ok)
  bool ok = false;                      // verification succeeded
  std::string failure;                  // why not ok (for logs)
  size_t correspondences_all = 0;       // before verification
  size_t correspondences_verified = 0;  // after verification
  size_t primary_matches = 0;
  double matching_s = 0, adjustment_s = 0, verification_s = 0;  // this pair, seconds
  // |predicted - matched| (px) on verified secondary matches, with the measured poses (before)
  // and with the refined model (after). Empty for the baseline. DEM matcher: before = measured
  // poses on the DEM; after = refined poses on the refined scene (the prediction the secondary
  // search used).
  std::vector<double> error_before_px, error_after_px;
  Pose refined1, refined2;  // DEM matcher: refined poses
};

// Homography matcher: plane z = plane_height (ENU).
PairResult MatchPairHomography(const MatchImage& a, const MatchImage& b, double plane_height,
                               const MatchingOptions& options, uint64_t seed);
// DEM matcher over any scene model (PlaneScene or a DEM adaptor).
// backprojected: optional BackProjectAll(a, scene), shared between the pairs of image a.
PairResult MatchPairDem(const MatchImage& a, const MatchImage& b, const SceneModel& scene,
                        const MatchingOptions& options, uint64_t seed,
                        const std::vector<std::optional<Eigen::Vector3d>>* backprojected = nullptr);
// Every feature of a intersected with the scene along its ray from the measured pose.
std::vector<std::optional<Eigen::Vector3d>> BackProjectAll(const MatchImage& a,
                                                           const SceneModel& scene);
// The ray's first scene intersection by iterating on the height field (Height() and Bound()
// only), started at height start_z (NaN: mid-range). Returns a point within 1 mm of the hit,
// or nullopt when the scene gives no bound or the ray is not steep enough against the slopes
// under it for the hit to be unique (then the caller casts the ray: scene.Intersect).
std::optional<Eigen::Vector3d> IntersectHeightField(const SceneModel& scene,
                                                    const Eigen::Vector3d& C,
                                                    const Eigen::Vector3d& ray, double start_z);
// The ray's scene intersection starting from a nearby surface point (a previous hit):
// IntersectHeightField from the hint's height (NaN: none), scene.Intersect when it returns
// nullopt.
std::optional<Eigen::Vector3d> IntersectNear(const SceneModel& scene, const Eigen::Vector3d& C,
                                             const Eigen::Vector3d& ray,
                                             const Eigen::Vector3d& hint);

// Window matching, exposed for tests and the reconstructing matcher: each query feature of a
// is matched to the nearest descriptor among b's features within `radius` of its prediction
// (and, with F, within `band` px of its epipolar line). One-to-one in b (best distance wins).
struct WindowQuery {
  uint32_t index1 = 0;        // feature of a
  Eigen::Vector2d predicted;  // undistorted pixels in b
};
std::vector<FeatureMatch> MatchInWindows(const MatchImage& a, const MatchImage& b,
                                         const std::vector<WindowQuery>& queries, double radius,
                                         const Eigen::Matrix3d* F, double band,
                                         const DescriptorTests& tests);

// Lower level: query descriptors from any FeatureSet (index1 indexes it), optional epipolar
// line per query in b (a, b, c with a^2 + b^2 = 1, so l . x is the distance in pixels).
std::vector<FeatureMatch> MatchQueriesInWindows(const FeatureSet& query_descriptors,
                                                const std::vector<WindowQuery>& queries,
                                                const std::vector<Eigen::Vector3d>* lines,
                                                const MatchImage& b, double radius, double band,
                                                const DescriptorTests& tests);

// Statistics of one matcher over all pairs (DESIGN.md §6 "matching").
struct MatchingStatistics {
  std::string method;
  size_t pairs = 0, pairs_verified = 0;
  double matching_s = 0, adjustment_s = 0, verification_s = 0;  // summed over pairs (CPU)
  double wall_s = 0;                                            // wall clock, all threads
  size_t correspondences_all = 0, correspondences_verified = 0;
  double prediction_before_median_px = -1;  // -1 = not applicable
  double prediction_after_median_px = -1;
  double mean_observations_per_point = 0;  // features per track after track building
  size_t tracks = 0;
};

struct MatchingRun {
  std::vector<PairResult> pairs;
  MatchingStatistics statistics;
};

// Matches the given pairs (indices into images) with one matcher, in parallel over pairs.
// kReconstructing is not pairwise: it runs MatchReconstructing (reconstructing.h) over the
// pairs as adjacency and returns its per-pair matches and statistics.
// scene: required for kDem and kReconstructing (else InputError); plane_height: for kHomography.
// Checks progress for cancellation between pairs (throws Cancelled).
MatchingRun MatchPairs(const std::vector<MatchImage>& images,
                       const std::vector<std::pair<int, int>>& pairs, MatcherKind kind,
                       const SceneModel* scene, double plane_height, const MatchingOptions& options,
                       Progress& progress);

// The two halves of MatchPairs for the pairwise matchers (every kind but kReconstructing), so a
// run's pairs can be matched in parts elsewhere (core/distributed) with the same results:
// MatchPairList matches the pairs (results in the order of pairs); seed_index[p] is pair p's
// index in the whole run, which seeds its bucketing draws (empty: p itself). setup_s receives
// the CPU seconds of the FLANN indices and DEM back-projections (once per image).
std::vector<PairResult> MatchPairList(
    const std::vector<MatchImage>& images, const std::vector<std::pair<int, int>>& pairs,
    MatcherKind kind, const SceneModel* scene, double plane_height, const MatchingOptions& options,
    Progress& progress, const std::vector<size_t>& seed_index = {}, double* setup_s = nullptr);
// SummarizePairs: the statistics of all pair results of a run (sums, prediction-error medians,
// tracks; logs the pairs that were not verified); setup_s is added to matching_s, wall_s is 0.
MatchingStatistics SummarizePairs(const std::vector<MatchImage>& images,
                                  const std::vector<std::pair<int, int>>& pairs, MatcherKind kind,
                                  const std::vector<PairResult>& results, double setup_s = 0);

}  // namespace aerotri::matching
