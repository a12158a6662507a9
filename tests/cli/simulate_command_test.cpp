// The pdw binary as a user runs it: exit codes and one-line messages.

#include <gtest/gtest.h>

#include "support/command.hpp"

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluate.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <algorithm>
#include <vector>

namespace {

using pdw::testing_support::CommandResult;

CommandResult Pdw(const std::string& args) {
  return pdw::testing_support::RunCommand(std::string(PDW_BINARY) + " " + args);
}

const std::string kSrc = PDW_SOURCE_DIR;
const std::string kRef = "--config " + kSrc + "/configs/reference.yaml --genome " + kSrc + "/configs/genomes/reference.json";

std::filesystem::path TempFile(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / ("pdw_cli_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p;
}

TEST(SimulateCommand, PrintsTheResultAsJson) {
  const CommandResult r = Pdw("simulate " + kRef + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  // The printed result is the evaluation itself, field for field, not just its keys.
  const pdw::Config c = pdw::LoadConfig(kSrc + "/configs/reference.yaml");
  const pdw::Evaluation e = pdw::Evaluate(pdw::LoadGenome(kSrc + "/configs/genomes/reference.json", c), c);
  EXPECT_EQ(j, pdw::ToJson(e));
  EXPECT_EQ(pdw::EvaluationFromJson(j).steps, e.steps);
  EXPECT_EQ(j["death_reason"], "timeout");
  EXPECT_GT(j["steps"].get<int>(), 10) << "the reference walker walks";
}

TEST(SimulateCommand, BadInputIsExitCodeTwoWithOneLine) {
  const auto bad_config = TempFile("bad.yaml", "world:\n  slope_deg: 99\n");
  CommandResult r = Pdw("simulate --config " + bad_config.string() + " --genome " + kSrc + "/configs/genomes/reference.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.yaml:2: world.slope_deg: 99 is out of range [0, 45] degree"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;

  const auto bad_genome = TempFile("bad.json", "{\"genes\": {\"m_h\": 1}}");
  r = Pdw("simulate --config " + kSrc + "/configs/reference.yaml --genome " + bad_genome.string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("bad.json: genes.r_ini: missing"), std::string::npos) << r.out;

  r = Pdw("simulate --config " + kSrc + "/configs/reference.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--genome is required"), std::string::npos) << r.out;

  r = Pdw("simulate " + kRef + " --frobnicate");
  EXPECT_EQ(r.code, 2);
}

TEST(SimulateCommand, WritesATrajectoryOnlyWhenComplete) {
  const auto dir = TempFile("x", "").parent_path();
  const auto traj = dir / "walk.jsonl";
  std::filesystem::remove(traj);
  const CommandResult r = Pdw("simulate " + kRef + " --trajectory " + traj.string());
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(std::filesystem::exists(traj));
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << "left behind: " << e.path();
  }
}

TEST(Cli, HelpListsTheCommands) {
  const CommandResult r = Pdw("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* command : {"simulate", "evolve", "render", "report"}) {
    EXPECT_NE(r.out.find(command), std::string::npos) << command;
  }
  // Each command's help names its own options, and a command runs nothing when asked for help.
  const std::vector<std::pair<std::string, std::vector<std::string>>> options = {
      {"simulate", {"--config", "--genome", "--json", "--trajectory"}},
      {"evolve", {"--config", "--out", "--workers", "--resume"}},
      {"render", {"--run", "--genome", "--trajectory", "--out", "--camera"}},
      {"report", {"--out"}}};
  for (const auto& [command, flags] : options) {
    const CommandResult h = Pdw(command + " --help");
    EXPECT_EQ(h.code, 0) << command;
    for (const auto& flag : flags) EXPECT_NE(h.out.find(flag), std::string::npos) << command << " " << flag;
  }
  const CommandResult none = Pdw("");
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.out.find("pdw --help"), std::string::npos) << "a bare pdw points to its help";
}

}  // namespace
