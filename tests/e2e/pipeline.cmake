if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_pipeline SOURCES test_e2e_pipeline.cc
                    LINK aerotri_pipeline aerotri_synth LABELS e2e TIMEOUT 900)
  add_dependencies(test_e2e_pipeline aerotri-cli)
endif()
