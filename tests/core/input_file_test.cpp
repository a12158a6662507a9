#include "core/input_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"

namespace pdw {
namespace {

namespace fs = std::filesystem;

/// A scratch directory for this test process, removed at the end.
class InputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pdw_input_file_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(InputFile, ReadsUpToTheCapAndNotAByteMore) {
  const std::string ten = Write("ten.txt", "0123456789");
  EXPECT_EQ(ReadInputFile(ten, "config", 10), "0123456789");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(ten, "config", 9); }), ten + ": larger than 9 bytes; a config file is a small text file");
  EXPECT_EQ(ReadInputFile(Write("empty.txt", ""), "config"), "");
}

TEST_F(InputFile, RefusesMissingFilesDirectoriesAndEndlessDevices) {
  EXPECT_EQ(ErrorOf([&] { ReadInputFile((dir_ / "none.yaml").string(), "config"); }),
            (dir_ / "none.yaml").string() + ": cannot open the config file: it does not exist");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile(dir_.string(), "genome"); }), dir_.string() + ": is a directory; expected a genome file");
  EXPECT_EQ(ErrorOf([&] { ReadInputFile("/dev/zero", "genome"); }), "/dev/zero: larger than 16 MiB; a genome file is a small text file");
}

TEST(ParseJsonInput, RefusesDuplicateKeysNamingTheKeyAndLine) {
  EXPECT_EQ(ErrorOf([] { ParseJsonInput("{\n \"genes\": {\n  \"m_h\": 1,\n  \"m_h\": 2\n }\n}", "g.json"); }),
            "g.json:4: genes.m_h: duplicate key; each key may appear once in an object");
  EXPECT_EQ(ErrorOf([] { ParseJsonInput("{\"genes\": {}, \"genes\": {}}", "g.json"); }),
            "g.json:1: genes: duplicate key; each key may appear once in an object");
  // Objects inside arrays have their own keys; the same key in two sibling objects is fine.
  EXPECT_EQ(ParseJsonInput("{\"a\": [{\"x\": 1}, {\"x\": 2}], \"b\": {\"x\": 3}}", "g.json")["b"]["x"], 3);
  EXPECT_NE(ErrorOf([] { ParseJsonInput("{\"a\": [{\"x\": 1, \"x\": 2}]}", "g.json"); }).find("a.x: duplicate key"),
            std::string::npos);
}

TEST(ParseJsonInput, RefusesNumbersBeyondADoubleInOurWords) {
  EXPECT_EQ(ErrorOf([] { ParseJsonInput("{\n\"genes\": {\"m_h\": 1e999}}", "g.json"); }),
            "g.json:2: a number is beyond the range of a double (about 1.8e308)");
  EXPECT_EQ(ErrorOf([] { ParseJsonInput("[-1e400]", "g.json"); }),
            "g.json:1: a number is beyond the range of a double (about 1.8e308)");
}

TEST(ParseJsonInput, MalformedTextNamesTheLineWithoutTheLibrarysPrefix) {
  const std::string e = ErrorOf([] { ParseJsonInput("{\n\n  \"a\": tru\n}", "g.json"); });
  EXPECT_EQ(e.rfind("g.json:3: malformed JSON: syntax error while parsing value", 0), 0u) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
  EXPECT_NE(ErrorOf([] { ParseJsonInput("", "g.json"); }).find("g.json:1: malformed JSON"), std::string::npos);
}

}  // namespace
}  // namespace pdw
