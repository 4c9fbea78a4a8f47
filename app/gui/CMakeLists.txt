# aerotri: the workstation GUI. Everything but main.cc is the static library aerotri_gui_lib,
# which the GUI tests (tests/gui) link to drive the real main window.
set(CMAKE_AUTOMOC ON)
add_library(aerotri_gui_lib STATIC
  adjustment_tab.cc adjustment_tab.h
  automation.cc automation.h
  autosave.cc autosave.h
  dialogs.cc dialogs.h
  docks.cc docks.h
  document.cc document.h
  export_actions.cc export_actions.h
  image_tab.cc image_tab.h
  import_actions.cc
  job_runner.cc job_runner.h
  main_window.cc main_window.h
  measure_panel.cc measure_panel.h
  pair_tab.cc pair_tab.h
  points_tab.cc points_tab.h
  problem_text.cc problem_text.h
  run_panel.cc run_panel.h
  scene_tab.cc scene_tab.h
  view_graph_tab.cc view_graph_tab.h)
target_include_directories(aerotri_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aerotri_gui_lib
  PUBLIC aerotri_widgets aerotri_project aerotri_sfm aerotri_dem aerotri_pipeline Qt6::Widgets
         Qt6::Concurrent
  PRIVATE aerotri_warnings)

qt_add_executable(aerotri main.cc)
target_link_libraries(aerotri PRIVATE aerotri_gui_lib aerotri_warnings)
target_include_directories(aerotri PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(aerotri PRIVATE AEROTRI_VERSION="${PROJECT_VERSION}")

# Translations (DESIGN.md §1): every tr() string of the GUI and the widgets. `ninja
# update_translations` refreshes translations/*.ts; the .qm files are compiled at build time and
# embedded under :/i18n.
file(GLOB AEROTRI_TR_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/app/gui/*.cc ${PROJECT_SOURCE_DIR}/app/gui/*.h
  ${PROJECT_SOURCE_DIR}/widgets/*.cc ${PROJECT_SOURCE_DIR}/widgets/*.h)
qt_add_translations(aerotri
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/aerotri_de.ts
  SOURCES ${AEROTRI_TR_SOURCES}
  LUPDATE_OPTIONS -no-obsolete -locations none)
