#include "evo/evolution.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ExpectSameRun;
using testing_support::ReadFile;

constexpr const char* kSmallRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 2}\n"
    "evolution: {population: 16, generations: 6, seed: 5}\n";

Config Small() { return ParseConfig(kSmallRun, "small.yaml"); }

fs::path FreshDir(const std::string& name) {
  return testing_support::FreshDir(testing_support::ScratchRoot("pdw_evo_test"), name);
}

EvolveOutcome RunTo(const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(Small(), {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

TEST(Evolution, WritesEveryGenerationWithStableColumns) {
  const fs::path d = FreshDir("columns");
  const EvolveOutcome r = RunTo(d, 1);
  EXPECT_EQ(r.stop_reason, "generations");
  std::stringstream ind(ReadFile(d / "individuals.csv"));
  std::string header;
  std::getline(ind, header);
  EXPECT_EQ(header.rfind("generation,id,origin,parent1,parent2,r_ini,", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(ind, line);) ++rows;
  EXPECT_EQ(rows, 16 * 6);
  std::stringstream gen(ReadFile(d / "generations.csv"));
  int gens = -1;
  for (std::string line; std::getline(gen, line);) ++gens;
  EXPECT_EQ(gens, 6);
  EXPECT_TRUE(fs::exists(d / "champion.json"));
  EXPECT_TRUE(fs::exists(d / "checkpoint.json"));
}

TEST(Evolution, SameSeedSameFilesWithOneAndTwoWorkers) {
  const fs::path a = FreshDir("w1"), b = FreshDir("w2");
  RunTo(a, 1);
  RunTo(b, 2);
  ExpectSameRun(a, b);
}

TEST(Evolution, SurvivorsAreNotSimulatedAgain) {
  const fs::path d = FreshDir("reuse");
  RunTo(d, 2);
  std::stringstream gen(ReadFile(d / "generations.csv"));
  std::string line;
  std::getline(gen, line);
  std::getline(gen, line);  // generation 0: all evaluated
  EXPECT_EQ(line.rfind("0,16,0,", 0), 0u) << line;
  while (std::getline(gen, line)) {
    std::stringstream f(line);
    std::string g, evaluated, reused;
    std::getline(f, g, ',');
    std::getline(f, evaluated, ',');
    std::getline(f, reused, ',');
    EXPECT_GE(std::stoi(reused), 8) << line;  // the P/2 survivors at least
    EXPECT_EQ(std::stoi(evaluated) + std::stoi(reused), 16) << line;
  }
}

TEST(Evolution, InterruptedAndResumedEqualsUninterrupted) {
  const fs::path whole = FreshDir("whole"), split = FreshDir("split");
  RunTo(whole, 2);
  const EvolveOutcome first = RunTo(split, 1, false, /*stop_after*/ 2);
  EXPECT_TRUE(first.interrupted);
  const EvolveOutcome rest = RunTo(split, 2, true);
  EXPECT_EQ(rest.stop_reason, "generations");
  ExpectSameRun(whole, split);
  // Resuming a finished run changes nothing.
  const std::string before = ReadFile(split / "individuals.csv");
  EXPECT_TRUE(RunTo(split, 1, true).already_finished);
  EXPECT_EQ(ReadFile(split / "individuals.csv"), before);
}

TEST(Evolution, AResumedRunReportsWhereThisProcessStarted) {
  const fs::path dir = FreshDir("report_start");
  std::atomic<bool> stop{false};
  std::int64_t bodies_at_stop = -1;
  Evolve(Small(), {dir.string(), 1, false}, stop, [&](const GenerationReport& r) {
    EXPECT_EQ(r.first_generation, 0);
    EXPECT_EQ(r.first_bodies, 0);
    if (r.generation == 2) {
      bodies_at_stop = r.bodies;
      stop = true;
    }
  });
  ASSERT_GT(bodies_at_stop, 0);
  std::atomic<bool> go{false};
  std::vector<GenerationReport> reports;
  Evolve(Small(), {dir.string(), 1, true}, go, [&](const GenerationReport& r) { reports.push_back(r); });
  ASSERT_FALSE(reports.empty());
  EXPECT_EQ(reports.front().generation, 3);
  for (const GenerationReport& r : reports) {
    EXPECT_EQ(r.first_generation, 3);
    EXPECT_EQ(r.first_bodies, bodies_at_stop);
  }
}

GenerationReport Report(int generation, int generations, double elapsed, int first_generation = 0) {
  GenerationReport r;
  r.generation = generation;
  r.generations = generations;
  r.elapsed = elapsed;
  r.first_generation = first_generation;
  return r;
}

TEST(Evolution, SecondsLeftComesFromThePartThisProcessDid) {
  // Half of 10 generations in 10 s: 10 s left.
  EXPECT_NEAR(SecondsLeft(Report(4, 10, 10.0)), 10.0, 1e-9);
  // Resumed after generation 4: generations 5 to 7 took 6 s, 2 s each, and 2 are left.
  EXPECT_NEAR(SecondsLeft(Report(7, 10, 6.0, 5)), 4.0, 1e-9);
  // The last generation: nothing left.
  EXPECT_DOUBLE_EQ(SecondsLeft(Report(9, 10, 6.0, 5)), 0.0);
  // The budget ends the run first: a quarter of 1,000 bodies in 5 s, 15 s left; resumed at 200
  // bodies, the 50 bodies of this process took the 5 s, so 75 s are left.
  GenerationReport b = Report(2, 100000, 5.0);
  b.bodies = 250;
  b.max_bodies = 1000;
  EXPECT_DOUBLE_EQ(RunPartDone(b, 3, 250), 0.25);
  EXPECT_NEAR(SecondsLeft(b), 15.0, 1e-9);
  b.first_generation = 2;
  b.first_bodies = 200;
  EXPECT_NEAR(SecondsLeft(b), 75.0, 1e-9);
  // Past the budget (the last generation overshoots it) the part is 1, never more.
  b.bodies = 1013;
  EXPECT_DOUBLE_EQ(RunPartDone(b, 3, b.bodies), 1.0);
  EXPECT_DOUBLE_EQ(SecondsLeft(b), 0.0);
}

TEST(Evolution, KilledAtAnyMomentResumesToTheSameRun) {
  const fs::path whole = FreshDir("kill_whole"), killed = FreshDir("kill_9");
  RunTo(whole, 1);
  fs::create_directories(killed.parent_path());
  const fs::path cfg = killed.parent_path() / "small.yaml";
  std::ofstream(cfg) << kSmallRun;
  // Kill -9 at several moments of the run, resuming each time.
  testing_support::EvolveKilledAt(PDW_BINARY, cfg, killed, {30, 90, 150, 210});
  std::atomic<bool> stop{false};
  Evolve(Small(), {killed.string(), 1, /*resume*/ true}, stop);
  ExpectSameRun(whole, killed);
}

TEST(Evolution, ARunKilledBeforeItsFirstCheckpointStartsAfresh) {
  const fs::path whole = FreshDir("fresh_whole"), early = FreshDir("fresh_early");
  RunTo(whole, 1);
  // What a kill during generation 0 leaves: pdw's mark, the config, the CSV headers, part of a row,
  // a temporary.
  fs::create_directories(early);
  std::ofstream(early / ".pdw-run") << "pid 1\n";
  std::ofstream(early / "config.yaml") << "junk";
  std::ofstream(early / "champion.json.tmp.77") << "{";
  std::ofstream(early / "individuals.csv") << IndividualsHeader() << "0,0,initial,-1,-1,0.1";
  EXPECT_FALSE(RunTo(early, 2, /*resume*/ true).interrupted);
  ExpectSameRun(whole, early);
  EXPECT_FALSE(fs::exists(early / "champion.json.tmp.77"));
}

TEST(Evolution, RefusesToOverwriteOrResumeAgainstAnotherConfig) {
  const fs::path d = FreshDir("refuse");
  RunTo(d, 1, false, 1);
  EXPECT_THROW(RunTo(d, 1), InputError);  // a run is already there
  Config other = Small();
  other.world.slope_deg = 12;
  std::atomic<bool> stop{false};
  try {
    Evolve(other, {d.string(), 1, true}, stop);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("differs from the run's own config"), std::string::npos) << e.what();
  }
}

TEST(Evolution, RefusesADamagedCheckpointAndTouchesNothing) {
  const fs::path d = FreshDir("damaged");
  RunTo(d, 1, false, 1);
  std::string cp = ReadFile(d / "checkpoint.json");
  cp[cp.size() / 2] = cp[cp.size() / 2] == '1' ? '2' : '1';
  std::ofstream(d / "checkpoint.json") << cp;
  const std::string before = ReadFile(d / "individuals.csv");
  try {
    RunTo(d, 1, true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damaged checkpoint"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReadFile(d / "individuals.csv"), before);
}


// evolution.max_evaluations, the budget that lets algorithms be compared: every algorithm stops after
// the generation that brings the bodies asked for (ids) to the budget, not before and not one
// generation later, and a run stopped on the way and resumed stops at the same place.
struct BudgetCase {
  const char* name;
  const char* yaml;
  std::int64_t budget;
};

class EvaluationBudget : public testing::TestWithParam<BudgetCase> {};

EvolveOutcome RunBudget(const BudgetCase& c, const fs::path& dir, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  const Config config = ParseConfig(c.yaml, std::string(c.name) + ".yaml");
  return Evolve(config, {dir.string(), 1, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

TEST_P(EvaluationBudget, StopsAfterTheGenerationThatSpendsIt) {
  const BudgetCase& c = GetParam();
  const fs::path whole = FreshDir(std::string("budget_") + c.name);
  const EvolveOutcome r = RunBudget(c, whole);
  EXPECT_EQ(r.stop_reason, "max_evaluations");
  EXPECT_TRUE(r.state.finished);
  // Spent, and by less than the last generation: the generation before had not reached it.
  EXPECT_GE(r.state.next_id, c.budget);
  EXPECT_LT(r.state.next_id - static_cast<std::int64_t>(r.state.population.size()), c.budget);
  // The rows on disk are the ids given.
  std::ifstream in(whole / "individuals.csv");
  std::string line;
  std::int64_t rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, r.state.next_id);

  // Stopped after generation 1 and resumed: the same run, the same stop.
  const fs::path split = FreshDir(std::string("budget_split_") + c.name);
  EXPECT_TRUE(RunBudget(c, split, false, /*stop_after*/ 1).interrupted);
  EXPECT_EQ(RunBudget(c, split, true).stop_reason, "max_evaluations");
  ExpectSameRun(whole, split);
  EXPECT_TRUE(RunBudget(c, split, true).already_finished);
}

// NOTE: the budgets fall inside a generation (GA and MAP-Elites: 8 per generation; CMA-ES: lambda 4,
// then restarts of other sizes), so stopping one generation early or late fails the test; generations
// is far beyond them, so only the budget can stop these runs.
INSTANTIATE_TEST_SUITE_P(
    AllAlgorithms, EvaluationBudget,
    testing::Values(
        BudgetCase{"ga",
                   "world: {slope_deg: 10}\nsimulation: {max_time: 1}\n"
                   "evolution: {population: 8, generations: 100, seed: 5, max_evaluations: 30}\n",
                   30},
        BudgetCase{"cmaes",
                   "world: {slope_deg: 10}\nsimulation: {max_time: 1}\n"
                   "evolution: {algorithm: cmaes, generations: 100, seed: 3, cmaes_population: 4, "
                   "cmaes_max_iter: 3, max_evaluations: 27}\n",
                   27},
        BudgetCase{"map_elites",
                   "world: {slope_deg: 10}\nsimulation: {max_time: 1}\n"
                   "evolution: {algorithm: map_elites, population: 8, generations: 100, seed: 5, "
                   "max_evaluations: 35, map_elites: {x_bins: 5, y_bins: 5, initial_batches: 2}}\n",
                   35}),
    [](const testing::TestParamInfo<BudgetCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace pdw
