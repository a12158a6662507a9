#include "support/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <thread>

namespace pdw::testing_support {

namespace fs = std::filesystem;

pid_t Spawn(const std::vector<std::string>& argv, const SpawnOptions& options) {
  // Everything the child needs is made before fork: after it, only async-signal-safe calls.
  std::vector<std::string> args = argv;
  std::vector<char*> c_argv;
  for (std::string& a : args) c_argv.push_back(a.data());
  c_argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid != 0) return pid;
  if (options.own_process_group) setpgid(0, 0);
  if (!options.log.empty()) {
    const int fd = ::open(options.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) _exit(127);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
  }
  // NOTE: setenv is not async-signal-safe; the test programs start children from one thread only.
  for (const auto& [name, value] : options.env) setenv(name.c_str(), value.c_str(), 1);
  execv(c_argv[0], c_argv.data());
  _exit(127);
}

int WaitStatus(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

int ExitCodeOrMinusSignal(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status); }

bool WaitForData(const fs::path& file, pid_t pid, int* ended_status) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::error_code ec;
  while (!(fs::exists(file, ec) && fs::file_size(file, ec) > 0)) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      if (ended_status) *ended_status = status;
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int SignalWhenWritten(pid_t pid, const fs::path& file, int signal_number) {
  int status = -1;
  if (!WaitForData(file, pid, &status) && status != -1) {
    ADD_FAILURE() << "the program ended before it could be stopped (status " << status << ")";
    return status;
  }
  EXPECT_TRUE(fs::exists(file)) << "no temporary " << file << " appeared";
  kill(pid, signal_number);
  return WaitStatus(pid);
}

void EvolveKilledAt(const std::string& pdw, const fs::path& config, const fs::path& out,
                    const std::vector<int>& delays_ms) {
  for (const int delay_ms : delays_ms) {
    std::vector<std::string> args{pdw, "evolve", "--config", config.string(), "--out", out.string(), "--workers", "2"};
    if (fs::exists(out / "checkpoint.json")) args.push_back("--resume");
    const pid_t pid = Spawn(args);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    kill(pid, SIGKILL);
    WaitStatus(pid);
  }
}

void AllowMpirunAsRoot() {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
}

}  // namespace pdw::testing_support
