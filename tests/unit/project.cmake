aerotri_add_gtest(test_project SOURCES test_project.cc LINK aerotri_project LABELS unit)
