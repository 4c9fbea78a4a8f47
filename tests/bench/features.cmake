# Features on a 136 MP image: time and peak RSS with 1 and 2 threads (issue 17; label bench).
aerotri_add_gtest(bench_features SOURCES bench_features.cc
  LINK aerotri_features aerotri::opencv GDAL::GDAL LABELS bench TIMEOUT 3600)
