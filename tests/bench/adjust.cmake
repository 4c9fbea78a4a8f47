aerotri_add_gtest(test_bench_adjust SOURCES test_bench_adjust.cc LINK aerotri_adjust LABELS bench
                  TIMEOUT 3600)
