# aerotri_core_module(NAME SOURCES... DEPENDS ...)
# One static library per core/ folder (STYLE A.1). Modules link downward only; the cycle check
# in the top-level CMakeLists rejects anything else.
function(aerotri_core_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(aerotri_${name} STATIC ${ARG_SOURCES})
  target_include_directories(aerotri_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(aerotri_${name} PUBLIC ${ARG_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS}
                                                aerotri_warnings)
  set_target_properties(aerotri_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# Shared test data (real DEMs). Tests may read it; the product never does. A clone next to the
# shared folder finds it at ../shared; otherwise the workplace copy is used when present.
set(AEROTRI_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared test data folder")
if(NOT EXISTS "${AEROTRI_SHARED_DIR}/data" AND EXISTS "/work/shared/data")
  set(AEROTRI_SHARED_DIR "/work/shared" CACHE PATH "Shared test data folder" FORCE)
endif()

# aerotri_add_gtest(NAME SOURCES... LINK ... LABELS ... [TIMEOUT s])
function(aerotri_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main aerotri_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AEROTRI_SHARED_DIR="${AEROTRI_SHARED_DIR}"
    AEROTRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>")
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# aerotri_sanitizer_set(TEST...): the tests the sanitizer build runs (README: ctest -L sanitize).
# Adds the label "sanitize" and makes target aerotri_sanitize_tests build their executables
# (a test of an aerotri_add_gtest executable has its target's name), so that build builds only
# what it runs. Call in the folder that registered the tests.
function(aerotri_sanitizer_set)
  if(NOT TARGET aerotri_sanitize_tests)
    add_custom_target(aerotri_sanitize_tests)
    add_dependencies(aerotri_sanitize_tests aerotri-cli)
  endif()
  foreach(t ${ARGN})
    set_property(TEST ${t} APPEND PROPERTY LABELS sanitize)
    if(TARGET ${t})
      add_dependencies(aerotri_sanitize_tests ${t})
    endif()
  endforeach()
endfunction()
