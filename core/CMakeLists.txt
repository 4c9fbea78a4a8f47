# libaerotri_core: one static library per domain folder, linked downward only (each module's
# CMakeLists.txt names its dependencies; docs/architecture.md draws them). Qt never appears here.
add_subdirectory(util)
add_subdirectory(geo)
add_subdirectory(camera)
foreach(module project store dem selection features matching sfm measure adjust pipeline synth
               distributed)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The aggregate target named by the foundation issue: everything in core.
add_library(aerotri_core INTERFACE)
foreach(module util geo camera project store dem selection features matching sfm measure adjust pipeline synth)
  if(TARGET aerotri_${module})
    target_link_libraries(aerotri_core INTERFACE aerotri_${module})
  endif()
endforeach()
