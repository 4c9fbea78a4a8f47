# Image view benchmark (label bench, excluded from the default test run):
# time to first view and pan frame time on a 14430 x 9420 RGB image.
if(TARGET aerotri_widgets)
  add_executable(bench_image_view ${CMAKE_CURRENT_LIST_DIR}/bench_image_view.cc)
  target_link_libraries(bench_image_view PRIVATE aerotri_widgets GDAL::GDAL aerotri_warnings)
  target_include_directories(bench_image_view PRIVATE ${PROJECT_SOURCE_DIR})
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME bench_image_view
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1200x24" $<TARGET_FILE:bench_image_view>
              --dir ${CMAKE_CURRENT_BINARY_DIR}/bench_image_view_data
              --out ${CMAKE_CURRENT_BINARY_DIR}/bench_image_view.json
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(bench_image_view PROPERTIES LABELS bench TIMEOUT 1800)
  endif()
endif()
