aerotri_add_gtest(test_synth_e2e SOURCES test_synth_e2e.cc LINK aerotri_synth aerotri::opencv LABELS e2e TIMEOUT 900)
