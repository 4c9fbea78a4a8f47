# aerotri-cli: command line (DESIGN.md §5). Each subcommand lives in its own cli/cmd_*.cc file
# and registers itself (CommandRegistration); command bodies call the same core functions as the
# GUI. The glob picks up new command files without touching this shared file.
file(GLOB AEROTRI_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_*.cc)
add_executable(aerotri-cli cli/main.cc cli/args.cc cli/commands.cc cli/overwrite.cc
                           ${AEROTRI_CLI_COMMANDS})
target_link_libraries(aerotri-cli PRIVATE aerotri_core aerotri_warnings)
target_include_directories(aerotri-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(aerotri-cli PRIVATE AEROTRI_VERSION="${PROJECT_VERSION}")
if(TARGET aerotri_distributed)  # AEROTRI_MPI: run --distributed
  target_link_libraries(aerotri-cli PRIVATE aerotri_distributed)
  target_compile_definitions(aerotri-cli PRIVATE AEROTRI_MPI=1)
endif()

if(AEROTRI_BUILD_GUI)
  add_subdirectory(gui)
endif()
