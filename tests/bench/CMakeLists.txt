# bench tests: each module adds tests/bench/<module>.cmake (included here when present), calling
# aerotri_add_gtest(... LABELS bench) or add_test + set_tests_properties(LABELS bench).
foreach(module project store dem selection features matching sfm adjust pipeline synth gui
               distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
# The peer benchmark against COLMAP (peer.cmake), after the module benches.
include(${CMAKE_CURRENT_SOURCE_DIR}/peer.cmake)
