aerotri_add_gtest(test_pipeline SOURCES test_pipeline.cc LINK aerotri_pipeline LABELS unit)
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_run_store SOURCES test_run_store.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
  aerotri_add_gtest(test_export SOURCES test_export.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
endif()
# The gate of `run`/`new` (core/pipeline/checks.h) through the real aerotri-cli binary.
aerotri_add_gtest(test_gate_cli SOURCES test_gate_cli.cc
  LINK aerotri_geo aerotri::opencv GDAL::GDAL nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_gate_cli aerotri-cli)
aerotri_add_gtest(test_plausibility SOURCES test_plausibility.cc LINK aerotri_pipeline LABELS unit)
aerotri_add_gtest(test_option_schema SOURCES test_option_schema.cc LINK aerotri_pipeline LABELS unit)
# Issue 16: control-point suggestions for a project and `aerotri-cli suggest`.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_suggestions SOURCES test_suggestions.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
  add_dependencies(test_suggestions aerotri-cli)
endif()
# Issue 16: the per-image list and plot scales shared by the Adjustment tab and report.html.
aerotri_add_gtest(test_evaluation_plots SOURCES test_evaluation_plots.cc LINK aerotri_pipeline LABELS unit)
# Issue 16: the stage table (stages of a run, their progress ranges, stage-tagged reports).
aerotri_add_gtest(test_stage_table SOURCES test_stage_table.cc LINK aerotri_pipeline LABELS unit)
# Issue 16 item 5: typed codecs of stored runs (every field, key-path errors) and truth.json.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_run_codec SOURCES test_run_codec.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
endif()
# Issue 16: the single-ray cut of a suggestion with the DEM, against closed-form geometry.
aerotri_add_gtest(test_suggestions_dem SOURCES test_suggestions_dem.cc LINK aerotri_pipeline LABELS unit)
