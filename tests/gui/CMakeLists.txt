# GUI tests (DESIGN.md §8): QtTest executables driving the real main window, label gui.
# QOpenGLWidget needs an X server: every test runs under `xvfb-run -a` (Mesa llvmpipe).
find_program(XVFB_RUN xvfb-run)
if(NOT XVFB_RUN)
  message(WARNING "xvfb-run not found: GUI tests are not registered")
  return()
endif()

set(AEROTRI_GUI_TEST_OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/output)
add_executable(test_gui_workstation test_gui_workstation.cc test_project.cc test_project.h)
set_target_properties(test_gui_workstation PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_workstation PRIVATE aerotri_gui_lib Qt6::Test GDAL::GDAL aerotri::exiv2 aerotri_warnings)
target_include_directories(test_gui_workstation PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_gui_workstation PRIVATE
  AEROTRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AEROTRI_GUI_TEST_OUTPUT="${AEROTRI_GUI_TEST_OUTPUT}"
  AEROTRI_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
  AEROTRI_LRELEASE="$<TARGET_FILE:Qt6::lrelease>"
  AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>")
add_test(NAME test_gui_workstation
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_workstation>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_workstation PROPERTIES LABELS gui TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# Run review (issue #8): run panel, view graph, pair inspector, adjustment review, exports, and
# `aerotri --view adjacency|pair|adjustment --screenshot` on a small synthetic survey.
add_executable(test_gui_review test_gui_review.cc)
set_target_properties(test_gui_review PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_review PRIVATE aerotri_gui_lib Qt6::Test aerotri_warnings)
target_include_directories(test_gui_review PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_gui_review PRIVATE
  AEROTRI_GUI_TEST_OUTPUT="${AEROTRI_GUI_TEST_OUTPUT}"
  AEROTRI_REVIEW_SCALE="0.035"
  AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>"
  AEROTRI_GUI="$<TARGET_FILE:aerotri>")
add_dependencies(test_gui_review aerotri aerotri-cli)
add_test(NAME test_gui_review
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_review>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_review PROPERTIES LABELS gui TIMEOUT 900
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# `aerotri --screenshot` end to end: the automation renders each view of the test block.
add_executable(make_gui_test_block make_test_block.cc test_project.cc test_project.h)
target_link_libraries(make_gui_test_block PRIVATE aerotri_project GDAL::GDAL aerotri_warnings)
target_include_directories(make_gui_test_block PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME gui_screenshot_cli
  COMMAND ${CMAKE_COMMAND} -DBLOCK=$<TARGET_FILE:make_gui_test_block> -DAEROTRI=$<TARGET_FILE:aerotri>
          -DXVFB_RUN=${XVFB_RUN} -DOUT=${AEROTRI_GUI_TEST_OUTPUT}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_cli.cmake)
set_tests_properties(gui_screenshot_cli PROPERTIES LABELS gui TIMEOUT 600)

# Without a display `aerotri` explains how to run it and exits 1 instead of aborting in Qt's
# platform plugin (issue 15: `env -u DISPLAY aerotri --help` was SIGABRT).
add_test(NAME gui_without_display
  COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM $<TARGET_FILE:aerotri> --help)
set_tests_properties(gui_without_display PROPERTIES LABELS gui TIMEOUT 60
  PASS_REGULAR_EXPRESSION "no display to open the workstation on.*xvfb-run -a aerotri")

# The GUI never hangs on bad input (issue 15): damaged images, DEM and workspace database, and
# huge or invalid --size, on a small synthetic survey made once by the fixture.
add_executable(corrupt_file corrupt_file.cc)
target_link_libraries(corrupt_file PRIVATE aerotri_warnings)
set(robust_dir ${AEROTRI_GUI_TEST_OUTPUT}/robust)
set(robust_args -DAEROTRI=$<TARGET_FILE:aerotri> -DCLI=$<TARGET_FILE:aerotri-cli>
    -DCORRUPT=$<TARGET_FILE:corrupt_file> -DXVFB_RUN=${XVFB_RUN} -DSURVEY=${robust_dir}/survey)
add_test(NAME gui_robust_survey
  COMMAND ${CMAKE_COMMAND} ${robust_args} -DCASE=survey -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness_cli.cmake)
set_tests_properties(gui_robust_survey PROPERTIES LABELS gui TIMEOUT 300
  FIXTURES_SETUP gui_robust_survey)
find_program(GDAL_TRANSLATE gdal_translate)  # gdal-bin (packaging/install-deps.sh)
set(robust_cases image-empty image-text image-truncate image-garbage views-garbage size-huge
    size-invalid dem-truncate dem-text workspace-text workspace-garbage)
if(GDAL_TRANSLATE)
  list(APPEND robust_cases image-tile-garbage)
  list(APPEND robust_args -DGDAL_TRANSLATE=${GDAL_TRANSLATE})
endif()
foreach(case ${robust_cases})
  add_test(NAME gui_robust_${case}
    COMMAND ${CMAKE_COMMAND} ${robust_args} -DCASE=${case} -DOUT=${robust_dir}/${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/robustness_cli.cmake)
  # Each aerotri run has 55 s (execute_process TIMEOUT: a hang fails the case); cases with
  # several runs get that per run.
  set(timeout 60)
  if(case MATCHES "^(views|size-invalid|workspace)")
    set(timeout 240)
  elseif(case STREQUAL "size-huge")
    set(timeout 120)
  endif()
  set_tests_properties(gui_robust_${case} PROPERTIES LABELS gui TIMEOUT ${timeout}
    FIXTURES_REQUIRED gui_robust_survey
    ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endforeach()

# The job runner (issue 16 §4): results and errors on the GUI thread, a newer request cancels
# the stale one, destruction does not wait; the GUI thread stays responsive (max timer gap
# < 100 ms) while a stored run of 500,000 observations loads for review.
add_executable(test_gui_jobs test_gui_jobs.cc test_project.cc test_project.h)
set_target_properties(test_gui_jobs PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_jobs PRIVATE aerotri_gui_lib Qt6::Test GDAL::GDAL aerotri_warnings)
target_include_directories(test_gui_jobs PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME test_gui_jobs
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_jobs>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_jobs PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# The run panel's form from the option schema (issue 16 item 1): every key round-trips.
add_executable(test_gui_run_form test_gui_run_form.cc)
set_target_properties(test_gui_run_form PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_run_form PRIVATE aerotri_gui_lib Qt6::Test aerotri_warnings)
target_include_directories(test_gui_run_form PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME test_gui_run_form
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_run_form>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_run_form PROPERTIES LABELS gui TIMEOUT 120
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# Issue 16: the Adjustment tab's per-image list and summary tables equal report.html's for the
# same run (both from core/pipeline/evaluation).
add_executable(test_gui_report_parity test_gui_report_parity.cc)
set_target_properties(test_gui_report_parity PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_report_parity PRIVATE aerotri_gui_lib Qt6::Test aerotri_warnings)
target_include_directories(test_gui_report_parity PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_gui_report_parity PRIVATE AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>")
add_dependencies(test_gui_report_parity aerotri-cli)
add_test(NAME test_gui_report_parity
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_report_parity>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_report_parity PROPERTIES LABELS gui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")

# Issue 18: "Measure in all images" on the Image tab (a job), the results in the image list,
# accept all as one undo step, on a small demo survey with painted targets (scale 0.05).
add_executable(test_gui_measure test_gui_measure.cc)
set_target_properties(test_gui_measure PROPERTIES AUTOMOC ON)
target_link_libraries(test_gui_measure PRIVATE aerotri_gui_lib Qt6::Test GDAL::GDAL aerotri_warnings)
target_include_directories(test_gui_measure PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(test_gui_measure PRIVATE AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>"
  AEROTRI_GUI_TEST_OUTPUT="${AEROTRI_GUI_TEST_OUTPUT}")
add_dependencies(test_gui_measure aerotri-cli)
add_test(NAME test_gui_measure
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:test_gui_measure>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_gui_measure PROPERTIES LABELS gui TIMEOUT 600
  ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
