aerotri_add_gtest(test_sfm SOURCES test_sfm.cc LINK aerotri_sfm LABELS unit)
# Issue 15 (determinism): tracks independent of the pairs' input order.
aerotri_add_gtest(test_tracks_order SOURCES test_tracks_order.cc LINK aerotri_sfm LABELS unit)
