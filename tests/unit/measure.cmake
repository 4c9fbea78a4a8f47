# Issue 18: core/measure (least-squares matching, target detection, quality gates).
aerotri_add_gtest(test_measure SOURCES test_measure.cc LINK aerotri_measure LABELS unit)
