aerotri_add_gtest(test_matching SOURCES test_matching.cc test_matching_pair.cc
  LINK aerotri_matching LABELS unit)
# Issue 15 (determinism): a FLANN index depends only on its descriptors.
aerotri_add_gtest(test_flann_determinism SOURCES test_flann_determinism.cc
  LINK aerotri_matching aerotri::opencv LABELS unit)
