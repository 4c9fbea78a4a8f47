# libaerotri_widgets: Qt 6 widgets over core types. VTK stays inside .cc files (STYLE A.3).
set(CMAKE_AUTOMOC ON)
add_library(aerotri_widgets STATIC widgets.cc)
target_include_directories(aerotri_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerotri_widgets PUBLIC aerotri_core Qt6::Widgets Qt6::OpenGLWidgets
                                      PRIVATE aerotri_warnings)
