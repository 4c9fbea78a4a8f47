aerotri_add_gtest(test_synth SOURCES test_synth.cc LINK aerotri_synth nlohmann_json::nlohmann_json LABELS unit)
aerotri_add_gtest(test_atomic_writers SOURCES test_atomic_writers.cc LINK aerotri_pipeline aerotri_synth LABELS unit)
