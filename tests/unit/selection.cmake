aerotri_add_gtest(test_selection SOURCES test_selection.cc LINK aerotri_selection LABELS unit)
