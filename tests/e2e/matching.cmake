# bench-matching on a small rendered demo survey (aerotri-cli synth): every matcher runs on the
# same stored features; checks the JSON contract and the guided matchers' behaviour.
aerotri_add_gtest(test_matching_e2e SOURCES test_matching_e2e.cc
  LINK nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 1200)
add_dependencies(test_matching_e2e aerotri-cli)
