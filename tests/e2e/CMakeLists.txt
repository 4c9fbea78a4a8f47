# e2e tests: each module adds tests/e2e/<module>.cmake (included here when present), calling
# aerotri_add_gtest(... LABELS e2e) or add_test + set_tests_properties(LABELS e2e).
foreach(module project store dem selection features matching sfm adjust pipeline synth gui
               distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${module}.cmake)
  endif()
endforeach()
# The real DJI oblique block of ../shared/data/real through aerotri-cli new + run.
aerotri_add_gtest(test_e2e_real_block SOURCES test_e2e_real_block.cc
                  LINK aerotri_camera aerotri_geo GDAL::GDAL nlohmann_json::nlohmann_json LABELS e2e
                       TIMEOUT 900)
add_dependencies(test_e2e_real_block aerotri-cli)
# EXIF-only drone JPEGs (rendered by the generator) through aerotri-cli new + check + run.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_exif_block SOURCES test_e2e_exif_block.cc
                    LINK aerotri_synth aerotri_project aerotri_geo aerotri::opencv aerotri::exiv2
                         nlohmann_json::nlohmann_json LABELS e2e TIMEOUT 900)
  add_dependencies(test_e2e_exif_block aerotri-cli)
endif()
# Issue 14: every free parameter of the adjustment recovered on rendered, really matched surveys.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_recovery SOURCES test_e2e_recovery.cc
                    LINK aerotri_pipeline aerotri_synth nlohmann_json::nlohmann_json LABELS e2e
                         TIMEOUT 900)
endif()
# Issue 18's acceptance on the demo survey: `aerotri-cli measure` against truth.json, and the
# adjustment on the measured observations against the simulated clicks.
if(TARGET aerotri_synth)
  aerotri_add_gtest(test_e2e_measure SOURCES test_e2e_measure.cc
                    LINK aerotri_project aerotri_synth nlohmann_json::nlohmann_json LABELS e2e
                         TIMEOUT 900)
  add_dependencies(test_e2e_measure aerotri-cli)
endif()
# The reduced e2e set of the sanitizer build (labels only; keep this last): the CLI pipeline on
# small surveys. The accuracy, recovery and real-block tests take too long under ASan.
foreach(t test_e2e_pipeline)
  if(TEST ${t})
    aerotri_sanitizer_set(${t})
  endif()
endforeach()
