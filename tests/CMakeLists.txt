# Test suite (DESIGN.md §8). Labels: unit, e2e, gui, bench. The default test command excludes
# bench: ctest -LE bench.
add_subdirectory(unit)
foreach(dir e2e gui bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
