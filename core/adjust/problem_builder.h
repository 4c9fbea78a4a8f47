#pragma once
// Internal to core/adjust: turns a Block + AdjustOptions into a ceres::Problem whose parameter
// blocks are the Block's own storage. Used by Adjust and ComputePrecision so both see exactly
// the same problem.

#include <ceres/cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/problem.h>

#include <map>
#include <memory>
#include <vector>

#include "core/adjust/block.h"
#include "core/adjust/bundle_adjuster.h"

namespace aerotri::adjust::internal {

class ProblemBuilder {
 public:
  // The block must outlive the builder; its storage is modified by solving the problem (the
  // parameter blocks are the block's own values).
  ProblemBuilder(Block& block, const AdjustOptions& options);

  ceres::Problem& problem() { return *problem_; }
  bool camera_in_problem(int c) const { return camera_used_[c]; }
  bool point_in_problem(int p) const { return point_used_[p]; }
  int num_cameras() const { return num_cameras_; }
  int num_points() const { return num_points_; }
  int num_observations() const { return num_observations_; }
  // The bias block a camera's GPS observation uses (honours GpsBiasMode::kBlock).
  double* bias_block(int flight);
  bool lever_arm_used() const { return lever_arm_used_; }
  bool boresight_used() const { return boresight_used_; }
  std::vector<double*> estimated_bias_blocks() const;

  // Free parameters (tangent size of the non-constant blocks).
  int NumFreeParameters() const;

  // The DEM offsets of the scene term (AdjustOptions::scene_cell_m), one per cell with points;
  // their storage is the builder's.
  const std::vector<double>& scene_offsets() const { return scene_offsets_; }
  const std::vector<std::pair<int64_t, int64_t>>& scene_cells() const { return scene_cells_; }

 private:
  void AddReprojection(const AdjustOptions& options);
  // The reprojection residuals of a point's active observations; returns how many.
  int AddImageObservations(const std::vector<int>& observations, Point& pt,
                           const LossOptions& loss);
  void AddNavigation(const AdjustOptions& options);
  void AddGroups(const AdjustOptions& options);
  void AddScene(const AdjustOptions& options);
  void AddControl(const AdjustOptions& options);
  void SetVariability(const AdjustOptions& options);

  // problem_->AddResidualBlock with the cost owned by the builder and one shared loss object per
  // term (losses are stateless). Ceres's own ownership keeps a reference count per cost and per
  // loss in a std::map: 137k insertions and a tree walk on destruction, 0.2 s per solve on the
  // demo.
  template <typename... Blocks>
  void Add(ceres::CostFunction* cost, const LossOptions& loss, Blocks*... blocks) {
    costs_.emplace_back(cost);
    problem_->AddResidualBlock(cost, Loss(loss), blocks...);
  }
  ceres::LossFunction* Loss(const LossOptions& loss);

  Block& block_;
  // Declared before problem_, which refers to them and is destroyed first.
  std::vector<std::unique_ptr<ceres::CostFunction>> costs_;
  std::map<const LossOptions*, std::unique_ptr<ceres::LossFunction>> losses_;  // per term
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<char> camera_used_, point_used_, sensor_used_;
  int num_cameras_ = 0, num_points_ = 0, num_observations_ = 0;
  bool lever_arm_used_ = false, boresight_used_ = false;
  std::vector<char> bias_used_, drift_used_;
  Eigen::Vector3d zero_drift_ = Eigen::Vector3d::Zero();  // cameras without a strip
  GpsBiasMode bias_mode_ = GpsBiasMode::kNone;
  std::vector<double> scene_offsets_;  // sized once in AddScene: Ceres keeps pointers into it
  std::vector<std::pair<int64_t, int64_t>> scene_cells_;  // SceneOffsets keys, same order
};

}  // namespace aerotri::adjust::internal
