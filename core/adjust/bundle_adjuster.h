#pragma once
// Bundle adjustment on Ceres (modular: every cost term has its own switch, sigma and loss).
//
// State (what varies, see block.h for frames): tie/GCP points, camera centres and angle-axis
// rotations, per-sensor intrinsics (each parameter fixable, SubsetManifold), lever arm
// r_gps^ins, boresight, GPS bias per block or per flight, GPS drift per strip.
// Terms:
//   reprojection       tie-point pixels / sigma_px                    (options.reprojection)
//   gps                antenna position through the mounting model    (options.gps)
//   ins                attitude difference rotation vector             (options.ins)
//   mounting_priors    lever arm / boresight / bias / drift deviations (options.mounting_priors)
//   camera_groups      relative pose within a camera group             (options.camera_groups)
//   scene              tie point distance to the scene surface         (options.scene)
//   gcp                GCP pixels + GCP coordinates (sigma 0 = fixed)  (options.gcp)
// Check points are never part of the adjusted problem: TriangulateCheckPoints intersects them
// afterwards from their image observations with the adjusted cameras, so they measure the
// accuracy without steering it; ComputePrecision propagates the camera covariance to them.
//
// The datum (gauge) comes from the GCPs and/or the GPS priors. Without either the problem is
// rank deficient: the adjustment still converges (Levenberg-Marquardt is damped) but
// ComputePrecision reports that no precision is available.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/adjust/block.h"
#include "core/adjust/losses.h"
#include "core/adjust/scene.h"
#include "core/util/progress.h"

namespace aerotri::adjust {

struct TermOptions {
  bool enabled = true;  // false: the term is not added at all
  LossOptions loss;     // robust loss on the whitened residual
};

enum class GpsBiasMode {
  kNone,       // bias held at its value (Block::gps_bias)
  kBlock,      // one bias for the whole block (flight 0's entry, shared)
  kPerFlight,  // one bias per flight
};

enum class SolverChoice {
  kAuto,  // dense Schur < 60 cameras, sparse Schur < iterative_min_cameras, else iterative
  kDenseSchur,
  kSparseSchur,     // SuiteSparse Cholesky on the reduced camera system
  kIterativeSchur,  // conjugate gradients on the Schur complement, Schur-Jacobi preconditioner
};

struct AdjustOptions {
  TermOptions reprojection{true, {LossType::kHuber, 3.0}};
  TermOptions gps{true, {LossType::kSquared}};
  TermOptions ins{true, {LossType::kSquared}};
  TermOptions mounting_priors{true, {LossType::kSquared}};
  TermOptions camera_groups{false, {LossType::kSquared}};
  TermOptions scene{false, {LossType::kCauchy, 3.0}};
  TermOptions gcp{true, {LossType::kSquared}};

  bool estimate_lever_arm = false;                                     // r_gps^ins
  Eigen::Vector3d lever_arm_sigma_m = Eigen::Vector3d::Constant(0.1);  // deviation prior, m
  bool estimate_boresight = false;
  Eigen::Vector3d boresight_sigma_deg = Eigen::Vector3d::Constant(0.5);  // deviation prior, deg
  GpsBiasMode gps_bias = GpsBiasMode::kNone;
  Eigen::Vector3d gps_bias_sigma_m = Eigen::Vector3d::Constant(10.0);  // deviation prior, m
  bool estimate_gps_drift = false;
  Eigen::Vector3d gps_drift_sigma_m_s = Eigen::Vector3d::Constant(0.01);  // prior towards 0, m/s

  double group_sigma_m = 0.005;    // camera-group relative position sigma, metres
  double group_sigma_deg = 0.002;  // camera-group relative rotation sigma, degrees
  // Scene error model. A DEM's error is mostly correlated (SRTM: a bias of metres plus errors
  // that vary over hundreds of metres), so thousands of points each weighted with an
  // independent sigma would "know" the block's height to centimetres and overrule the GCPs.
  // The term therefore estimates one vertical DEM offset per cell of scene_cell_m (prior sigma
  // scene_cell_sigma_m, the DEM's absolute accuracy) and weights each point's distance to the
  // offset surface with scene_sigma_m (the DEM's local, uncorrelated part).
  // scene_cell_m = 0: no offsets, every point independent (a surface known exactly).
  double scene_sigma_m = 5.0;       // scene distance sigma about the cell's offset, metres
  double scene_cell_m = 500.0;      // cell size of the DEM offsets, metres (0 = none)
  double scene_cell_sigma_m = 5.0;  // prior sigma of a cell's DEM offset, metres
  const SceneSurface* scene_surface = nullptr;  // not owned; required when scene.enabled

  int max_iterations = 100;  // Levenberg-Marquardt iterations
  // Stopping rules. 1e-8 relative cost change (Ceres' default is 1e-6): on the demo block the
  // cost still creeps down by ~1e-8 per iteration long after the estimates have settled
  // (camera and check point results agree to 1e-4 m with 1e-12), so a tighter tolerance only
  // runs every round to max_iterations (adjustment 28 s -> 16 s at scale 0.05). That creep
  // came from the tie points under the robust loss; the inner iterations (bundle_adjuster.cc)
  // now remove it, so each solve reaches this tolerance in a few iterations.
  double function_tolerance = 1e-8;
  // Stopping rule on what the adjustment is for, the cameras: stop after the first accepted
  // step that moves no camera's image by step_tolerance_px or more, measured as
  // f * |delta rotation| + f * |delta C| / depth (depth: the median distance to its points).
  // With the tie points re-optimised exactly (inner iterations), the robust loss's
  // reweighting still lets the cost creep by ~1e-8 per iteration on the camera side: 42
  // iterations in one solve of the peer-benchmark survey after the cameras had settled.
  // That tail converges linearly, so the distance left exceeds the last step: 1.6e-3 px for
  // 1e-3 in test_adjust. 1e-3 px is 1/200 of the demo's tie sigma; 0 = off (only the
  // tolerances below stop).
  double step_tolerance_px = 1e-3;
  double parameter_tolerance = 1e-10;  // relative step size to stop
  double gradient_tolerance = 1e-12;   // max-norm of the projected gradient to stop
  // Threads of the covariance (precision). The solver itself runs on one thread: Ceres's
  // parallel sums depend on the scheduling, and results must be bit-identical on every run
  // and for every thread count (bundle_adjuster.cc).
  int num_threads = 2;
  SolverChoice solver = SolverChoice::kAuto;
  int iterative_min_cameras = 1500;  // kAuto switches to iterative Schur from here

  std::vector<std::string> Check() const;
};

// The DEM offsets the scene term estimated (AdjustOptions::scene_cell_m): cells of a grid
// anchored at the world origin, keyed by floor(x / cell_m), floor(y / cell_m).
struct SceneOffsets {
  double cell_m = 0;  // 0: none estimated
  std::map<std::pair<int64_t, int64_t>, double> offset_m;

  std::pair<int64_t, int64_t> Cell(const Eigen::Vector3d& X) const;
  // The offset of X's cell (positive: the surface lies below the points); 0 without one.
  double At(const Eigen::Vector3d& X) const;
};

struct AdjustSummary {
  bool usable = false;      // Ceres Solver::Summary::IsSolutionUsable
  std::string termination;  // Ceres message
  std::string solver;       // linear solver used
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;  // Ceres cost (1/2 sum rho)
  double time_s = 0;
  // The stopping rules this solve ran with: AdjustOptions::function_tolerance and
  // step_tolerance_px, or an outlier round's looser removal ones (OutlierOptions).
  double function_tolerance = 0, step_tolerance_px = 0;
  int cameras = 0, points = 0, observations = 0;  // in the problem
  int residuals = 0;                              // scalar residuals
  int parameters = 0;                             // free parameters (tangent space)
  double sigma0 = 0;           // a-posteriori sigma of unit weight sqrt(sum r^2 / (m - n)),
                               // residuals without the robust loss
  SceneOffsets scene_offsets;  // estimated DEM offsets (scene term with scene_cell_m > 0)
};

// Adjusts the block in place. Throws Cancelled (block unchanged) when the progress is
// cancelled, InputError for invalid options.
AdjustSummary Adjust(Block& block, const AdjustOptions& options, Progress& progress);

// Intersects every check point with at least two image observations from the current cameras
// (DLT + Gauss-Newton, core/sfm); marks CPs without enough observations inactive.
// Returns the number of triangulated CPs.
int TriangulateCheckPoints(Block& block);

struct OutlierOptions {
  int rounds = 3;                    // adjust-and-remove rounds (a final adjust follows)
  double max_reprojection_px = 3.0;  // tau_px: remove a tie point if any residual exceeds it
  // tau_m: remove if |distance to the scene| exceeds it; 0 = off. Uses
  // AdjustOptions::scene_surface whether or not the scene term is enabled.
  double max_scene_distance_m = 0;
  int min_observations = 2;  // tie points need at least this many active observations
  // Relative cost change at which a removal round stops (the final adjustment uses
  // AdjustOptions::function_tolerance). A removal round only has to tell residuals above tau_px
  // from the rest; converging it to 1e-8 spent most of the demo adjustment on the slow creep of
  // the very points it then removes (100 iterations instead of ~50, 39 -> 25 s).
  double removal_function_tolerance = 1e-6;
  // Camera step at which a removal round stops (AdjustOptions::step_tolerance_px; the larger
  // of the two applies).
  double removal_step_tolerance_px = 0.01;

  std::vector<std::string> Check() const;
};

struct OutlierRound {
  int round = 0;                 // 1-based
  int removed_reprojection = 0;  // points removed for a reprojection error > tau_px
  int removed_scene = 0;         // points removed for a scene distance > tau_m
  double rms_px = 0;             // reprojection RMS (pixels) of the active tie observations
  AdjustSummary adjust;
};

struct OutlierLoopResult {
  std::vector<OutlierRound> rounds;
  AdjustSummary final;  // the last adjustment
  int removed_total = 0;
};

enum class FinalAdjustment {
  kAlways,  // a final Adjust with the full stopping rules follows the removal rounds
  // When the last round removed nothing, its adjustment (at the removal tolerances) stands as
  // the final one: for a caller that re-adjusts anyway. EstimateTieVariance does (with new tie
  // sigmas), and converges a loose final adjustment when it has nothing to re-weight. On the
  // demo this saves one of five solves (1.4 s of the stage).
  kAfterRemoval,
};

// N rounds of Adjust + removal (the scene distance tested against tau_m is the distance to the
// offset surface when the adjustment estimated DEM offsets), then a final Adjust that only
// measures (see FinalAdjustment). A round that removes nothing skips the remaining removal
// rounds.
OutlierLoopResult AdjustWithOutlierRemoval(Block& block, const AdjustOptions& options,
                                           const OutlierOptions& outliers, Progress& progress,
                                           FinalAdjustment final = FinalAdjustment::kAlways);

// ---- variance components ------------------------------------------------------------------
//
// The tie points' sigma is a guess (a matcher's keypoints are good to 0.1-1 px depending on the
// images); the GPS/INS and GCP sigmas are stated by the operator and the equipment. A single
// a-posteriori factor sigma0 would rescale all of them by the ties' misfit: with ties four
// times better than stated (sigma0 ~0.4 on the demo) the GPS and GCP contributions to the
// precision would be claimed 2.5x better than they are. Instead the tie sigma is estimated
// as its own variance component (Foerstner/Koch): sigma_tie^2 = Omega_tie / r_tie, with
// Omega_tie the tie observations' squared whitened residuals and r_tie their redundancy, and the
// block is re-adjusted with it until the factor settles. r_tie = n_tie - u + 7: the ties
// determine every parameter but the 7 of the datum. What the other groups determine beyond that
// (a share of the camera centres and the systematic blocks, at most the others' residual count)
// is below 1 % of r_tie on any block with a few hundred tie points.

struct VarianceComponentOptions {
  bool tie_points = true;   // estimate the tie-point sigma (false: the stated tie sigma stays)
  int max_iterations = 4;   // re-adjustments at most
  double tolerance = 0.02;  // stop when the factor is within 1 +- tolerance
  std::vector<std::string> Check() const;
};

struct VarianceComponentResult {
  bool estimated = false;
  double stated_tie_sigma_px = 0;     // the median tie sigma before, pixels
  double estimated_tie_sigma_px = 0;  // after, pixels
  double tie_redundancy = 0;          // r_tie of the last estimate
  int iterations = 0;                 // re-adjustments done
};

// After the outlier loop (final = its last adjustment, replaced by the last re-adjustment):
// scales every active tie observation's sigma_px by sqrt(Omega_tie / r_tie) and re-adjusts,
// until the factor is within the tolerance. A final adjustment that stopped at looser rules
// than options' (FinalAdjustment::kAfterRemoval) is re-adjusted with options' even when no
// sigma changes. Throws Cancelled (block unchanged) when asked to.
VarianceComponentResult EstimateTieVariance(Block& block, const AdjustOptions& options,
                                            const VarianceComponentOptions& vc,
                                            AdjustSummary* final, Progress& progress);

// ---- precision --------------------------------------------------------------------------

struct Ellipsoid {
  Eigen::Vector3d semi_axes = Eigen::Vector3d::Zero();  // 1-sigma, metres, descending
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();   // columns: unit directions (world)
};
Ellipsoid ErrorEllipsoid(const Eigen::Matrix3d& covariance);

struct CameraPrecision {
  Eigen::Matrix3d cov_C = Eigen::Matrix3d::Zero();               // m^2, world
  Eigen::Matrix3d cov_rotation = Eigen::Matrix3d::Zero();        // rad^2, angle-axis vector
  Eigen::Vector3d sigma_C = Eigen::Vector3d::Zero();             // m
  Eigen::Vector3d sigma_rotation_deg = Eigen::Vector3d::Zero();  // deg
};

struct PointPrecision {
  int point = -1;                                 // index into Block::points
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();  // m^2, world
  Eigen::Vector3d sigma = Eigen::Vector3d::Zero();
  Ellipsoid ellipsoid;
};

struct PrecisionOptions {
  bool cameras = true;          // camera centre and rotation blocks
  bool check_points = true;     // CP covariance propagated from the cameras
  bool scale_by_sigma0 = true;  // a-posteriori (sigma0^2 * Q) instead of a-priori (Q)
};

struct Precision {
  bool available = false;
  std::string message;                                  // why not, or which datum was used
  double sigma0 = 1.0;                                  // variance factor used
  std::vector<std::optional<CameraPrecision>> cameras;  // per Block camera (nullopt: not in BA)
  std::vector<PointPrecision> check_points;
  // Covariance of the mean of the check points' errors (m^2): (1/n^2) sum_ij Cov(X_i, X_j).
  // The points share cameras, so their errors share the cameras' (datum) error and the mean
  // does not shrink as 1/sqrt(n); this is what a mean error must be judged against. nullopt
  // with fewer than two check points or more than kMaxMeanBlocks parameter blocks behind them.
  std::optional<Eigen::Matrix3d> cov_check_point_mean;
  std::optional<Eigen::Vector3d> sigma_lever_arm_m, sigma_boresight_deg;
  std::vector<Eigen::Vector3d> sigma_gps_bias_m;  // per estimated bias
};

// Covariance at the current state of an adjusted block, through the reduced camera system
// (schur_covariance.h; checked against ceres::Covariance in test_schur_covariance). A
// rank-deficient problem (no datum) returns available = false with the reason.
Precision ComputePrecision(const Block& block, const AdjustOptions& options,
                           const PrecisionOptions& precision_options, double sigma0,
                           Progress& progress);

}  // namespace aerotri::adjust
