// `pdw render` stopped by SIGTERM or SIGINT halfway through a video leaves no output at all: neither
// the --out file nor its temporary (src/cli/render_command.cpp, PartialOutputGuard), and it ends as
// the signal would (a shell sees 128 + N), so whoever sent it knows the render did not finish.

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// Names of everything in `dir`.
std::vector<std::string> Listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

/// Starts a long video render into `dir`/v.mp4, waits until its temporary holds data, sends
/// `signal_number`, and returns how the process ended (its wait status).
int RenderAndStop(const fs::path& dir, int signal_number) {
  const std::string source = PDW_SOURCE_DIR;
  std::vector<std::string> args{PDW_BINARY, "render", "--genome", source + "/configs/genomes/reference.json",
                                "--config", source + "/configs/reference.yaml", "--out", (dir / "v.mp4").string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    execv(argv[0], argv.data());
    _exit(127);
  }
  // The renderer writes v.mp4.tmp.PID.mp4; stop it once frames are going in.
  const fs::path tmp = dir / ("v.mp4.tmp." + std::to_string(pid) + ".mp4");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::error_code ec;
  while (!(fs::exists(tmp, ec) && fs::file_size(tmp, ec) > 0) && std::chrono::steady_clock::now() < deadline) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "the render ended before it could be stopped (status " << status << ")";
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_TRUE(fs::exists(tmp)) << "no temporary " << tmp << " appeared";
  kill(pid, signal_number);
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

class RenderSignal : public ::testing::TestWithParam<int> {};

TEST_P(RenderSignal, LeavesNoPartialOutput) {
  const fs::path dir = fs::temp_directory_path() / ("pdw_render_signal_" + std::to_string(getpid()) + "_" +
                                                    std::to_string(GetParam()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int status = RenderAndStop(dir, GetParam());
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == GetParam()) << "status " << status;
  const std::vector<std::string> left = Listing(dir);
  EXPECT_TRUE(left.empty()) << "left behind: " << (left.empty() ? "" : left.front());
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Signals, RenderSignal, ::testing::Values(SIGTERM, SIGINT),
                         [](const ::testing::TestParamInfo<int>& p) { return p.param == SIGTERM ? "SIGTERM" : "SIGINT"; });

}  // namespace
