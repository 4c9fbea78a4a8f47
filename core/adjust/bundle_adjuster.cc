#include "core/adjust/bundle_adjuster.h"

#include <ceres/iteration_callback.h>
#include <ceres/solver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/adjust/problem_builder.h"
#include "core/sfm/triangulation.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::adjust {
namespace {

// Progress + cancel for the Ceres iterations (STYLE D.18), and the stopping rule on the
// cameras (AdjustOptions::step_tolerance_px).
class ProgressCallback : public ceres::IterationCallback {
 public:
  // Per camera: f (px) and f / depth (px/m), which turn a rotation step (rad) and a centre
  // step (m) into an image displacement; 0 for a camera the problem does not move.
  struct CameraScale {
    double f_px = 0, f_over_depth = 0;
  };
  // cameras: the block's cameras, which Ceres updates after every iteration
  // (update_state_every_iteration).
  ProgressCallback(Progress& progress, int max_iterations, const std::vector<Camera>& cameras,
                   std::vector<CameraScale> scale, double step_tolerance_px)
      : progress_(progress),
        max_iterations_(std::max(1, max_iterations)),
        cameras_(cameras),
        scale_(std::move(scale)),
        tolerance_px_(step_tolerance_px) {
    Remember();
  }
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    progress_.Report(
        std::min(1.0, double(s.iteration) / max_iterations_),
        "adjustment iteration " + std::to_string(s.iteration) + ", cost " + std::to_string(s.cost));
    if (progress_.IsCancelled()) {
      cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    // A rejected step leaves the cameras where they were: no evidence of convergence.
    if (s.iteration == 0 || !s.step_is_successful) return ceres::SOLVER_CONTINUE;
    last_step_px_ = 0;
    for (size_t c = 0; c < cameras_.size(); ++c)
      last_step_px_ = std::max(last_step_px_,
                               scale_[c].f_px * (cameras_[c].angle_axis - angle_axis_[c]).norm() +
                                   scale_[c].f_over_depth * (cameras_[c].C - C_[c]).norm());
    Remember();
    if (tolerance_px_ > 0 && last_step_px_ < tolerance_px_) {
      settled_ = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool cancelled() const { return cancelled_; }
  bool settled() const { return settled_; }
  double last_step_px() const { return last_step_px_; }

 private:
  void Remember() {
    C_.resize(cameras_.size());
    angle_axis_.resize(cameras_.size());
    for (size_t c = 0; c < cameras_.size(); ++c) {
      C_[c] = cameras_[c].C;
      angle_axis_[c] = cameras_[c].angle_axis;
    }
  }

  Progress& progress_;
  int max_iterations_;
  const std::vector<Camera>& cameras_;
  std::vector<CameraScale> scale_;
  double tolerance_px_;
  std::vector<Eigen::Vector3d> C_, angle_axis_;  // the cameras after the last accepted step
  bool cancelled_ = false, settled_ = false;
  double last_step_px_ = 0;
};

// The callback's CameraScale of every camera of the problem; depth is the median distance to
// the camera's active points.
std::vector<ProgressCallback::CameraScale> CameraScales(const Block& block,
                                                        const internal::ProblemBuilder& builder) {
  std::vector<std::vector<double>> depths(block.cameras.size());
  for (const Observation& ob : block.observations) {
    if (!ob.active || !block.points[ob.point].active) continue;
    depths[ob.camera].push_back((block.points[ob.point].X - block.cameras[ob.camera].C).norm());
  }
  std::vector<ProgressCallback::CameraScale> out(block.cameras.size());
  for (size_t c = 0; c < block.cameras.size(); ++c) {
    auto& d = depths[c];
    if (!builder.camera_in_problem(int(c)) || d.empty()) continue;
    std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
    const double f = block.sensors[block.cameras[c].sensor].params[kF];
    out[c] = {f, d[d.size() / 2] > 0 ? f / d[d.size() / 2] : 0.0};
  }
  return out;
}

std::string Fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

void AppendChecks(std::vector<std::string>& out, const std::string& prefix,
                  const std::vector<std::string>& in) {
  for (const auto& s : in) out.push_back(prefix + s);
}

}  // namespace

std::vector<std::string> AdjustOptions::Check() const {
  std::vector<std::string> p;
  const std::pair<const char*, const TermOptions*> terms[] = {{"reprojection", &reprojection},
                                                              {"gps", &gps},
                                                              {"ins", &ins},
                                                              {"mounting_priors", &mounting_priors},
                                                              {"camera_groups", &camera_groups},
                                                              {"scene", &scene},
                                                              {"gcp", &gcp}};
  for (const auto& [name, t] : terms) AppendChecks(p, std::string(name) + ": ", t->loss.Check());
  if (!(group_sigma_m > 0)) p.push_back("group_sigma_m must be positive");
  if (!(group_sigma_deg > 0)) p.push_back("group_sigma_deg must be positive");
  if (!(scene_sigma_m > 0)) p.push_back("scene_sigma_m must be positive");
  if (!(scene_cell_m >= 0)) p.push_back("scene_cell_m must be >= 0 (0 = no DEM offsets)");
  if (!(scene_cell_sigma_m > 0)) p.push_back("scene_cell_sigma_m must be positive");
  if (scene.enabled && !scene_surface) p.push_back("scene term enabled without a scene surface");
  if (max_iterations < 1 || max_iterations > 100000)
    p.push_back("max_iterations must be in [1, 100000] (got " + std::to_string(max_iterations) +
                ")");
  if (!(function_tolerance > 0 && function_tolerance < 1))
    p.push_back("function_tolerance must be in (0, 1)");
  if (!(step_tolerance_px >= 0 && step_tolerance_px < 1))
    p.push_back("step_tolerance_px must be in [0, 1) (0 = off)");
  if (!(parameter_tolerance > 0 && parameter_tolerance < 1))
    p.push_back("parameter_tolerance must be in (0, 1)");
  if (!(gradient_tolerance > 0 && gradient_tolerance < 1))
    p.push_back("gradient_tolerance must be in (0, 1)");
  // Each thread costs memory; beyond a few hundred nothing runs faster (a warning above the
  // hardware's threads is the caller's, core/pipeline/checks.h).
  if (num_threads < 1 || num_threads > 256)
    p.push_back("num_threads must be in [1, 256] (got " + std::to_string(num_threads) + ")");
  if (iterative_min_cameras < 1) p.push_back("iterative_min_cameras must be >= 1");
  if (!(lever_arm_sigma_m.minCoeff() >= 0) || !(boresight_sigma_deg.minCoeff() >= 0) ||
      !(gps_bias_sigma_m.minCoeff() >= 0) || !(gps_drift_sigma_m_s.minCoeff() >= 0))
    p.push_back("mounting prior sigmas must be >= 0 (0 = no prior)");
  return p;
}

std::vector<std::string> OutlierOptions::Check() const {
  std::vector<std::string> p;
  if (rounds < 0 || rounds > 100)
    p.push_back("outlier rounds must be in [0, 100] (got " + std::to_string(rounds) + ")");
  if (!(max_reprojection_px > 0)) p.push_back("max_reprojection_px must be positive");
  if (!(max_scene_distance_m >= 0)) p.push_back("max_scene_distance_m must be >= 0");
  if (min_observations < 2 || min_observations > 10000)
    p.push_back("min_observations must be in [2, 10000] (got " + std::to_string(min_observations) +
                ")");
  if (!(removal_function_tolerance > 0 && removal_function_tolerance < 1))
    p.push_back("removal_function_tolerance must be in (0, 1)");
  if (!(removal_step_tolerance_px >= 0 && removal_step_tolerance_px < 1))
    p.push_back("removal_step_tolerance_px must be in [0, 1) (0 = off)");
  return p;
}

AdjustSummary Adjust(Block& block, const AdjustOptions& options, Progress& progress) {
  if (auto problems = options.Check(); !problems.empty())
    throw InputError(Location{"", 0, "adjustment options"}, problems.front());
  const auto t0 = std::chrono::steady_clock::now();
  const Block backup = block;
  internal::ProblemBuilder builder(block, options);
  ceres::Problem& problem = builder.problem();

  AdjustSummary out;
  out.function_tolerance = options.function_tolerance;
  out.step_tolerance_px = options.step_tolerance_px;
  out.cameras = builder.num_cameras();
  out.points = builder.num_points();
  out.observations = builder.num_observations();
  if (problem.NumResidualBlocks() == 0) {
    out.termination = "nothing to adjust";
    return out;
  }

  ceres::Solver::Options so;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.function_tolerance;
  so.parameter_tolerance = options.parameter_tolerance;
  so.gradient_tolerance = options.gradient_tolerance;
  // One thread: Ceres sums the cost, the gradient and the reduced camera system over its
  // threads in scheduling order (per-thread partial sums of dynamically assigned work, cells
  // updated under a lock), so with more threads two runs on the same input differ in the last
  // bits, and after tens of iterations in the reported numbers. options.num_threads is used
  // where the parallel result does not depend on the order (the covariance, precision.cc).
  so.num_threads = 1;
  so.minimizer_progress_to_stdout = false;
  // Levenberg-Marquardt damping at the start of a solve: Ceres' default radius 1e4 damps the
  // normal equations by 1e-4 diag(J^T J), and the radius grows at most 3x per step. Every solve
  // here starts near its minimum (GPS/INS poses and triangulated points, then the previous
  // round's result), where that damping only slows the weakly determined directions (datum,
  // mounting, GPS bias): on the demo the first round took 4 iterations and the first
  // variance-component solve 6, the last four creeping by 1e-7 of the cost each. From 1e6 they
  // take 2 and 3, the results agree with 1e8's to 1e-7 m and with 1e4's within 2.2e-5 m (CPs)
  // and 1e-4 m (cameras). A step that fails still shrinks the radius as before.
  so.initial_trust_region_radius = 1e6;
  so.logging_type = ceres::SILENT;

  SolverChoice solver = options.solver;
  if (solver == SolverChoice::kAuto)
    solver = out.cameras < 60                              ? SolverChoice::kDenseSchur
             : out.cameras < options.iterative_min_cameras ? SolverChoice::kSparseSchur
                                                           : SolverChoice::kIterativeSchur;
  switch (solver) {
    case SolverChoice::kDenseSchur:
      so.linear_solver_type = ceres::DENSE_SCHUR;
      out.solver = "dense Schur";
      break;
    case SolverChoice::kIterativeSchur:
      so.linear_solver_type = ceres::ITERATIVE_SCHUR;
      so.preconditioner_type = ceres::SCHUR_JACOBI;
      out.solver = "iterative Schur (Schur-Jacobi)";
      break;
    default:
      so.linear_solver_type = ceres::SPARSE_SCHUR;
      so.sparse_linear_algebra_library_type = ceres::SUITE_SPARSE;
      out.solver = "sparse Schur (SuiteSparse)";
      break;
  }
  // Schur ordering: points first (eliminated), everything else in the reduced system.
  //
  // Ceres orders the blocks inside one group by their address, and the order of the blocks is
  // the order of the sums in the elimination and the reduced system. Addresses inside one
  // vector follow the index, but the relative position of separate allocations (cameras,
  // sensors, biases, ...) depends on the allocation history of the whole run, i.e. on thread
  // timing in the earlier stages: bit-different results from identical input. So every group
  // holds blocks of one contiguous array only: points, cameras, sensors, mounting, GPS biases,
  // drifts, DEM offsets, GCPs; anything else gets a group of its own, in the problem's order.
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  std::vector<double*> blocks;
  problem.GetParameterBlocks(&blocks);
  auto within = [](const double* b, const auto* first, size_t n) {
    const std::less<const void*> less;
    return !less(b, first) && less(b, first + n);
  };
  const auto& offsets = builder.scene_offsets();
  int next_group = 8;
  bool any_point = false;
  // A point with a residual of its own (a GCP's coordinate prior, 3 rows) stays in the reduced
  // system: then every row that holds an eliminated point is a 2-row reprojection, and Ceres
  // picks its specialised <2, 3, 3> Schur eliminator (fixed intrinsics) or <2, 3, d> instead of
  // the dynamic one (the demo's linear solver 0.115 -> 0.08 s per iteration). A block has a few
  // dozen GCPs, so the reduced system barely grows.
  const auto is_gcp = [&](const double* b) {
    const auto offset =
        reinterpret_cast<const char*>(b) - reinterpret_cast<const char*>(block.points.data());
    return block.points[size_t(offset) / sizeof(Point)].kind == PointKind::kGcp;
  };
  auto points = std::make_shared<ceres::ParameterBlockOrdering>();  // the inner iterations'
  for (double* b : blocks) {
    int group = -1;
    if (within(b, block.points.data(), block.points.size()) &&
        !problem.IsParameterBlockConstant(b)) {
      group = is_gcp(b) ? 7 : 0;
      any_point |= group == 0;
      if (group == 0) points->AddElementToGroup(b, 0);
    } else if (within(b, block.cameras.data(), block.cameras.size())) {
      group = 1;
    } else if (within(b, block.sensors.data(), block.sensors.size())) {
      group = 2;
    } else if (within(b, &block.mounting, 1)) {
      group = 3;
    } else if (within(b, block.gps_bias.data(), block.gps_bias.size())) {
      group = 4;
    } else if (within(b, block.gps_drift.data(), block.gps_drift.size())) {
      group = 5;
    } else if (within(b, offsets.data(), offsets.size())) {
      group = 6;
    } else {
      group = next_group++;
    }
    ordering->AddElementToGroup(b, group);
  }
  if (any_point) {
    so.linear_solver_ordering = ordering;
    // Inner iterations: after every step each tie point is re-optimised alone for the new
    // cameras (coordinate descent on the independent points, Ceres' variable projection).
    // Without them the robust loss makes Ceres reweight like IRLS, which converges linearly:
    // on the demo the outlier-laden points crept on for ~60 iterations per solve after the
    // cameras had settled (cost -1e-8 per iteration), 150 iterations in all; with them the
    // solves take 4, 1, 3, 7 and 4 iterations and reach a lower cost, and the cameras agree
    // with the crept results to 1.3e-5 m.
    so.use_inner_iterations = true;
    so.inner_iteration_ordering = points;
    // Ceres stops the inner iterations of a solve once a sweep lowers the cost by less than
    // this fraction (its default 1e-3). One sweep costs ~0.18 s on the demo (4.4 us per point,
    // a small Ceres minimizer each); at 1e-2 the first variance-component solve makes one sweep
    // fewer (0.38 -> 0.19 s) in the same iterations, with CPs within 2e-6 m and cameras within
    // 1e-4 m of 1e-3's.
    so.inner_iteration_tolerance = 1e-2;
  }
  if (!any_point) {
    so.linear_solver_type = ceres::DENSE_QR;
    out.solver = "dense QR";
  }

  ProgressCallback callback(progress, options.max_iterations, block.cameras,
                            CameraScales(block, builder), options.step_tolerance_px);
  so.update_state_every_iteration = true;  // the callback measures the cameras' steps
  so.callbacks.push_back(&callback);
  std::string why;
  if (!so.IsValid(&why)) throw InternalError("adjust: invalid Ceres options: " + why);

  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  if (callback.cancelled()) {
    block = backup;
    throw Cancelled();
  }
  out.usable = summary.IsSolutionUsable();
  out.termination = callback.settled()
                        ? "cameras settled: largest image step " + Fixed(callback.last_step_px()) +
                              " px < " + Fixed(options.step_tolerance_px) + " px"
                        : summary.message;
  out.iterations = int(summary.iterations.size()) - 1;
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.residuals = problem.NumResiduals();
  out.parameters = builder.NumFreeParameters();

  // Variance factor from the plain (non-robust) whitened residuals.
  ceres::Problem::EvaluateOptions eo;
  eo.apply_loss_function = false;
  eo.num_threads = 1;  // the cost is a sum: one thread for a fixed order (see above)
  double cost = 0;
  problem.Evaluate(eo, &cost, nullptr, nullptr, nullptr);
  const int redundancy = out.residuals - out.parameters;
  out.sigma0 = redundancy > 0 ? std::sqrt(2.0 * cost / redundancy) : 0.0;
  if (!builder.scene_offsets().empty()) {
    out.scene_offsets.cell_m = options.scene_cell_m;
    for (size_t i = 0; i < builder.scene_offsets().size(); ++i)
      out.scene_offsets.offset_m[builder.scene_cells()[i]] = builder.scene_offsets()[i];
  }
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!out.usable) LogWarning("adjustment: " + out.termination);
  return out;
}

int TriangulateCheckPoints(Block& block) {
  const auto by_point = block.ObservationsByPoint();
  std::vector<Intrinsics> intrinsics;
  for (const Sensor& s : block.sensors) intrinsics.push_back(s.Current());
  std::vector<Pose> poses;
  for (const Camera& c : block.cameras) poses.push_back(c.pose());
  sfm::TriangulationOptions opt;
  opt.min_angle_deg = 0.5;
  int n = 0;
  for (size_t p = 0; p < block.points.size(); ++p) {
    Point& pt = block.points[p];
    if (pt.kind != PointKind::kCheck) continue;
    std::vector<sfm::ViewObservation> views;
    for (int o : by_point[p]) {
      const Observation& ob = block.observations[o];
      if (!ob.active) continue;
      views.push_back({&intrinsics[block.cameras[ob.camera].sensor], &poses[ob.camera], ob.pixel});
    }
    const auto r = sfm::TriangulatePoint(views, opt);
    pt.active = r.ok();
    if (r.ok()) {
      pt.X = r.X;
      ++n;
    } else if (!views.empty()) {
      LogWarning("check point '" + pt.id + "' not triangulated: " + sfm::ToString(r.status));
    }
  }
  return n;
}

std::pair<int64_t, int64_t> SceneOffsets::Cell(const Eigen::Vector3d& X) const {
  return {int64_t(std::floor(X.x() / cell_m)), int64_t(std::floor(X.y() / cell_m))};
}

double SceneOffsets::At(const Eigen::Vector3d& X) const {
  if (!(cell_m > 0)) return 0.0;
  const auto it = offset_m.find(Cell(X));
  return it == offset_m.end() ? 0.0 : it->second;
}

namespace {
std::string Metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}
}  // namespace

OutlierLoopResult AdjustWithOutlierRemoval(Block& block, const AdjustOptions& options,
                                           const OutlierOptions& outliers, Progress& progress,
                                           FinalAdjustment final) {
  if (auto problems = outliers.Check(); !problems.empty())
    throw InputError(Location{"", 0, "outlier options"}, problems.front());
  if (outliers.max_scene_distance_m > 0 && !options.scene_surface)
    throw InputError(Location{"", 0, "outlier options"},
                     "max_scene_distance_m (tau_m) needs a scene surface to measure distances to");
  OutlierLoopResult result;
  const int total = outliers.rounds + 1;
  const Block backup = block;
  AdjustOptions removal_options = options;
  removal_options.function_tolerance =
      std::max(options.function_tolerance, outliers.removal_function_tolerance);
  removal_options.step_tolerance_px =
      std::max(options.step_tolerance_px, outliers.removal_step_tolerance_px);
  bool final_round = total == 1;
  try {
    for (int round = 1;; ++round) {
      final_round |= round == total;
      // Progress: removal rounds share the first 60 %, the final adjustment the rest (it starts
      // near the solution but converges further).
      const double begin = final_round ? 0.6 : 0.6 * (round - 1) / (total - 1);
      const double end = final_round ? 1.0 : 0.6 * round / (total - 1);
      auto sub = progress.Sub(begin, end, "round " + std::to_string(round) + ": ");
      OutlierRound r;
      r.round = round;
      r.adjust = Adjust(block, final_round ? options : removal_options, *sub);
      result.final = r.adjust;
      // Residuals after this round.
      const auto by_point = block.ObservationsByPoint();
      double sum2 = 0;
      int n = 0;
      for (size_t p = 0; p < block.points.size(); ++p) {
        Point& pt = block.points[p];
        if (pt.kind != PointKind::kTie || !pt.active) continue;
        bool bad_px = false;
        int active = 0;
        for (int o : by_point[p]) {
          const Observation& ob = block.observations[o];
          if (!ob.active) continue;
          ++active;
          const auto res = ReprojectionResidual(block, ob);
          if (!res) {
            bad_px = true;
            continue;
          }
          sum2 += res->squaredNorm();
          ++n;
          bad_px |= res->norm() > outliers.max_reprojection_px;
        }
        bool bad_scene = false;
        if (outliers.max_scene_distance_m > 0 && options.scene_surface)
          bad_scene = std::abs(options.scene_surface->SignedDistance(pt.X, nullptr) -
                               r.adjust.scene_offsets.At(pt.X)) > outliers.max_scene_distance_m;
        if (final_round) continue;  // the last round only measures
        if (bad_px || active < outliers.min_observations) {
          pt.active = false;
          ++r.removed_reprojection;
        } else if (bad_scene) {
          pt.active = false;
          ++r.removed_scene;
        }
      }
      r.rms_px = n ? std::sqrt(sum2 / n) : 0.0;
      result.removed_total += r.removed_reprojection + r.removed_scene;
      result.rounds.push_back(r);
      LogInfo("adjustment round " + std::to_string(round) + ": rms " + std::to_string(r.rms_px) +
              " px, removed " + std::to_string(r.removed_reprojection) + " (reprojection) + " +
              std::to_string(r.removed_scene) + " (scene)");
      if (const auto& cells = r.adjust.scene_offsets.offset_m; !cells.empty()) {
        double sum = 0, lo = cells.begin()->second, hi = lo;
        for (const auto& [key, v] : cells) {
          sum += v;
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
        LogInfo("adjustment round " + std::to_string(round) + ": DEM offset over " +
                std::to_string(cells.size()) + " cells: mean " + Metres(sum / cells.size()) +
                " m (" + Metres(lo) + " .. " + Metres(hi) + " m)");
      }
      if (final_round) break;
      // Nothing removed: the remaining removal rounds would not change the set either.
      if (r.removed_reprojection + r.removed_scene == 0) {
        if (final == FinalAdjustment::kAfterRemoval) break;
        final_round = true;
      }
    }
  } catch (const Cancelled&) {
    block = backup;
    throw;
  }
  return result;
}

}  // namespace aerotri::adjust
