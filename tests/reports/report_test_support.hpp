#pragma once
// Helpers shared by the report tests: fresh temporary folders, running the pdw binary, reading CSV.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "support/command.hpp"
#include <vector>

namespace pdw::reports::testing_support {

/// A new empty folder under the system temp dir, unique to this process and name.
inline std::filesystem::path FreshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pdw_reports_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

using pdw::testing_support::CommandResult;
using pdw::testing_support::RunCommand;

inline CommandResult Pdw(const std::string& args) { return RunCommand(std::string(PDW_BINARY) + " " + args); }

/// True when this build of pdw has the subcommand (CLI11 prints the top-level help for an unknown one).
inline bool PdwHas(const std::string& subcommand) {
  const CommandResult r = Pdw(subcommand + " --help");
  return r.code == 0 && r.out.find("Usage: pdw " + subcommand) != std::string::npos;
}

/// A CSV file as a header and rows of strings.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t Col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double At(std::size_t row, const std::string& col) const { return std::stod(rows.at(row).at(Col(col))); }
};

inline Csv ReadCsv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream s(line);
    std::string f;
    while (std::getline(s, f, ',')) fields.push_back(f);
    if (csv.header.empty()) {
      csv.header = fields;
    } else {
      csv.rows.push_back(fields);
    }
  }
  return csv;
}

inline std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void WriteText(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace pdw::reports::testing_support
