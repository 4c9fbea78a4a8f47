# e2e tests: each module adds tests/e2e/<module>.cmake (included here when present), calling
# aerotri_add_gtest(... LABELS e2e) or add_test + set_tests_properties(LABELS e2e).
foreach(module project store dem selection features matching sfm adjust pipeline synth gui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
