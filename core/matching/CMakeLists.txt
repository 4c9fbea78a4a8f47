# core/matching: FLANN baseline, guided matchers (homography, DEM), verification.
# Ceres is confined to refine.cc (core/adjust's cost terms), OpenCV to verification.cc and
# flann.cc.
aerotri_core_module(matching
  SOURCES kdtree2d.cc descriptor_search.cc bucketing.cc verification.cc geometry.cc guided.cc
          refine.cc flann.cc run.cc stage.cc height_correction.cc
          reconstructing.cc
  DEPENDS aerotri_features aerotri_store aerotri_project aerotri_dem aerotri_camera aerotri_util
          Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS aerotri_adjust aerotri_sfm aerotri::opencv Ceres::ceres Threads::Threads)
