cmake_minimum_required(VERSION 3.22)
# C is required: Debian's VTK links MPI::MPI_C.
project(aerotri VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Dependency cycles between module libraries are build errors (STYLE A.1).
set_property(GLOBAL PROPERTY GLOBAL_DEPENDS_NO_CYCLES ON)

option(AEROTRI_BUILD_GUI "Build the Qt 6 widgets and the aerotri GUI" ON)
option(AEROTRI_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(AerotriWarnings)
include(AerotriDependencies)
include(AerotriHelpers)

add_subdirectory(core)
if(AEROTRI_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(AEROTRI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
