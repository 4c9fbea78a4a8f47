aerotri_add_gtest(test_selection SOURCES test_selection.cc LINK aerotri_selection aerotri_pipeline LABELS unit)
aerotri_add_gtest(test_selection_cli SOURCES test_selection_cli.cc
  LINK aerotri_geo aerotri_pipeline nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_selection_cli aerotri-cli)
