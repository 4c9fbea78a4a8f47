# Matching speed: guided (homography, DEM) vs the FLANN baseline on a synthetic block with
# 20,000 features per image (label bench; not part of the default test run).
aerotri_add_gtest(bench_matching SOURCES bench_matching.cc
  LINK aerotri_matching LABELS bench TIMEOUT 1800)
target_include_directories(bench_matching PRIVATE ${PROJECT_SOURCE_DIR})
