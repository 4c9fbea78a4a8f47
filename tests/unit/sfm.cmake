aerotri_add_gtest(test_sfm SOURCES test_sfm.cc LINK aerotri_sfm LABELS unit)
