qt_add_executable(aerotri main.cc)
target_link_libraries(aerotri PRIVATE aerotri_widgets aerotri_core Qt6::Widgets aerotri_warnings)
target_include_directories(aerotri PRIVATE ${PROJECT_SOURCE_DIR})
