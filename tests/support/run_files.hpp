#pragma once
// Helpers the run-directory tests share: a scratch folder per test program, whole-file reads, a
// folder's listing, and the comparison of two runs that leaves out the wall-time column (the one
// value allowed to differ). ExpectSameRun is in pdw::test_support (run_files.cpp); the rest is inline.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace pdw::testing_support {

/// A folder under the system's temporary directory, unique to this process: `prefix`_PID.
inline std::filesystem::path ScratchRoot(const std::string& prefix) {
  return std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(::getpid()));
}

/// `root`/`name`, emptied (it does not exist afterwards; a run creates it).
inline std::filesystem::path FreshDir(const std::filesystem::path& root, const std::string& name) {
  const std::filesystem::path d = root / name;
  std::filesystem::remove_all(d);
  return d;
}

/// The file's bytes ("" if it cannot be read).
inline std::string ReadFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every line of `csv` without its last field (generations.csv's wall_time).
inline std::string WithoutLastColumn(const std::string& csv) {
  std::stringstream in(csv), out;
  for (std::string line; std::getline(in, line);) out << line.substr(0, line.rfind(',')) << "\n";
  return out.str();
}

/// The names of everything in `dir` (not recursive), in directory order.
inline std::vector<std::string> Listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

/// Adds a test failure unless runs `a` and `b` hold the same individuals.csv, champion.json and
/// config.yaml, and the same generations.csv but for its wall_time column.
void ExpectSameRun(const std::filesystem::path& a, const std::filesystem::path& b);

/// ExpectSameRun, and the same algorithm state and champion in the two runs' checkpoints: what a
/// resumed search must hold beyond its files.
void ExpectSameRunAndCheckpoint(const std::filesystem::path& a, const std::filesystem::path& b);

/// Rewrites the state of `dir`'s checkpoint.json through `forge` and gives it the checksum that
/// matches the forgery, so a resume meets the forged state itself rather than a damaged file.
void ForgeCheckpoint(const std::filesystem::path& dir, const std::function<void(nlohmann::json& state)>& forge);

}  // namespace pdw::testing_support
