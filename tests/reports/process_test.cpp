// Helper programs (gnuplot, pdw render) get their arguments as a vector, never through a shell: an
// argument that a shell would expand arrives byte for byte, and nothing it names runs.

#include "reports/process.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;

TEST(Process, PassesShellSyntaxThroughAsData) {
  const fs::path dir = fs::temp_directory_path() / ("pdw_process_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string hostile = "a$(touch PWNED);`touch PWNED` | touch PWNED\n&& touch PWNED 'q\"\xff";
  const ProcessOutput r = CaptureProcess({"printf", "%s", hostile}, dir.string());
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.output, hostile);
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  fs::remove_all(dir);
}

TEST(Process, ReportsAMissingProgramAndASignal) {
  EXPECT_EQ(RunProcess({"pdw-no-such-program"}, "", ""), 127);
  EXPECT_EQ(RunProcess({"sh", "-c", "kill -TERM $$"}, "", ""), 128 + 15);
}

}  // namespace
}  // namespace pdw::reports
