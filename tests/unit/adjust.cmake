aerotri_add_gtest(test_adjust SOURCES test_adjust.cc LINK aerotri_adjust LABELS unit)
aerotri_add_gtest(test_cost_functions SOURCES test_cost_functions.cc LINK aerotri_adjust LABELS unit)
aerotri_add_gtest(test_schur_covariance SOURCES test_schur_covariance.cc LINK aerotri_adjust LABELS unit)
