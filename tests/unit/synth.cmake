aerotri_add_gtest(test_synth SOURCES test_synth.cc LINK aerotri_synth nlohmann_json::nlohmann_json LABELS unit)
