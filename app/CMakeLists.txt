# aerotri-cli: command line (DESIGN.md §5). Each subcommand lives in its own cmd_*.cc file and
# is registered in cli/commands.cc; command bodies call the same core functions as the GUI.
add_executable(aerotri-cli
  cli/main.cc
  cli/args.cc
  cli/commands.cc
  cli/cmd_geo.cc
)
target_link_libraries(aerotri-cli PRIVATE aerotri_core aerotri_warnings)
target_include_directories(aerotri-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(aerotri-cli PRIVATE AEROTRI_VERSION="${PROJECT_VERSION}")

if(AEROTRI_BUILD_GUI)
  add_subdirectory(gui)
endif()
