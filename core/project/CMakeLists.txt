aerotri_core_module(project
  SOURCES project.cc project_io.cc
  DEPENDS aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS GDAL::GDAL aerotri::exiv2)
