# Finds every third-party dependency once and wraps those that only define variables into
# imported targets, so module CMakeLists link targets only.

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PROJ REQUIRED CONFIG)
find_package(GDAL REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(TIFF REQUIRED)

# GeographicLib ships a find module that only sets variables.
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
if(NOT TARGET aerotri::geographiclib)
  add_library(aerotri::geographiclib INTERFACE IMPORTED)
  set_target_properties(aerotri::geographiclib PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${GeographicLib_LIBRARIES}")
endif()

find_package(Ceres REQUIRED)
find_package(CGAL REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d flann)
if(NOT TARGET aerotri::opencv)
  add_library(aerotri::opencv INTERFACE IMPORTED)
  set_target_properties(aerotri::opencv PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCV_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OpenCV_LIBS}")
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EXIV2 REQUIRED IMPORTED_TARGET exiv2)
if(NOT TARGET aerotri::exiv2)
  add_library(aerotri::exiv2 INTERFACE IMPORTED)
  set_target_properties(aerotri::exiv2 PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::EXIV2)
endif()

if(AEROTRI_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

if(AEROTRI_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent Test
                                       LinguistTools)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources FiltersCore
                                       FiltersGeneral RenderingCore RenderingOpenGL2
                                       RenderingFreeType RenderingAnnotation InteractionStyle
                                       IOImage)
endif()
