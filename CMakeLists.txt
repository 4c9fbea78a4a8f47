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
include(AerotriSanitize)
include(AerotriDependencies)
include(AerotriHelpers)

# MPI (issue 19): `aerotri-cli run --distributed` spreads features and matching over MPI ranks
# (core/distributed). On when MPI for C++ is found; without it aerotri-cli and the tests are the
# single-process ones.
find_package(MPI QUIET COMPONENTS CXX)
option(AEROTRI_MPI "Distributed features and matching over MPI (aerotri-cli run --distributed)"
       ${MPI_CXX_FOUND})
if(AEROTRI_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "AEROTRI_MPI=ON needs MPI for C++ (Debian: openmpi-bin libopenmpi-dev)")
endif()

add_subdirectory(core)
aerotri_sanitize_exceptions()
if(AEROTRI_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(AEROTRI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Installation and Debian package (cpack -G DEB in the build folder).
include(GNUInstallDirs)
install(TARGETS aerotri-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET aerotri)
  install(TARGETS aerotri RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # The GUI's desktop integration, as the metainfo promises: its launchable is the desktop entry
  # org.aerotri.Aerotri.desktop, which names the icon "aerotri" and runs "aerotri".
  install(FILES packaging/org.aerotri.Aerotri.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
  install(FILES resources/aerotri.desktop.in DESTINATION ${CMAKE_INSTALL_DATADIR}/applications
          RENAME org.aerotri.Aerotri.desktop)
  install(FILES resources/aerotri.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aerotri)
set(CPACK_PACKAGE_CONTACT "Aerotri developers <dev@aerotri.local>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Aerial triangulation workstation")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "proj-data")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)

# ctest package_deb (label "package"): cpack, extract the .deb into an empty root, run the
# installed aerotri-cli version and demo (packaging/test_package.sh). Not in sanitizer builds
# (their binaries need the sanitizer runtime).
if(AEROTRI_BUILD_TESTS AND NOT AEROTRI_SANITIZE)
  add_test(NAME package_deb COMMAND ${PROJECT_SOURCE_DIR}/packaging/test_package.sh
                                    ${PROJECT_BINARY_DIR} ${PROJECT_VERSION} 0.05)
  set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 900)
endif()
