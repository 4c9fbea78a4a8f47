# libaerotri_widgets: reusable Qt 6 views over core types. VTK stays inside scene_view.cc
# (STYLE A.3): no widgets header includes VTK, and VTK is linked PRIVATE.
set(CMAKE_AUTOMOC ON)
add_library(aerotri_widgets STATIC
  image_pyramid.cc image_pyramid.h
  image_view.cc image_view.h
  plot_view.cc plot_view.h
  scene_view.cc scene_view.h)
target_include_directories(aerotri_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerotri_widgets
  PUBLIC aerotri_util Qt6::Widgets Qt6::OpenGLWidgets Qt6::OpenGL Eigen3::Eigen
  PRIVATE GDAL::GDAL ${VTK_LIBRARIES} aerotri_warnings)
# VTK's object factories (OpenGL2 render window, FreeType text) register through autoinit.
vtk_module_autoinit(TARGETS aerotri_widgets MODULES ${VTK_LIBRARIES})
