# Issue 18: core/measure (least-squares matching, target detection, quality gates).
aerotri_add_gtest(test_measure SOURCES test_measure.cc LINK aerotri_measure LABELS unit)
# Issue 18: `aerotri-cli measure` end to end on the demo survey (truth.json projections).
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_measure_cli SOURCES test_measure_cli.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
  add_dependencies(test_measure_cli aerotri-cli)
endif()
