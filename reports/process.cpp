#include "reports/process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pdw::reports {

int RunProcess(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log_path) {
  if (argv.empty()) return 127;
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const std::string log = log_path.empty() ? "/dev/null" : log_path;

  const pid_t pid = fork();
  if (pid < 0) return 127;
  if (pid == 0) {
    // Child: only async-signal-safe calls from here to exec.
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int devnull = open("/dev/null", O_RDONLY);
    if (devnull >= 0) dup2(devnull, STDIN_FILENO);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 127;
}

ProcessOutput CaptureProcess(const std::vector<std::string>& argv, const std::string& cwd) {
  namespace fs = std::filesystem;
  std::string tmpl = (fs::temp_directory_path() / "pdw_process_XXXXXX").string();
  const int fd = mkstemp(tmpl.data());
  ProcessOutput r;
  if (fd < 0) return r;
  close(fd);
  r.code = RunProcess(argv, cwd, tmpl);
  std::ifstream in(tmpl);
  std::ostringstream text;
  text << in.rdbuf();
  r.output = text.str();
  fs::remove(tmpl);
  return r;
}

bool PdwHasSubcommand(const std::string& pdw_binary, const std::string& subcommand) {
  if (pdw_binary.empty() || !ProgramExists(pdw_binary)) return false;
  const ProcessOutput r = CaptureProcess({pdw_binary, subcommand, "--help"});
  return r.code == 0 && r.output.find("Usage: pdw " + subcommand) != std::string::npos;
}

bool ProgramExists(const std::string& program) {
  namespace fs = std::filesystem;
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (!dir.empty() && access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace pdw::reports
