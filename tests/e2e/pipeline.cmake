if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_pipeline SOURCES test_e2e_pipeline.cc
                    LINK aerotri_pipeline aerotri_synth LABELS e2e TIMEOUT 900)
  add_dependencies(test_e2e_pipeline aerotri-cli)
endif()
# Accuracy on the real pipeline (rendered images, SIFT, guided matching) for every preset the
# tests use, the covariance over 5 seeds, and `aerotri-cli demo` itself.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_accuracy SOURCES test_e2e_accuracy.cc
                    LINK aerotri_pipeline aerotri_synth nlohmann_json::nlohmann_json LABELS e2e
                         TIMEOUT 1500)
  add_dependencies(test_e2e_accuracy aerotri-cli)
endif()
# Issue 15: cancellation at every stage, SIGTERM/SIGHUP, the workspace lock and read-only
# readers on a rendered, really matched survey.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_cancel SOURCES test_e2e_cancel.cc
                    LINK aerotri_pipeline aerotri_synth SQLite::SQLite3 LABELS e2e TIMEOUT 900)
  add_dependencies(test_e2e_cancel aerotri-cli)
endif()
# Issue 15 item 7: the same project gives bit-identical report.json numbers on every run and
# for every thread count (fresh workspaces, other thread counts, a rerun on stored features).
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_determinism SOURCES test_e2e_determinism.cc
                    LINK aerotri_synth nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 600)
  add_dependencies(test_e2e_determinism aerotri-cli)
endif()
