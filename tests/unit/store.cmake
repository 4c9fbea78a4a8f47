aerotri_add_gtest(test_store SOURCES test_store.cc LINK aerotri_store LABELS unit)
aerotri_add_gtest(test_store_safety SOURCES test_store_safety.cc LINK aerotri_store LABELS unit)
