# core/synth: synthetic aerial surveys with ground truth (aerotri-cli synth).
aerotri_core_module(synth
  SOURCES noise.cc layout.cc scene.cc texture.cc render.cc flight.cc survey.cc survey_io.cc
  DEPENDS aerotri_project aerotri_dem aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS TIFF::TIFF GDAL::GDAL nlohmann_json::nlohmann_json Threads::Threads)
