#pragma once
// The aerotri-cli subcommands. Each returns the process exit code (0 ok, 1 user-input problem,
// 2 internal error); InputError escaping a command maps to 1, anything else to 2 (main.cc).

#include <string>
#include <vector>

#include "core/util/progress.h"

namespace aerotri::cli {

using Argv = std::vector<std::string>;

struct Command {
  const char* name;
  const char* usage;    // argument synopsis
  const char* summary;  // one line
  int (*run)(const Argv& args, Progress& progress);
};

// All registered commands, sorted by name.
const std::vector<Command>& Commands();

// Registers a command at static-initialisation time. Each cmd_*.cc file registers its own
// subcommand, so adding one touches no shared file:
//   static const CommandRegistration kReg({"geo", "geo --from ...", "one line", &RunGeo});
struct CommandRegistration {
  explicit CommandRegistration(const Command& command);
};

}  // namespace aerotri::cli
