#pragma once
// Runs a helper program (gnuplot, the renderer) without a shell, so that paths with spaces or quotes
// need no escaping.

#include <string>
#include <vector>

namespace pdw::reports {

/// Runs argv[0] (looked up on PATH) with the working directory `cwd` (empty: unchanged), stdout and
/// stderr appended to `log_path` (empty: /dev/null). Waits for it and returns its exit code, 127 when
/// it could not be started, 128 + N when killed by signal N. Thread-compatible (fork/exec).
int RunProcess(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path);

/// Like RunProcess, returning the exit code and what the program wrote (stdout and stderr).
struct ProcessOutput {
  int code = 127;
  std::string output;
};
ProcessOutput CaptureProcess(const std::vector<std::string>& argv, const std::string& cwd = "");

/// True when this pdw executable has the subcommand. NOTE: `pdw NAME --help` alone is no test: for an
/// unknown NAME, CLI11 prints the top-level help and exits 0, so the usage line is checked instead.
bool PdwHasSubcommand(const std::string& pdw_binary, const std::string& subcommand);

/// True when `program` is found on PATH (or is an executable path).
bool ProgramExists(const std::string& program);

}  // namespace pdw::reports
