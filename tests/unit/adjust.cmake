aerotri_add_gtest(test_adjust SOURCES test_adjust.cc LINK aerotri_adjust LABELS unit)
