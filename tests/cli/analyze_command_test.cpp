// pdw analyze as a user runs it: the reference walker certified, the runner not, bad input refused
// in one line with exit code 2, and no file it did not create overwritten.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/command.hpp"

namespace {

using pdw::testing_support::CommandResult;

CommandResult Pdw(const std::string& args) {
  return pdw::testing_support::RunCommand(std::string(PDW_BINARY) + " " + args);
}

const std::string kSrc = PDW_SOURCE_DIR;
const std::string kRef = "--config " + kSrc + "/configs/reference.yaml --genome " + kSrc + "/configs/genomes/reference.json";

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pdw_analyze_test_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool OneLine(const std::string& s) { return std::count(s.begin(), s.end(), '\n') == 1; }

// --half-step: the planar period-2 orbit of the runner search (a skip) is certified at the search's 1 ms
// step and gone at 0.5 ms (docs/search.md), so the two analyses must differ; were the flag to
// analyse at the same step, or not at all, this fails.
TEST(AnalyzeCommand, HalfTheTimeStepTellsAGaitOfTheStepGridFromOneOfTheBody) {
  const std::string body = "--config " + kSrc + "/tests/walker_analysis/data/planar_period2.yaml --genome " + kSrc +
                           "/tests/walker_analysis/data/planar_period2.json --no-robustness --half-step";
  const CommandResult r = Pdw("analyze " + body + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["certified"].get<bool>());
  EXPECT_EQ(j["fixed_point"]["period"], 2);
  ASSERT_TRUE(j.contains("half_step")) << r.out;
  const auto& h = j["half_step"];
  EXPECT_DOUBLE_EQ(h["time_step"].get<double>(), 0.0005);
  EXPECT_FALSE(h["certified"].get<bool>()) << h["verdict"];
  EXPECT_FALSE(h["fixed_point"]["converged"].get<bool>());
  EXPECT_EQ(h["robustness"], nullptr);
  EXPECT_FALSE(j.contains("quarter_step"));  // one halving asked, one made
  // The same, as text: the verdict at each step and what it means for the certificate.
  const CommandResult t = Pdw("analyze " + body);
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("at half the time step (0.0005 s): skip: no periodic orbit found"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("orbit: certified at the config's step only"), std::string::npos) << t.out;
}

// --quarter-step: body 7,372 of the paper setting's Froude-floor run (seed 3) is certified at 1 and
// 0.5 ms, but its life at 0.25 ms keeps to no cycle; the paper setting's walker keeps its orbit at
// all three steps (evolution.certify_quarter_step's cases in tests/refine). Would fail were the
// third analysis made at the half step again, or left out, or the orbit line not to read it.
TEST(AnalyzeCommand, AQuarterOfTheStepTellsAnOrbitOfTheBodyFromOneOfTheFinerGrid) {
  const CommandResult t = Pdw("analyze --config " + kSrc + "/configs/experiments/search_ga-staged-froude_paper.yaml --genome " +
                              kSrc + "/tests/refine/data/paper_froude_seed3_body7372.json --no-robustness --quarter-step");
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("at half the time step (0.0005 s): walk: a period-1 limit cycle, stable"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("at a quarter of the time step (0.00025 s): walk"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("orbit: certified at the config's step and at half of it only (at a quarter of the step the "
                       "life does not keep to the orbit)"),
            std::string::npos)
      << t.out;

  // The walker as text, and its analysis.json (--out writes the JSON that --json prints).
  const auto out = TempDir("quarter");
  const CommandResult w = Pdw("analyze --config " + kSrc + "/configs/experiments/search_ga-staged_paper.yaml --genome " + kSrc +
                              "/configs/genomes/paper_walker.json --no-robustness --quarter-step --out " + out.string());
  ASSERT_EQ(w.code, 0) << w.out;
  EXPECT_NE(w.out.find("orbit: certified at all three steps"), std::string::npos) << w.out;
  std::ifstream f(out / "analysis.json");
  const auto j = nlohmann::json::parse(f);
  ASSERT_TRUE(j.contains("quarter_step"));
  EXPECT_DOUBLE_EQ(j["quarter_step"]["time_step"].get<double>(), 0.00025);
  EXPECT_TRUE(j["quarter_step"]["certified"].get<bool>()) << j["quarter_step"]["verdict"];
  EXPECT_EQ(j["quarter_step"]["fixed_point"]["period"], j["fixed_point"]["period"]);
  EXPECT_EQ(j["quarter_step"]["robustness"], nullptr);
  EXPECT_DOUBLE_EQ(j["half_step"]["time_step"].get<double>(), 0.0005);
  // The orbit line's judgement is the JSON's too, for scripts.
  EXPECT_EQ(j.at("orbit"), "certified at all three steps");
}

TEST(AnalyzeCommand, TheReferenceWalkerIsACertifiedWalk) {
  const auto out = TempDir("ref");
  const CommandResult r = Pdw("analyze " + kRef + " --json --no-robustness --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["gait"]["class"], "walk") << j["gait"].dump();
  EXPECT_TRUE(j["certified"].get<bool>());
  EXPECT_TRUE(j["fixed_point"]["converged"].get<bool>());
  EXPECT_EQ(j["fixed_point"]["period"], 1);
  EXPECT_LT(j["floquet"]["max_abs"].get<double>(), 1.0);
  EXPECT_EQ(j["coordinates"].size(), j["fixed_point"]["state"].size());
  // The file holds what was printed.
  std::ifstream f(out / "analysis.json");
  EXPECT_EQ(nlohmann::json::parse(f), j);
  // And the figures were drawn, each with its data and script.
  for (const char* stem : {"phase_portrait", "return_map", "multipliers", "gait_diagram"}) {
    for (const char* ext : {".csv", ".gp", ".png", ".svg"}) {
      EXPECT_GT(std::filesystem::file_size(out / (std::string(stem) + ext)), 100u) << stem << ext;
    }
  }
  // A second run refuses to overwrite it.
  const CommandResult again = Pdw("analyze " + kRef + " --no-robustness --out " + out.string());
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.out.find("analysis.json"), std::string::npos) << again.out;
  EXPECT_TRUE(OneLine(again.out)) << again.out;
}

TEST(AnalyzeCommand, ABodysNameNeverBecomesGnuplotCode) {
  // The genome file's name is every figure's title; gnuplot would run a system() call in it.
  const auto out = TempDir("hostile");
  const auto genome = out.parent_path() / "x'; system('touch PWNED'); '.json";
  std::filesystem::copy_file(kSrc + "/configs/genomes/reference.json", genome,
                             std::filesystem::copy_options::overwrite_existing);
  const CommandResult r = Pdw("analyze --config " + kSrc + "/configs/reference.yaml --genome \"" + genome.string() +
                              "\" --no-robustness --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out / "PWNED"));
  EXPECT_TRUE(std::filesystem::exists(out / "multipliers.png"));
}

TEST(AnalyzeCommand, TheRunnerIsSaidPlainlyNotToRun) {
  const CommandResult r = Pdw("analyze --config " + kSrc + "/configs/runner.yaml --genome " + kSrc +
                              "/configs/genomes/runner.json --no-robustness --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["gait"]["class"], "run");
  EXPECT_FALSE(j["certified"].get<bool>());
  EXPECT_EQ(j["verdict"].get<std::string>().rfind(j["gait"]["class"].get<std::string>() + ":", 0), 0u) << j["verdict"];
}

// --base: a body that runs three clean strides and falls (the planar MAP-Elites search's body 938)
// has a running orbit near its first touchdown and none near its last, where the default base
// starts Newton on a stride that falls. Would fail were --base not passed to the analysis, or
// counted from the other end.
TEST(AnalyzeCommand, ANewtonBaseEarlyInAShortLifeFindsItsRunningOrbit) {
  const std::string body = "--config " + kSrc + "/tests/walker_analysis/data/planar_runner_transient.yaml --genome " +
                           kSrc + "/tests/walker_analysis/data/planar_runner_transient.json --no-robustness --json";
  const CommandResult last = Pdw("analyze " + body);
  ASSERT_EQ(last.code, 0) << last.out;
  const auto l = nlohmann::json::parse(last.out);
  EXPECT_EQ(l["gait"]["class"], "run");
  EXPECT_FALSE(l["fixed_point"]["converged"].get<bool>());
  const CommandResult first = Pdw("analyze " + body + " --base 0");
  ASSERT_EQ(first.code, 0) << first.out;
  const auto f = nlohmann::json::parse(first.out);
  ASSERT_TRUE(f["fixed_point"]["converged"].get<bool>()) << f["verdict"];
  EXPECT_EQ(f["fixed_point"]["period"], 1);
  EXPECT_LT(f["fixed_point"]["residual"].get<double>(), 1e-9);
  EXPECT_GT(f["floquet"]["max_abs"].get<double>(), 1.0) << "measured 5.31: an unstable run";
  EXPECT_FALSE(f["certified"].get<bool>());
  EXPECT_EQ(f["touchdowns"], l["touchdowns"]) << "the same life, analysed from another of its touchdowns";
}

TEST(AnalyzeCommand, BadInputIsOneLineAndExitCodeTwo) {
  const auto out = TempDir("bad");
  struct Case { std::string args, says; };
  const Case cases[] = {
      {"analyze " + kRef + " --sweep slope=1:2:3", "--sweep: needs --out"},
      {"analyze " + kRef + " --out " + out.string() + " --sweep slope=1:99:3", "--sweep: expected slope=A:B:N"},
      {"analyze " + kRef + " --out " + out.string() + " --sweep tilt=1:2:3", "--sweep: expected slope=A:B:N"},
      {"analyze " + kRef + " --out " + out.string() + " --sweep slope=1:2:1", "--sweep: expected slope=A:B:N"},
      // A gene is swept within its physical limits, named with its unit; a length is not swept at all.
      {"analyze " + kRef + " --out " + out.string() + " --sweep kappa_hip=-1:2:3",
       "--sweep: expected kappa_hip=A:B:N (N m degree^-1, 0 <= A < B <= "},
      {"analyze " + kRef + " --out " + out.string() + " --sweep l_l1=0.3:0.4:3", "GENE one of m_h, m_l1"},
      {"analyze " + kRef + " --base 100001", "--base: 100001 is out of range [-100000, 100000]"},
      {"analyze " + kRef + " --run " + out.string(), "give --genome with --config, or --run"},
      {"analyze --genome " + kSrc + "/configs/genomes/reference.json", "--genome and --config go together"},
      {"analyze " + kRef + " --generation 3", "--generation: needs --run"},
      {"analyze --run " + out.string(), "config.yaml"},
      {"analyze " + kRef + " --samples 0", "--samples"},
      {"analyze " + kRef + " --push-phase 1", "--push-phase: 1 is out of range [0, 1)"},
      {"analyze " + kRef + " --push-phase -0.25", "--push-phase"},
      {"analyze " + kRef + " --push-phase nan", "--push-phase"},
  };
  for (const Case& c : cases) {
    const CommandResult r = Pdw(c.args);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << c.args << "\n" << r.out;
    EXPECT_TRUE(OneLine(r.out)) << c.args << "\n" << r.out;
  }
  EXPECT_TRUE(std::filesystem::is_empty(out)) << "a refused command wrote nothing";
}

}  // namespace
