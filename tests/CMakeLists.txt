# Test suite (DESIGN.md §8). Labels: unit, e2e, gui, bench, fuzz (corpus replay), package, and
# sanitize (what the sanitizer build runs, on top of the others). The default test command
# excludes bench: ctest -LE bench.
add_subdirectory(unit)
add_subdirectory(fuzz)
foreach(dir e2e bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# GUI tests need Qt and an X server (run under xvfb-run); skipped in core-only builds.
if(AEROTRI_BUILD_GUI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/gui/CMakeLists.txt)
  add_subdirectory(gui)
endif()
