aerotri_add_gtest(test_features SOURCES test_features.cc
  LINK aerotri_features aerotri_pipeline aerotri::opencv LABELS unit)
