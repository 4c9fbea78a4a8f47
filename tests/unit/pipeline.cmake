aerotri_add_gtest(test_pipeline SOURCES test_pipeline.cc LINK aerotri_pipeline LABELS unit)
