aerotri_add_gtest(test_matching SOURCES test_matching.cc test_matching_pair.cc
  LINK aerotri_matching LABELS unit)
