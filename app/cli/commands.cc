#include "app/cli/commands.h"

namespace aerotri::cli {

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"geo", "geo --from CRS --to CRS A B C",
       "transform one point (metres: 4 decimals, degrees: 9; geographic as lat lon h)", &RunGeo},
  };
  return commands;
}

}  // namespace aerotri::cli
