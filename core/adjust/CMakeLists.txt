# Ceres is public: losses.h derives from ceres::LossFunction.
aerotri_core_module(adjust
  SOURCES block.cc losses.cc cost_functions.cc problem_builder.cc bundle_adjuster.cc precision.cc
          schur_covariance.cc variance_components.cc memory.cc
  DEPENDS aerotri_sfm aerotri_camera aerotri_util Ceres::ceres Eigen3::Eigen)
