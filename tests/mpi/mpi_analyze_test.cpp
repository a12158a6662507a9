// pdw analyze under mpirun: the robustness trials and the slope sweep's two halves run on the other
// ranks, and the output is byte for byte that of a threads-only analysis, for any number of ranks
// and threads. Every test runs the pdw binary as a user would, oversubscribed on this machine.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/command.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;
using pdw::testing_support::RunCommand;

namespace {

// NOTE: as in mpi_evolve_test.cpp: CI runs as root, and mpirun refuses root without both variables.
const bool kRootAllowed = [] {
  pdw::testing_support::AllowMpirunAsRoot();
  return true;
}();

fs::path Scratch() {
  static const fs::path d = pdw::testing_support::ScratchRoot("pdw_mpi_analyze_test");
  fs::create_directories(d);
  return d;
}

std::string Read(const fs::path& p) { return pdw::testing_support::ReadFile(p); }

std::string Mpirun(int ranks) { return std::string(PDW_MPIEXEC) + " --oversubscribe -np " + std::to_string(ranks) + " "; }

const std::string kReference = std::string(" --config ") + PDW_SOURCE_DIR + "/configs/reference.yaml --genome " +
                               PDW_SOURCE_DIR + "/configs/genomes/reference.json";

// Few samples (4 of each estimate: 2 pushes + 12 samples = 14 trials) and short walks: seconds a run.
constexpr int kTrials = 2 + 3 * 4;
const std::string kSmall = " --samples 4";

struct Analysis {
  int code = -1;
  std::string json;  ///< stdout: the --json object
  std::string log;   ///< stderr
};

/// `pdw analyze --json` (under `launcher`, or none), its stdout apart from its stderr.
Analysis Analyze(const std::string& launcher, int workers, const std::string& name) {
  const fs::path json = Scratch() / (name + ".json");
  const auto r = RunCommand("sh -c '" + launcher + PDW_BINARY + " analyze" + kReference + kSmall + " --json --workers " +
                            std::to_string(workers) + " > " + json.string() + "'");
  return {r.code, Read(json), r.out};
}

/// The "trials by rank: 1: 7, 2: 7" counts of the closing line, by rank (index 0 unused).
std::vector<int> TrialsByRank(const std::string& log, int ranks) {
  std::vector<int> counts(static_cast<std::size_t>(ranks), 0);
  const std::size_t at = log.find("trials by rank:");
  if (at == std::string::npos) return counts;
  std::stringstream line(log.substr(at + 15));
  for (int r = 1; r < ranks; ++r) {
    int rank = 0;
    char colon = 0, comma = 0;
    line >> rank >> colon >> counts[static_cast<std::size_t>(r)];
    if (r + 1 < ranks) line >> comma;
    EXPECT_EQ(rank, r) << log;
  }
  return counts;
}

/// The analysis every other one is held against: threads only, one thread (made once).
const Analysis& ThreadsReference() {
  static const Analysis a = [] {
    Analysis r = Analyze("", 1, "threads_w1");
    EXPECT_EQ(r.code, 0) << r.log;
    EXPECT_NE(r.json.find("\"robustness\": {"), std::string::npos) << r.json;
    return r;
  }();
  return a;
}

TEST(MpiAnalyze, SameJsonForOneTwoAndThreeRanksAndAnyWorkers) {
  const Analysis& want = ThreadsReference();
  ASSERT_EQ(want.code, 0);
  const Analysis two_threads = Analyze("", 2, "threads_w2");
  ASSERT_EQ(two_threads.code, 0) << two_threads.log;
  EXPECT_EQ(want.json, two_threads.json);
  for (const auto& [ranks, workers] : {std::pair{2, 1}, {3, 1}, {3, 2}}) {
    const std::string name = "np" + std::to_string(ranks) + "_w" + std::to_string(workers);
    const Analysis a = Analyze(Mpirun(ranks), workers, name);
    ASSERT_EQ(a.code, 0) << name << "\n" << a.log;
    EXPECT_EQ(want.json, a.json) << name;
    // The trials ran on the evaluating ranks, every one of them, each trial once.
    const std::vector<int> counts = TrialsByRank(a.log, ranks);
    int sum = 0;
    for (int r = 1; r < ranks; ++r) {
      EXPECT_GT(counts[static_cast<std::size_t>(r)], 0) << name << ": rank " << r << " ran no trial\n" << a.log;
      sum += counts[static_cast<std::size_t>(r)];
    }
    EXPECT_EQ(sum, kTrials) << name << "\n" << a.log;
  }
}

TEST(MpiAnalyze, TheSweepsHalvesRunOnTwoRanksToTheSameFiles) {
  // Slopes on both sides of the body's own 5 degrees, so that both halves have work.
  const std::string sweep = " --no-robustness --sweep slope=4.5:5.5:3 --workers 1 --out ";
  const fs::path threads = Scratch() / "sweep_threads", ranks = Scratch() / "sweep_np3";
  const auto t = RunCommand(std::string(PDW_BINARY) + " analyze" + kReference + sweep + threads.string());
  ASSERT_EQ(t.code, 0) << t.out;
  const auto m = RunCommand(Mpirun(3) + PDW_BINARY + " analyze" + kReference + sweep + ranks.string());
  ASSERT_EQ(m.code, 0) << m.out;
  const std::string csv = Read(threads / "bifurcation.csv");
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv, Read(ranks / "bifurcation.csv"));
  EXPECT_EQ(Read(threads / "analysis.json"), Read(ranks / "analysis.json"));
  // One half on each evaluating rank.
  const std::vector<int> counts = TrialsByRank(m.out, 3);
  EXPECT_EQ(counts[1], 1) << m.out;
  EXPECT_EQ(counts[2], 1) << m.out;
}

TEST(MpiAnalyze, BadInputIsRefusedOnceOnRankZero) {
  const auto r = RunCommand(Mpirun(3) + "-q " + PDW_BINARY + " analyze" + kReference + " --sweep slope=1:2 --out " +
                            (Scratch() / "bad").string());
  EXPECT_EQ(r.code, 2) << r.out;
  std::size_t n = 0;
  for (std::size_t at = r.out.find("pdw: "); at != std::string::npos; at = r.out.find("pdw: ", at + 1)) ++n;
  EXPECT_EQ(n, 1u) << r.out;
  EXPECT_NE(r.out.find("expected slope=A:B:N"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(Scratch() / "bad"));
}

}  // namespace
