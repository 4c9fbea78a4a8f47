# One test executable per core module (STYLE G.32).
aerotri_add_gtest(test_util SOURCES test_util.cc LINK aerotri_util LABELS unit)
aerotri_add_gtest(test_geo SOURCES test_geo.cc LINK aerotri_geo LABELS unit)
aerotri_add_gtest(test_camera SOURCES test_camera.cc LINK aerotri_camera LABELS unit)
aerotri_add_gtest(test_cli_geo SOURCES test_cli_geo.cc LINK aerotri_geo LABELS unit)
foreach(module project store dem selection features matching sfm measure adjust pipeline synth
               distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
# The sanitizer build runs every unit test (labels only; keep this last).
get_property(AEROTRI_UNIT_TESTS DIRECTORY PROPERTY TESTS)
aerotri_sanitizer_set(${AEROTRI_UNIT_TESTS})
