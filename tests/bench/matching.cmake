# Matching speed: guided (homography, DEM) vs the FLANN baseline on a synthetic block with
# 20,000 features per image (label bench; not part of the default test run).
# Issue 6 acceptance on the rendered demo survey (>= 20,000 features in every image at scale
# 0.22 with the default max_features 30,000):
#   aerotri-cli synth --preset demo --scale 0.22 --out DIR
#   aerotri-cli bench-matching DIR/project.json --out DIR/bench.json
aerotri_add_gtest(bench_matching SOURCES bench_matching.cc
  LINK aerotri_matching LABELS bench TIMEOUT 1800)
target_include_directories(bench_matching PRIVATE ${PROJECT_SOURCE_DIR})
