aerotri_add_gtest(test_project SOURCES test_project.cc LINK aerotri_project LABELS unit)
aerotri_add_gtest(test_project_import SOURCES test_project_import.cc
  LINK aerotri_project aerotri::opencv aerotri::exiv2 LABELS unit)
aerotri_add_gtest(test_project_attitude SOURCES test_project_attitude.cc
  LINK aerotri_project aerotri::opencv aerotri::exiv2 LABELS unit)
aerotri_add_gtest(test_project_validation SOURCES test_project_validation.cc
  LINK aerotri_project aerotri::opencv LABELS unit)
# Through the real aerotri-cli binary (new, check).
aerotri_add_gtest(test_project_cli SOURCES test_project_cli.cc
  LINK aerotri_pipeline aerotri::opencv aerotri::exiv2 GDAL::GDAL LABELS unit)
add_dependencies(test_project_cli aerotri-cli)
# JSON inputs (project.json, truth.json): errors with file, line, column and item; one case
# through the real aerotri-cli binary.
aerotri_add_gtest(test_json_inputs SOURCES test_json_inputs.cc LINK aerotri_pipeline LABELS unit)
add_dependencies(test_json_inputs aerotri-cli)
# geo and the importers transform through the same geo::CrsTransform (heights, areas of use).
aerotri_add_gtest(test_geo_consistency SOURCES test_geo_consistency.cc LINK aerotri_project LABELS unit)
add_dependencies(test_geo_consistency aerotri-cli)
