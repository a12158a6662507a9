#pragma once
// Runs a program as a user would, from a shell: its exit code and everything it printed. Shared by
// the test suites that drive the pdw binary (tests/cli, tests/render, tests/reports).

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace pdw::testing_support {

struct CommandResult {
  int code = -1;    ///< exit code; -1 if the command could not run or was killed by a signal
  std::string out;  ///< stdout and stderr together
};

/// Runs a shell command line, capturing stdout and stderr.
inline CommandResult RunCommand(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace pdw::testing_support
