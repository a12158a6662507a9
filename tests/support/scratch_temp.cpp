// Every test program's scratch files in one folder of its own under the system's temporary
// directory, removed when all its tests pass and kept (its path printed) when one fails.
//
// NOTE: why a global environment and TMPDIR rather than a fix in each suite: ctest runs every test
// in a process of its own and the suites name their folders after the pid
// (testing_support::ScratchRoot and its neighbours), so each run of the suite left some 2,800
// folders, 1.3 GB, in /tmp. Pointing TMPDIR (which std::filesystem::temp_directory_path and mkdtemp
// callers read, and which the pdw, mpirun and gnuplot processes a test starts inherit) at a folder
// this program made lets one line of cleanup cover them all. Linked into every test program as an
// object library (tests/support/CMakeLists.txt), so that the registration below is not dropped.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>  // program_invocation_short_name (glibc)

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

namespace {

class ScratchTemp : public testing::Environment {
 public:
  // NOTE: SetUp, not the constructor: gtest_discover_tests runs each program with --gtest_list_tests
  // at build time, which sets up no environment, so listing makes no folder.
  void SetUp() override {
    std::error_code ec;
    const std::filesystem::path parent = std::filesystem::temp_directory_path(ec);
    if (ec) return;  // no temporary directory at all: the tests will say so themselves
    std::string pattern = (parent / "pdw_tests_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) return;
    // NOTE: /tmp's own mode (everyone, sticky), not mkdtemp's 0700: the hostile corpus runs pdw as
    // `nobody` when the tests run as root, in folders inside this one.
    if (chmod(pattern.c_str(), 01777) != 0) {
      rmdir(pattern.c_str());
      return;
    }
    dir_ = pattern;
    if (const char* old = std::getenv("TMPDIR")) old_ = old;
    setenv("TMPDIR", dir_.c_str(), 1);
  }

  void TearDown() override {
    if (dir_.empty()) return;
    // NOTE: TMPDIR back first: code that runs after this (another environment's TearDown, a static
    // destructor) must not be handed a folder that is gone (temp_directory_path throws on one).
    if (old_) setenv("TMPDIR", old_->c_str(), 1);
    else unsetenv("TMPDIR");
    if (!testing::UnitTest::GetInstance()->Passed()) {
      std::fprintf(stderr, "scratch files of the failed tests kept in %s\n", dir_.c_str());
      return;
    }
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);  // best effort: a leftover folder fails no test
  }

 private:
  std::string dir_;                 // the folder this program made; empty if it made none
  std::optional<std::string> old_;  // TMPDIR as this program found it
};

// gtest's documented way to register an environment from outside main (gtest_main's included).
[[maybe_unused]] testing::Environment* const kScratchTemp = testing::AddGlobalTestEnvironment(new ScratchTemp);

// That the environment ran in this program: its tests see a folder of the program's own. Named
// after the program (ScratchTemp.core_tests, ...), so that the eight programs that link this file
// give eight distinct ctest names.
class ScratchTempIsThisProgramsOwn : public testing::Test {
  void TestBody() override {
    const std::filesystem::path tmp = std::filesystem::temp_directory_path();
    EXPECT_EQ(tmp.filename().string().rfind("pdw_tests_", 0), 0u) << tmp;
    EXPECT_TRUE(std::filesystem::is_directory(tmp)) << tmp;
  }
};

[[maybe_unused]] const bool kScratchTempTest = [] {
  testing::RegisterTest("ScratchTemp", program_invocation_short_name, nullptr, nullptr, __FILE__, __LINE__,
                        []() -> testing::Test* { return new ScratchTempIsThisProgramsOwn; });
  return true;
}();

}  // namespace
