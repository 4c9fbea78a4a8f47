aerotri_core_module(sfm
  SOURCES tracks.cc triangulation.cc point_suggestion.cc
  DEPENDS aerotri_camera aerotri_util Ceres::ceres Eigen3::Eigen)
