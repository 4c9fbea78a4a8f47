// aerotri-cli settings: the settings reference (every key of every section of a project's
// "settings", generated from the option schemas; docs/settings.md is this output).

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/settings.h"

namespace aerotri::cli {
namespace {

const char* kUsage = "settings";

int RunSettings(const Argv& argv, Progress&) {
  Args args("settings", argv, {});
  args.RequirePositional(0, kUsage);
  std::fputs(pipeline::SettingsReference().c_str(), stdout);
  return 0;
}

const CommandRegistration kRegistration(
    {"settings", kUsage,
     "print the settings reference (every key of project.json \"settings\", markdown)",
     &RunSettings});

}  // namespace
}  // namespace aerotri::cli
