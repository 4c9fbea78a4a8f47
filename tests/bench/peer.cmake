# Peer benchmark (issue 17): COLMAP 3.8 CPU and Aerotri on the same synthetic demo survey in one
# run; prints per-stage times, the ratios and the accuracy against truth.json (label bench; not
# part of the default test run).  ctest --test-dir build -L bench -R peer -V
if(TARGET aerotri-cli)
  aerotri_add_gtest(bench_peer_colmap SOURCES bench_peer_colmap.cc
    LINK nlohmann_json::nlohmann_json Eigen3::Eigen LABELS bench TIMEOUT 5400)
  add_dependencies(bench_peer_colmap aerotri-cli)
endif()
