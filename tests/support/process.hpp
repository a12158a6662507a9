#pragma once
// Starting, watching and stopping the programs a test drives (pdw, mpirun, a script), shared by the
// signal tests (tests/cli, tests/render), the kill tests of tests/evo and the MPI tests. Programs
// are started from an argument vector (execv), never through a shell, unless the caller asks for
// /bin/sh itself. Part of pdw::test_support (tests/support/CMakeLists.txt).

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace pdw::testing_support {

/// How Spawn starts a program.
struct SpawnOptions {
  std::filesystem::path log;                             ///< stdout and stderr into this file (truncated); empty: inherited
  bool own_process_group = false;                        ///< setpgid(0, 0) in the child
  std::vector<std::pair<std::string, std::string>> env;  ///< variables set in the child only
};

/// Starts `argv` (argv[0] is the program's path) with execv and returns its pid at once; a child
/// that cannot exec ends with exit code 127.
pid_t Spawn(const std::vector<std::string>& argv, const SpawnOptions& options = {});

/// Waits for `pid` to end and returns its wait status (as waitpid gives it).
int WaitStatus(pid_t pid);

/// The wait status as a number: the exit code, or minus the signal that ended the process.
int ExitCodeOrMinusSignal(int status);

/// Waits until `file` exists and holds at least one byte (true), or until `pid` ends (false; its
/// wait status in `*ended_status`) or 120 s have passed (false). Polls every 5 ms.
/// NOTE: this waits for a condition, not for a time: the deadline only keeps a broken program from
/// holding up the suite.
bool WaitForData(const std::filesystem::path& file, pid_t pid, int* ended_status);

/// Starts `argv`, sends `signal_number` once `temporary_of(pid)` holds data, and returns how the
/// program ended (its wait status). Adds a test failure if it ended before it could be signalled
/// (its status is returned then) or if the file never appeared. `started` receives the pid.
template <typename TemporaryOf>
int SignalOnceWritten(const std::vector<std::string>& argv, TemporaryOf temporary_of, int signal_number,
                      pid_t* started = nullptr);

/// Runs `pdw evolve --config CONFIG --out OUT --workers 2` (`pdw` the binary's path) once for each
/// delay, adding --resume once OUT holds a checkpoint, and kills it with SIGKILL after that many
/// milliseconds: a run killed at several moments, left for the caller to resume and compare.
/// NOTE: a run that ends before its kill is fine: the caller's comparison holds for any moment.
void EvolveKilledAt(const std::string& pdw, const std::filesystem::path& config, const std::filesystem::path& out,
                    const std::vector<int>& delays_ms);

/// Lets mpirun (Open MPI) start as root, as CI does: sets OMPI_ALLOW_RUN_AS_ROOT and
/// OMPI_ALLOW_RUN_AS_ROOT_CONFIRM in this process, so every mpirun it starts inherits both.
void AllowMpirunAsRoot();

// --- implementation of the template ---------------------------------------------------------------

/// Sends `signal_number` to `pid` if `file` gets data first; the common part of SignalOnceWritten.
int SignalWhenWritten(pid_t pid, const std::filesystem::path& file, int signal_number);

template <typename TemporaryOf>
int SignalOnceWritten(const std::vector<std::string>& argv, TemporaryOf temporary_of, int signal_number,
                      pid_t* started) {
  const pid_t pid = Spawn(argv);
  if (started) *started = pid;
  return SignalWhenWritten(pid, temporary_of(pid), signal_number);
}

}  // namespace pdw::testing_support
