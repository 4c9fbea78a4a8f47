aerotri_add_gtest(test_bench_run_store SOURCES test_bench_run_store.cc LINK aerotri_pipeline LABELS bench
                  TIMEOUT 1800)
