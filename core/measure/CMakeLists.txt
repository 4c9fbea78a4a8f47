# core/measure: target detection and least-squares matching of control points (issue 18).
aerotri_core_module(measure
  SOURCES patch.cc lsm.cc targets.cc target_model.cc transfer.cc
  DEPENDS aerotri_sfm aerotri_camera aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS aerotri::opencv)
