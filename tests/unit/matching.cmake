aerotri_add_gtest(test_matching SOURCES test_matching.cc test_matching_pair.cc
  LINK aerotri_matching LABELS unit)
# Issue 15 (determinism): a FLANN index depends only on its descriptors.
aerotri_add_gtest(test_flann_determinism SOURCES test_flann_determinism.cc
  LINK aerotri_matching aerotri::opencv LABELS unit)
# Issue 17: the height-field back-projection against the TIN's ray cast on a DEM with relief.
aerotri_add_gtest(test_matching_backproject SOURCES test_matching_backproject.cc
  LINK aerotri_matching LABELS unit)
