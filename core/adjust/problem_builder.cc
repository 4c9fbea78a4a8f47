#include "core/adjust/problem_builder.h"

#include <ceres/manifold.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "core/adjust/cost_functions.h"
#include "core/util/error.h"

namespace aerotri::adjust::internal {

ProblemBuilder::ProblemBuilder(Block& block, const AdjustOptions& options) : block_(block) {
  block_.Validate();
  ceres::Problem::Options po;
  po.enable_fast_removal = false;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;  // costs_ and losses_ own them
  po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_ = std::make_unique<ceres::Problem>(po);
  camera_used_.assign(block.cameras.size(), 0);
  point_used_.assign(block.points.size(), 0);
  sensor_used_.assign(block.sensors.size(), 0);
  bias_used_.assign(block.gps_bias.size(), 0);
  drift_used_.assign(block.gps_drift.size(), 0);
  bias_mode_ = options.gps_bias;
  if (options.gps_bias == GpsBiasMode::kBlock && block.gps_bias.empty())
    throw InternalError("adjust: GpsBiasMode::kBlock needs Block::gps_bias[0]");

  AddReprojection(options);
  AddControl(options);
  AddGroups(options);      // before the navigation: it may use the boresight, whose prior
  AddNavigation(options);  // AddNavigation adds for every user of the block
  AddScene(options);
  SetVariability(options);
}

ceres::LossFunction* ProblemBuilder::Loss(const LossOptions& loss) {
  auto it = losses_.find(&loss);
  if (it == losses_.end())
    it = losses_.emplace(&loss, std::unique_ptr<ceres::LossFunction>(MakeLoss(loss))).first;
  return it->second.get();
}

double* ProblemBuilder::bias_block(int flight) {
  const int i = bias_mode_ == GpsBiasMode::kBlock ? 0 : flight;
  return block_.gps_bias[i].data();
}

std::vector<double*> ProblemBuilder::estimated_bias_blocks() const {
  std::vector<double*> out;
  if (bias_mode_ == GpsBiasMode::kNone) return out;
  for (size_t i = 0; i < bias_used_.size(); ++i)
    if (bias_used_[i]) out.push_back(block_.gps_bias[i].data());
  return out;
}

void ProblemBuilder::AddReprojection(const AdjustOptions& options) {
  if (!options.reprojection.enabled) return;
  // Tie points need two active observations; GCPs are handled in AddControl, CPs never here.
  const auto by_point = block_.ObservationsByPoint();
  for (size_t p = 0; p < block_.points.size(); ++p) {
    Point& pt = block_.points[p];
    if (pt.kind != PointKind::kTie || !pt.active) continue;
    int active = 0;
    for (int o : by_point[p]) active += block_.observations[o].active;
    if (active < 2) continue;
    AddImageObservations(by_point[p], pt, options.reprojection.loss);
    point_used_[p] = 1;
    ++num_points_;
  }
}

int ProblemBuilder::AddImageObservations(const std::vector<int>& observations, Point& pt,
                                         const LossOptions& loss) {
  int added = 0;
  for (int o : observations) {
    const Observation& ob = block_.observations[o];
    if (!ob.active) continue;
    Camera& cam = block_.cameras[ob.camera];
    Sensor& s = block_.sensors[cam.sensor];
    Add(CreateReprojectionCost(ob.pixel, ob.sigma_px, s.intrinsics.skew), loss, s.params.data(),
        cam.C.data(), cam.angle_axis.data(), pt.X.data());
    camera_used_[ob.camera] = 1;
    sensor_used_[cam.sensor] = 1;
    ++num_observations_;
    ++added;
  }
  return added;
}

void ProblemBuilder::AddControl(const AdjustOptions& options) {
  if (!options.gcp.enabled) return;
  const auto by_point = block_.ObservationsByPoint();
  for (size_t p = 0; p < block_.points.size(); ++p) {
    Point& pt = block_.points[p];
    if (pt.kind != PointKind::kGcp || !pt.active) continue;
    if (AddImageObservations(by_point[p], pt, options.gcp.loss) == 0) continue;
    point_used_[p] = 1;
    ++num_points_;
    if (pt.sigma.maxCoeff() > 0) {
      // A zero sigma on one axis only would be a singular weight: floor it at 1 mm.
      const Eigen::Vector3d sigma = pt.sigma.cwiseMax(1e-3);
      Add(CreateDeviationPrior(pt.known, sigma), options.gcp.loss, pt.X.data());
    } else {
      pt.X = pt.known;
      problem_->SetParameterBlockConstant(pt.X.data());
    }
  }
}

void ProblemBuilder::AddNavigation(const AdjustOptions& options) {
  Mounting& m = block_.mounting;
  for (size_t c = 0; c < block_.cameras.size(); ++c) {
    Camera& cam = block_.cameras[c];
    if (!camera_used_[c]) continue;  // a camera without image observations has no pose to fix
    if (options.gps.enabled && cam.gps) {
      const GpsObservation& g = *cam.gps;
      double* drift = zero_drift_.data();
      double dt = 0;
      if (g.strip >= 0) {
        drift = block_.gps_drift[g.strip].data();
        dt = cam.time - block_.strip_t0[g.strip];
        drift_used_[g.strip] = 1;
      }
      double* bias = bias_block(g.flight);
      bias_used_[bias_mode_ == GpsBiasMode::kBlock ? 0 : g.flight] = 1;
      Add(CreateGpsCost(g.antenna, g.sigma, m.lever_arm_ins_cam, m.R_cam_from_ins_nominal, dt),
          options.gps.loss, cam.C.data(), cam.angle_axis.data(), m.lever_arm_gps_ins.data(),
          m.boresight_deg.data(), bias, drift);
      lever_arm_used_ = boresight_used_ = true;
    }
    if (options.ins.enabled && cam.ins) {
      Add(CreateInsCost(cam.ins->R_world_from_ins, cam.ins->sigma_deg, m.R_cam_from_ins_nominal),
          options.ins.loss, cam.angle_axis.data(), m.boresight_deg.data());
      boresight_used_ = true;
    }
  }
  if (!options.mounting_priors.enabled) return;
  auto prior = [&](double* x, const Eigen::Vector3d& value, const Eigen::Vector3d& sigma) {
    if (sigma.minCoeff() > 0)
      Add(CreateDeviationPrior(value, sigma), options.mounting_priors.loss, x);
  };
  if (options.estimate_lever_arm && lever_arm_used_)
    prior(m.lever_arm_gps_ins.data(), block_.mounting_prior.lever_arm_gps_ins,
          options.lever_arm_sigma_m);
  if (options.estimate_boresight && boresight_used_)
    prior(m.boresight_deg.data(), block_.mounting_prior.boresight_deg, options.boresight_sigma_deg);
  if (options.gps_bias != GpsBiasMode::kNone)
    for (size_t i = 0; i < bias_used_.size(); ++i)
      if (bias_used_[i])
        prior(block_.gps_bias[i].data(), block_.gps_bias_prior[i], options.gps_bias_sigma_m);
  if (options.estimate_gps_drift)
    for (size_t i = 0; i < drift_used_.size(); ++i)
      if (drift_used_[i])
        prior(block_.gps_drift[i].data(), Eigen::Vector3d::Zero(), options.gps_drift_sigma_m_s);
}

void ProblemBuilder::AddGroups(const AdjustOptions& options) {
  if (!options.camera_groups.enabled) return;
  // Star per group: each member against the group's first camera in the problem.
  std::map<int, int> first;
  for (size_t c = 0; c < block_.cameras.size(); ++c) {
    Camera& cam = block_.cameras[c];
    if (cam.group < 0 || !camera_used_[c] || !cam.measured) continue;
    auto [it, inserted] = first.emplace(cam.group, int(c));
    if (inserted) continue;
    Camera& ref = block_.cameras[it->second];
    // The measured poses came through the prior mounting: their INS frames are
    // W = R_cam_from_world^T R_cam_from_ins(prior).
    const Eigen::Matrix3d S = block_.mounting_prior.R_cam_from_ins();
    const Eigen::Matrix3d W_i = cam.measured->R_cam_from_world.transpose() * S;
    const Eigen::Matrix3d W_j = ref.measured->R_cam_from_world.transpose() * S;
    const Eigen::Matrix3d R_ij = W_i.transpose() * W_j;
    const Eigen::Vector3d t_ij = W_j.transpose() * (cam.measured->C - ref.measured->C);
    Mounting& m = block_.mounting;
    Add(CreateRelativePoseCost(R_ij, t_ij, W_j, m.R_cam_from_ins_nominal, options.group_sigma_m,
                               options.group_sigma_deg),
        options.camera_groups.loss, cam.C.data(), cam.angle_axis.data(), ref.C.data(),
        ref.angle_axis.data(), m.boresight_deg.data());
    boresight_used_ = true;
  }
}

void ProblemBuilder::AddScene(const AdjustOptions& options) {
  if (!options.scene.enabled) return;
  if (!options.scene_surface)
    throw InputError("adjust: the scene term is enabled but no scene surface was given");
  std::vector<int> points;
  for (size_t p = 0; p < block_.points.size(); ++p)
    if (point_used_[p] && block_.points[p].kind == PointKind::kTie) points.push_back(int(p));
  if (!(options.scene_cell_m > 0)) {
    for (int p : points)
      Add(CreateSceneCost(options.scene_surface, options.scene_sigma_m), options.scene.loss,
          block_.points[p].X.data());
    return;
  }
  // Cells on a grid anchored at the world origin, from the points' current plan positions
  // (fixed for this problem). Each offset starts at the median distance of its points, which
  // is its value before any point moves.
  SceneOffsets grid;
  grid.cell_m = options.scene_cell_m;
  std::map<std::pair<int64_t, int64_t>, std::vector<int>> cells;
  for (int p : points) cells[grid.Cell(block_.points[p].X)].push_back(p);
  scene_offsets_.assign(cells.size(), 0.0);
  size_t cell = 0;
  for (const auto& [key, members] : cells) {
    scene_cells_.push_back(key);
    std::vector<double> d;
    for (int p : members) {
      const double v = options.scene_surface->SignedDistance(block_.points[p].X, nullptr);
      if (std::isfinite(v)) d.push_back(v);
    }
    double& offset = scene_offsets_[cell++];
    if (!d.empty()) {
      std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
      offset = d[d.size() / 2];
    }
    static const LossOptions plain;  // squared: no loss object
    Add(CreateScalarPrior(options.scene_cell_sigma_m), plain, &offset);
    for (int p : members)
      Add(CreateSceneOffsetCost(options.scene_surface, options.scene_sigma_m), options.scene.loss,
          block_.points[p].X.data(), &offset);
  }
}

void ProblemBuilder::SetVariability(const AdjustOptions& options) {
  for (size_t c = 0; c < block_.cameras.size(); ++c) {
    if (!camera_used_[c]) continue;
    ++num_cameras_;
    if (block_.cameras[c].fixed) {
      problem_->SetParameterBlockConstant(block_.cameras[c].C.data());
      problem_->SetParameterBlockConstant(block_.cameras[c].angle_axis.data());
    }
  }
  for (size_t s = 0; s < block_.sensors.size(); ++s) {
    if (!sensor_used_[s]) continue;
    Sensor& sensor = block_.sensors[s];
    std::vector<int> fixed;
    for (int i = 0; i < kIntrinsicsParams; ++i)
      if (sensor.fixed[i]) fixed.push_back(i);
    if (int(fixed.size()) == kIntrinsicsParams)
      problem_->SetParameterBlockConstant(sensor.params.data());
    else if (!fixed.empty())
      problem_->SetManifold(sensor.params.data(),
                            new ceres::SubsetManifold(kIntrinsicsParams, fixed));
  }
  Mounting& m = block_.mounting;
  if (lever_arm_used_ && !options.estimate_lever_arm)
    problem_->SetParameterBlockConstant(m.lever_arm_gps_ins.data());
  if (boresight_used_ && !options.estimate_boresight)
    problem_->SetParameterBlockConstant(m.boresight_deg.data());
  for (size_t i = 0; i < bias_used_.size(); ++i)
    if (bias_used_[i] && options.gps_bias == GpsBiasMode::kNone)
      problem_->SetParameterBlockConstant(block_.gps_bias[i].data());
  for (size_t i = 0; i < drift_used_.size(); ++i)
    if (drift_used_[i] && !options.estimate_gps_drift)
      problem_->SetParameterBlockConstant(block_.gps_drift[i].data());
  if (double* z = zero_drift_.data(); problem_->HasParameterBlock(z))
    problem_->SetParameterBlockConstant(z);
}

int ProblemBuilder::NumFreeParameters() const {
  std::vector<double*> blocks;
  problem_->GetParameterBlocks(&blocks);
  int n = 0;
  for (double* b : blocks)
    if (!problem_->IsParameterBlockConstant(b)) n += problem_->ParameterBlockTangentSize(b);
  return n;
}

}  // namespace aerotri::adjust::internal
