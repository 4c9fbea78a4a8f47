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

# aerotri_add_gtest(NAME SOURCES... LINK ... LABELS ... [TIMEOUT s])
function(aerotri_add_gtest name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LINK;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main aerotri_warnings)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    AEROTRI_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    AEROTRI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AEROTRI_CLI="$<TARGET_FILE:aerotri-cli>")
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()
