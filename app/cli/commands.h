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

const std::vector<Command>& Commands();

// One function per subcommand (cmd_*.cc).
int RunGeo(const Argv& args, Progress& progress);

}  // namespace aerotri::cli
