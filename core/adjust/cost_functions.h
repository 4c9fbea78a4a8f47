#pragma once
// Cost functions of the bundle adjustment (internal to core/adjust; includes Ceres).
// All residuals are whitened: divided by their stated sigma. Frames as in core/adjust/block.h.
// The templated formulas mirror core/camera/mounting.h and core/camera/intrinsics.h exactly;
// tests compare them against those double implementations.

#include <ceres/cost_function.h>

#include <Eigen/Core>

#include "core/adjust/scene.h"

namespace aerotri::adjust {

// Reprojection: blocks [intrinsics(8), C(3), angle_axis(3), X(3)], residual 2.
// A point behind the camera yields a zero residual (STYLE E.21).
ceres::CostFunction* CreateReprojectionCost(const Eigen::Vector2d& pixel, double sigma_px,
                                            double skew);

// GPS antenna: blocks [C(3), angle_axis(3), lever_arm_gps_ins(3), boresight_deg(3),
// gps_bias(3), gps_drift(3)], residual 3.
ceres::CostFunction* CreateGpsCost(const Eigen::Vector3d& antenna, const Eigen::Vector3d& sigma,
                                   const Eigen::Vector3d& lever_arm_ins_cam,
                                   const Eigen::Matrix3d& R_cam_from_ins_nominal, double dt);

// INS attitude: blocks [angle_axis(3), boresight_deg(3)], residual 3 (rotation vector of
// R_meas^T R_pred in the INS body frame, divided by sigma in radians).
ceres::CostFunction* CreateInsCost(const Eigen::Matrix3d& R_world_from_ins,
                                   const Eigen::Vector3d& sigma_deg,
                                   const Eigen::Matrix3d& R_cam_from_ins_nominal);

// Camera-group relative pose of the INS frames: blocks [C_i, aa_i, C_j, aa_j, boresight_deg],
// residual 6: rotation vector of (W_i^T W_j) R_ij_meas^T / sigma_rad and
// (W_j,meas^T (C_i - C_j) - t_meas) / sigma_m, with W = R_world_from_ins = R_cam_from_world^T
// R_cam_from_ins (boresight applied to the nominal mapping) and W_j,meas the measured INS frame
// of camera j (t_meas = W_j,meas^T (C_i,meas - C_j,meas): the relative position is the world
// difference of the measured centres, which share the GNSS/INS error; see cost_functions.cc).
ceres::CostFunction* CreateRelativePoseCost(const Eigen::Matrix3d& R_ij_measured,
                                            const Eigen::Vector3d& t_ij_measured,
                                            const Eigen::Matrix3d& R_world_from_ins_j_measured,
                                            const Eigen::Matrix3d& R_cam_from_ins_nominal,
                                            double sigma_m, double sigma_deg);

// Rotation prior: block [angle_axis(3)] of R_cam_from_world, residual 3: the rotation vector of
// R R_measured^T (camera frame) divided by sigma in radians. For a pose prior without a mounting
// model (the matchers' local adjustments); with an INS use CreateInsCost.
ceres::CostFunction* CreateRotationPrior(const Eigen::Matrix3d& R_cam_from_world_measured,
                                         const Eigen::Vector3d& sigma_deg);

// (x - prior) / sigma on a 3-vector block; analytic.
ceres::CostFunction* CreateDeviationPrior(const Eigen::Vector3d& prior,
                                          const Eigen::Vector3d& sigma);

// Scene distance: block [X(3)], residual distance / sigma_m. The surface must outlive the cost.
ceres::CostFunction* CreateSceneCost(const SceneSurface* surface, double sigma_m);

// Scene distance about an estimated vertical DEM offset: blocks [X(3), offset(1)], residual
// (distance - offset) / sigma_m (the offset is how far the surface lies below the point).
ceres::CostFunction* CreateSceneOffsetCost(const SceneSurface* surface, double sigma_m);

// offset / sigma_m on a 1-vector block (the prior of a DEM offset).
ceres::CostFunction* CreateScalarPrior(double sigma);

}  // namespace aerotri::adjust
