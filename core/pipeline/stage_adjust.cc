// The adjustment stage and the ground-truth comparison.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/adjust/memory.h"
#include "core/pipeline/stages.h"
#include "core/util/error.h"
#include "core/util/log.h"

namespace aerotri::pipeline {

AdjustmentSummary run_adjustment(const Project& project, Workspace& workspace,
                                 const AdjustmentStageOptions& options, PipelineState& state,
                                 Progress& progress) {
  (void)project;
  (void)workspace;
  // The scene term uses the run's scene approximation unless the caller gave a surface; attach
  // it before validating, or the check reports a missing surface the run is about to supply.
  // The outlier loop's distance test (tau_m) uses the surface too, with or without the term.
  AdjustmentStageOptions checked = options;
  if (!checked.adjust.scene_surface) checked.adjust.scene_surface = state.scene.get();
  if (auto p = checked.Check(); !p.empty())
    throw InputError(Location{"", 0, "adjustment options"}, p.front());
  const auto t0 = std::chrono::steady_clock::now();
  AdjustmentSummary out;
  adjust::AdjustOptions ao = checked.adjust;
  adjust::OutlierOptions oo = checked.outliers;

  // The adjustment runs on this machine alone (rank 0 of a distributed run too): refuse a block
  // that cannot fit before building it.
  {
    int64_t observations = 0, points = 0;
    for (const auto& o : state.block.observations) observations += o.active;
    for (const auto& p : state.block.points) points += p.active;
    const int64_t systematic = 6 + 10 * int64_t(state.block.sensors.size()) +
                               3 * int64_t(state.block.gps_bias.size()) +
                               3 * int64_t(state.block.gps_drift.size());
    const adjust::MemoryEstimate m =
        adjust::EstimateAdjustmentMemory(observations, points, int64_t(state.block.cameras.size()),
                                         systematic, ao.solver, options.compute_precision);
    const auto available = adjust::AvailableMemoryBytes();
    LogInfo("adjustment: estimated memory " + adjust::FormatBytes(m.total()) + " (solver " +
            adjust::FormatBytes(m.solver_bytes) + ", precision " +
            adjust::FormatBytes(m.precision_bytes) + ")" +
            (available ? ", available " + adjust::FormatBytes(*available) : ""));
    if (available)
      if (const std::string why = adjust::MemoryRefusal(m, *available); !why.empty())
        throw InputError(Location{"", 0, "adjustment"}, why);
  }
  // Work on a copy: a cancelled adjustment leaves the state as it was.
  adjust::Block block = state.block;
  auto sub = progress.Sub(0.0, 0.75, "");
  // The variance components below re-adjust (or converge) the loop's final adjustment.
  out.loop =
      adjust::AdjustWithOutlierRemoval(block, ao, oo, *sub, adjust::FinalAdjustment::kAfterRemoval);
  auto vsub = progress.Sub(0.75, 0.85, "variance components ");
  out.variance =
      adjust::EstimateTieVariance(block, ao, checked.variance_components, &out.loop.final, *vsub);
  progress.ThrowIfCancelled();
  adjust::TriangulateCheckPoints(block);
  if (options.compute_precision) {
    auto psub = progress.Sub(0.85, 0.98, "precision ");
    out.precision =
        adjust::ComputePrecision(block, ao, options.precision, out.loop.final.sigma0, *psub);
  }
  out.reprojection = EvaluateReprojection(block);
  out.check_points = EvaluateControl(block, adjust::PointKind::kCheck,
                                     out.precision.available ? &out.precision : nullptr);
  out.gcps = EvaluateControl(block, adjust::PointKind::kGcp, nullptr);
  for (const auto& p : block.points) out.points += p.active && p.kind == adjust::PointKind::kTie;
  out.observations = int(out.reprojection.count);
  state.block = std::move(block);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json rec = {{"iterations", out.loop.final.iterations},
                        {"sigma0", out.loop.final.sigma0},
                        {"outliers_removed", out.loop.removed_total},
                        {"reprojection_rms_px", out.reprojection.rms},
                        {"check_points", out.check_points.count},
                        {"precision", out.precision.message},
                        {"time_s", out.time_s}};
  state.stage_log.emplace_back("adjustment", rec.dump());
  progress.Report(1.0, "done");
  return out;
}

GroundTruthEvaluation EvaluateAgainstTruth(const Project& project, const PipelineState& state) {
  (void)project;
  GroundTruthEvaluation g;
  if (!state.truth) return g;
  const Truth& t = *state.truth;
  double c2 = 0, r2 = 0, p2 = 0;
  for (size_t c = 0; c < state.block.cameras.size(); ++c) {
    if (!state.has_pose[c]) continue;
    const adjust::Camera& cam = state.block.cameras[c];
    const TruthCamera* tc = t.FindCamera(cam.name);
    if (!tc) continue;
    c2 += (cam.C - tc->pose.C).squaredNorm();
    const double a =
        RotationVectorDeg(cam.pose().R_cam_from_world.transpose() * tc->pose.R_cam_from_world)
            .norm();
    r2 += a * a;
    ++g.cameras;
  }
  // Control points: CPs as triangulated, GCPs re-intersected (as in the evaluation).
  const ControlEvaluation cps = EvaluateControl(state.block, adjust::PointKind::kCheck, nullptr);
  const ControlEvaluation gcps = EvaluateControl(state.block, adjust::PointKind::kGcp, nullptr);
  for (const ControlEvaluation* e : {&cps, &gcps})
    for (const PointError& pe : e->points) {
      const TruthPoint* tp = t.FindPoint(pe.id);
      const adjust::Point* bp = nullptr;
      for (const auto& p : state.block.points)
        if (p.id == pe.id) bp = &p;
      if (!tp || !bp) continue;
      // pe.error is relative to the surveyed coordinate; against the truth point instead.
      const Eigen::Vector3d estimated = bp->known + pe.error;
      p2 += (estimated - tp->X).squaredNorm();
      ++g.points;
    }
  if (g.cameras) {
    g.camera_position_rmse_m = std::sqrt(c2 / double(g.cameras));
    g.camera_rotation_rmse_deg = std::sqrt(r2 / double(g.cameras));
  }
  if (g.points) g.point_rmse_m = std::sqrt(p2 / double(g.points));
  return g;
}

}  // namespace aerotri::pipeline
