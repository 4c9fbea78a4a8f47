aerotri_add_gtest(test_bench_run_store SOURCES test_bench_run_store.cc LINK aerotri_pipeline LABELS bench
                  TIMEOUT 1800)
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_bench_covariance SOURCES test_bench_covariance.cc
                    LINK aerotri_pipeline aerotri_synth LABELS bench TIMEOUT 3600)
endif()
# Issue 18: measure's time per point on 14,000 px frames (renders the survey once, ~10 min).
if(TARGET aerotri_synth)
  aerotri_add_gtest(bench_measure SOURCES bench_measure.cc LINK aerotri_pipeline aerotri_synth
                    nlohmann_json::nlohmann_json LABELS bench TIMEOUT 3600)
endif()
