#pragma once
// Runs the real aerotri-cli binary (path baked in at build time) and captures its output.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace aerotri::test {

struct CliOutput {
  int status = -1;  // exit code
  std::string out;  // stdout and stderr, interleaved
};

// Any shell command (e.g. mpirun ... aerotri-cli ...), with AEROTRI_QUIET=1 and stderr merged.
inline CliOutput RunShell(const std::string& command, bool merge_stderr = true) {
  const std::string cmd = "AEROTRI_QUIET=1 " + command + (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  CliOutput r;
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline CliOutput RunCli(const std::string& args, bool merge_stderr = true) {
  return RunShell(std::string(AEROTRI_CLI) + " " + args, merge_stderr);
}

}  // namespace aerotri::test
