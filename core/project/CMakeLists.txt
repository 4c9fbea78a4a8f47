aerotri_core_module(project
  SOURCES project.cc project_io.cc csv_table.cc import_poses.cc import_control.cc import_exif.cc
          image_files.cc validation.cc new_project.cc map_transform.cc import_xmp.cc
          derive_attitude.cc truth_file.cc
  DEPENDS aerotri_camera aerotri_geo aerotri_util Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS GDAL::GDAL aerotri::exiv2)
