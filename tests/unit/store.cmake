aerotri_add_gtest(test_store SOURCES test_store.cc LINK aerotri_store LABELS unit)
