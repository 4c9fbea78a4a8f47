// aerotri-cli entry point: dispatches to the subcommands of DESIGN.md §5 and maps errors to exit
// codes (0 ok, 1 user-input problem, 2 internal error). Ctrl-C (SIGINT), SIGTERM and SIGHUP
// request cancellation: the running stage stops at its next check, leaves the workspace as it
// was, and the command exits 1 saying what the completed stages kept (pipeline::RunCancelled).
// A second signal while the first is pending ends the process at once (default action).

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "app/cli/commands.h"
#include "core/pipeline/run.h"
#include "core/util/error.h"

namespace {

aerotri::Progress* g_progress = nullptr;

void OnSignal(int sig) {
  // Only atomics and async-signal-safe calls here.
  if (g_progress && !g_progress->IsCancelled()) {
    g_progress->RequestCancel();
    return;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void PrintUsage() {
  std::printf("usage: aerotri-cli COMMAND [ARGS]\n\ncommands:\n");
  std::printf("  %-16s %s\n", "version", "print the version");
  for (const auto& c : aerotri::cli::Commands()) std::printf("  %-16s %s\n", c.name, c.summary);
  std::printf("\nRun 'aerotri-cli help COMMAND' for the arguments of one command.\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintUsage();
    return 1;
  }
  const std::string name = argv[1];
  if (name == "version" || name == "--version") {
    std::printf("aerotri %s\n", AEROTRI_VERSION);
    return 0;
  }
  if (name == "help" || name == "--help" || name == "-h") {
    if (argc >= 3) {
      for (const auto& c : aerotri::cli::Commands())
        if (c.name == std::string(argv[2])) {
          std::printf("usage: aerotri-cli %s\n%s\n", c.usage, c.summary);
          return 0;
        }
    }
    PrintUsage();
    return 0;
  }
  const aerotri::cli::Command* command = nullptr;
  for (const auto& c : aerotri::cli::Commands())
    if (c.name == name) command = &c;
  if (!command) {
    std::fprintf(stderr, "aerotri-cli: unknown command '%s'\n\n", name.c_str());
    PrintUsage();
    return 1;
  }

  aerotri::cli::Argv args(argv + 2, argv + argc);
  const bool quiet = std::getenv("AEROTRI_QUIET") != nullptr;
  aerotri::ConsoleProgress progress(!quiet);
  g_progress = &progress;
  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
  try {
    return command->run(args, progress);
  } catch (const aerotri::pipeline::RunCancelled& e) {
    std::fprintf(stderr, "aerotri-cli %s: %s\n", name.c_str(), e.what());
    return 1;
  } catch (const aerotri::Cancelled&) {
    std::fprintf(stderr, "aerotri-cli %s: cancelled; the workspace is unchanged\n", name.c_str());
    return 1;
  } catch (const aerotri::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error in aerotri-cli %s: %s\n", name.c_str(), e.what());
    return 2;
  }
}
