aerotri_add_gtest(test_sfm SOURCES test_sfm.cc LINK aerotri_sfm LABELS unit)
# Issue 15 (determinism): tracks independent of the pairs' input order.
aerotri_add_gtest(test_tracks_order SOURCES test_tracks_order.cc LINK aerotri_sfm LABELS unit)
# Issue 16: control-point suggestions (position, projection, ranking, propagated precision).
aerotri_add_gtest(test_point_suggestion SOURCES test_point_suggestion.cc LINK aerotri_sfm LABELS unit)
