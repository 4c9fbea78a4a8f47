// aerotri-cli check PROJECT
// Prints the project's problems one per line ("error: image 'IMG_3.tif': file not found: ..."),
// then a summary on stderr. Exit 1 if any error, 0 otherwise (warnings alone are fine).
// The problems are pipeline::ProjectProblems (core/pipeline/checks.h): ValidateProject, the DEM's
// coverage of the footprints and the stage settings of `run` (core/pipeline/settings.h), the
// same list `run`, `demo`, `new` and the GUI's Run stop on.

#include <cstdio>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "core/pipeline/checks.h"
#include "core/project/project.h"
#include "core/project/validation.h"

namespace aerotri::cli {
namespace {

int RunCheck(const Argv& argv, Progress& progress) {
  Args args("check", argv, {}, {});
  args.RequirePositional(1, "check PROJECT");
  const Project project = LoadProject(args.positional()[0]);
  pipeline::GateOptions options;
  options.progress = &progress;
  const std::vector<Problem> problems = pipeline::ProjectProblems(project, options);
  int errors = 0, warnings = 0;
  for (const Problem& p : problems) {
    std::printf("%s\n", p.ToString().c_str());
    (p.IsError() ? errors : warnings)++;
  }
  std::fflush(stdout);
  std::fprintf(stderr, "%s: %d error%s, %d warning%s\n", args.positional()[0].c_str(), errors,
               errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s");
  return errors > 0 ? 1 : 0;
}

const CommandRegistration kRegistration(
    {"check", "check PROJECT", "validate a project: problems one per line; exit 1 on errors",
     &RunCheck});
}  // namespace
}  // namespace aerotri::cli
