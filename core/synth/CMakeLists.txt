aerotri_core_module(synth
  SOURCES noise.cc layout.cc scene.cc texture.cc render.cc
  DEPENDS aerotri_project aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen
  PRIVATE_DEPENDS TIFF::TIFF GDAL::GDAL nlohmann_json::nlohmann_json Threads::Threads)
