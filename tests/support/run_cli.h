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

inline CliOutput RunCli(const std::string& args, bool merge_stderr = true) {
  const std::string cmd = std::string("AEROTRI_QUIET=1 ") + AEROTRI_CLI + " " + args +
                          (merge_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  CliOutput r;
  if (!pipe) return r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), pipe)) r.out += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace aerotri::test
