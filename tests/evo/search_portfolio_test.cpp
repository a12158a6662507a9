// The portfolio (evo/portfolio_search.hpp): CMA-ES until its share of bodies is judged or its
// restarts are spent, then the GA. Each part is its own algorithm's run of the seed (CMA-ES keyed by
// the run's generations, the GA by its own from the hand-over); through pdw evolve the run gives the
// same files for 1 and 2 workers, stopped and resumed on either side of the hand-over, and after
// kill -9; a forged checkpoint and a config the portfolio cannot run are refused by name.

#include "evo/portfolio_search.hpp"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "evo/evolve_fixtures.hpp"
#include "evo/run_format.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ExpectSameRunAndCheckpoint;
using testing_support::ForgeCheckpoint;
using testing_support::ResumeRefusal;

// A tiny portfolio run. NOTE: CMA-ES's generations 0-2 are lambda 4 (12 bodies, the share), so
// the GA takes over at generation 3 and runs its generations 0-4 of 8 bodies, with restarts
// (restart_stall 2) so that its state in the checkpoint is not null.
constexpr const char* kRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 1}\n"
    "evolution: {algorithm: portfolio, population: 8, generations: 8, seed: 3, cmaes_population: 4,\n"
    "            portfolio_cmaes_bodies: 12, restart_stall: 2}\n";
constexpr int kHandOver = 3;

fs::path Root() { return testing_support::ScratchRoot("pdw_search_portfolio_test"); }
fs::path FreshDir(const std::string& name) { return testing_support::FreshDir(Root(), name); }
std::string Read(const fs::path& p) { return testing_support::ReadFile(p); }

const fs::path& ConfigFile() {
  static const fs::path p = [] {
    fs::create_directories(Root() / "configs");
    const fs::path f = Root() / "configs" / "portfolio.yaml";
    std::ofstream(f) << kRun;
    return f;
  }();
  return p;
}

Config PortfolioConfig() { return LoadConfig(ConfigFile().string()); }

/// A made-up fitness, no ODE: positive (the GA's SUS needs it) and highest where the genes sit 30%
/// into their ranges, so both parts have something to climb.
void FakeEvaluate(Population& pop, const Config& c) {
  for (Individual& ind : pop) {
    double f = 10.0;
    for (std::size_t i = 0; i < kGeneCount; ++i) {
      const GeneBounds& b = c.genes[i];
      if (b.evolve && b.max > b.min) f -= std::pow((ind.genome.values[i] - b.min) / (b.max - b.min) - 0.3, 2);
    }
    ind.result.fitness = f;
    ind.result.death = DeathReason::kTorsoContact;
    ind.evaluated = true;
  }
}

TEST(SearchPortfolio, IsCmaesUntilItsShareThenTheGasOwnRunOfTheSeed) {
  const Config c = PortfolioConfig();
  ValidateForPortfolio(c);
  PortfolioSearch portfolio(c);
  CmaesSearch cmaes(c);
  GaSearch ga(c);
  std::int64_t id = 0, cmaes_id = 0, ga_id = 1000;
  Population last, cmaes_last, ga_last;
  for (int g = 0; g < 8; ++g) {
    Population pop = portfolio.Ask(last, g, id);
    Population expected = g < kHandOver ? cmaes.Ask(cmaes_last, g, cmaes_id) : ga.Ask(ga_last, g - kHandOver, ga_id);
    ASSERT_EQ(pop.size(), expected.size()) << g;
    EXPECT_EQ(portfolio.ga_start().has_value(), g >= kHandOver) << g;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      EXPECT_EQ(pop[i].genome, expected[i].genome) << g << " " << i;
      EXPECT_EQ(pop[i].origin, expected[i].origin) << g << " " << i;
      EXPECT_EQ(pop[i].id, id - static_cast<std::int64_t>(pop.size() - i)) << "ids run on across the hand-over";
    }
    FakeEvaluate(pop, c);
    FakeEvaluate(expected, c);
    portfolio.Tell(pop, g);
    if (g < kHandOver) {
      cmaes.Tell(expected, g);
      cmaes_last = expected;
    } else {
      ga.Tell(expected, g - kHandOver);
      ga_last = expected;
    }
    last = pop;
  }
  EXPECT_EQ(*portfolio.ga_start(), kHandOver);
  EXPECT_EQ(portfolio.SaveState().at("ga"), ga.SaveState()) << "the GA's restart memory, in its own generations";
}

TEST(SearchPortfolio, HandsOverWhenCmaesHasSpentItsRestarts) {
  // No restarts and a run of 2 generations: CMA-ES is finished long before its share of 1,000.
  Config c = PortfolioConfig();
  c.evolution.cmaes_restarts = CmaesRestarts::kNone;
  c.evolution.cmaes_max_iter = 2;
  c.evolution.portfolio_cmaes_bodies = 1000;
  PortfolioSearch portfolio(c);
  std::int64_t id = 0;
  Population last;
  for (int g = 0; g < 3; ++g) {
    last = portfolio.Ask(last, g, id);
    EXPECT_EQ(last.front().origin, g < 2 ? Origin::kSample : Origin::kInitial) << g;
    FakeEvaluate(last, c);
    portfolio.Tell(last, g);
  }
  EXPECT_EQ(portfolio.ga_start(), 2);
}

EvolveOutcome RunTo(const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(PortfolioConfig(), {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

TEST(SearchPortfolio, IndividualsCsvHoldsSamplesThenTheGasLineage) {
  const fs::path d = FreshDir("lineage");
  ASSERT_EQ(RunTo(d, 2).stop_reason, "generations");
  const auto& cols = IndividualColumns();
  const std::size_t c_gen = ColumnIndex(cols, "generation"), c_id = ColumnIndex(cols, "id"),
                    c_origin = ColumnIndex(cols, "origin"), c_p1 = ColumnIndex(cols, "parent1");
  std::int64_t rows = 0, offspring = 0;
  ReadRunCsv((d / "individuals.csv").string(), cols, [&](const CsvRecord& r) {
    const int g = int(r.values[c_gen]);
    const std::string origin(OriginNames()[std::size_t(r.values[c_origin])]);
    EXPECT_EQ(std::int64_t(r.values[c_id]), rows) << "ids run on from 0";
    if (g < kHandOver) {
      EXPECT_EQ(origin, "sample") << rows;
    } else if (g == kHandOver) {
      EXPECT_EQ(origin, "initial") << rows;
    } else {
      EXPECT_NE(origin, "sample") << rows;
      // A GA parent is a body of the GA's previous generation, never a CMA-ES sample (an initial
      // row, a restart's fresh draw, has none).
      if (origin == "offspring") ++offspring;
      if (origin != "initial") {
        EXPECT_GE(std::int64_t(r.values[c_p1]), 12) << rows;
      }
    }
    ++rows;
  });
  EXPECT_EQ(rows, 12 + 5 * 8);
  EXPECT_GT(offspring, 0);
}

TEST(SearchPortfolio, SameFilesWithOneAndTwoWorkers) {
  const fs::path a = FreshDir("w1"), b = FreshDir("w2");
  RunTo(a, 1);
  RunTo(b, 2);
  ExpectSameRunAndCheckpoint(a, b);
}

TEST(SearchPortfolio, StoppedEitherSideOfTheHandOverAndResumedEqualsUninterrupted) {
  const fs::path whole = FreshDir("whole");
  RunTo(whole, 2);
  // Within CMA-ES, at its last generation (the next Ask hands over), at the GA's first, within the GA.
  for (int stop_after : {1, kHandOver - 1, kHandOver, kHandOver + 2}) {
    const fs::path split = FreshDir("split" + std::to_string(stop_after));
    EXPECT_TRUE(RunTo(split, 1, false, stop_after).interrupted);
    EXPECT_EQ(RunTo(split, 2, true).stop_reason, "generations");
    ExpectSameRunAndCheckpoint(whole, split);
  }
}

/// Starts pdw evolve on the run (with --resume once it has a checkpoint) and kills it with SIGKILL
/// as soon as its checkpoint holds generation `generation` or a later one: true when the run it
/// leaves is unfinished, i.e. the kill came mid-run.
bool KilledOnceAt(const fs::path& out, int generation) {
  std::vector<std::string> args{PDW_BINARY, "evolve", "--config", ConfigFile().string(), "--out", out.string(),
                                "--workers", "2"};
  if (fs::exists(out / "checkpoint.json")) args.push_back("--resume");
  const pid_t pid = testing_support::Spawn(args);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  nlohmann::json state;
  while (std::chrono::steady_clock::now() < deadline) {
    // NOTE: the checkpoint is replaced by a rename, so a read sees a whole one or the one before.
    if (fs::exists(out / "checkpoint.json")) {
      state = nlohmann::json::parse(Read(out / "checkpoint.json")).at("state");
      if (state.at("generation").get<int>() >= generation) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(pid, SIGKILL);
  testing_support::WaitStatus(pid);
  return !nlohmann::json::parse(Read(out / "checkpoint.json")).at("state").at("finished").get<bool>();
}

TEST(SearchPortfolio, KilledAndResumedEqualsUninterrupted) {
  const fs::path whole = FreshDir("kill_whole");
  RunTo(whole, 1);
  // Killed once CMA-ES's last generation is written (the resume hands over) and once the GA's
  // first is, then at moments anywhere.
  for (int at : {kHandOver - 1, kHandOver}) {
    const fs::path killed = FreshDir("kill_at" + std::to_string(at));
    EXPECT_TRUE(KilledOnceAt(killed, at)) << "the run ended before its kill at generation " << at;
    EXPECT_EQ(RunTo(killed, 2, true).stop_reason, "generations");
    ExpectSameRunAndCheckpoint(whole, killed);
  }
  const fs::path killed = FreshDir("kill_9");
  testing_support::EvolveKilledAt(PDW_BINARY, ConfigFile(), killed, {40, 120, 200, 280});
  EXPECT_EQ(RunTo(killed, 2, fs::exists(killed / "checkpoint.json")).stop_reason, "generations");
  ExpectSameRunAndCheckpoint(whole, killed);
}

TEST(SearchPortfolio, HandsOverOnResumeWhenCmaesWasFinished) {
  // CMA-ES without restarts ends after its 2nd generation (cmaes_max_iter 2): a run stopped there
  // holds a finished CMA-ES, and the resumed run hands over at once, as the run never stopped did.
  Config c = PortfolioConfig();
  c.evolution.cmaes_restarts = CmaesRestarts::kNone;
  c.evolution.cmaes_max_iter = 2;
  c.evolution.portfolio_cmaes_bodies = 1000;
  c.evolution.generations = 5;
  const fs::path whole = FreshDir("finished_whole"), split = FreshDir("finished_split");
  std::atomic<bool> never{false};
  ASSERT_EQ(Evolve(c, {whole.string(), 2, false}, never).stop_reason, "generations");
  std::atomic<bool> stop{false};
  EXPECT_TRUE(Evolve(c, {split.string(), 1, false}, stop, [&](const GenerationReport& r) {
                if (r.generation == 1) stop = true;
              }).interrupted);
  std::atomic<bool> go{false};
  EXPECT_EQ(Evolve(c, {split.string(), 2, true}, go).stop_reason, "generations");
  ExpectSameRunAndCheckpoint(whole, split);
  const nlohmann::json s = nlohmann::json::parse(Read(split / "checkpoint.json")).at("state");
  EXPECT_EQ(s.at("algorithm_state").at("portfolio").at("ga_start"), 2);
}

std::string ResumeError(const fs::path& dir) { return ResumeRefusal(PortfolioConfig(), dir); }

TEST(SearchPortfolio, ResumeRefusesAForgedState) {
  const fs::path d = FreshDir("forged");
  RunTo(d, 2, false, kHandOver + 1);
  const std::string cp = Read(d / "checkpoint.json");
  auto restore = [&] { std::ofstream(d / "checkpoint.json", std::ios::binary) << cp; };
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["portfolio"]["ga_start"] = kHandOver + 2; });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.portfolio.ga_start: 5 is after the checkpoint's generation 4"),
            std::string::npos);
  restore();
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["portfolio"]["ga_start"] = 1; });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.portfolio.ga_start: 1 does not fit next_id 28"), std::string::npos)
      << "the GA's 4 generations of 8 would begin at id -4";
  restore();
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["portfolio"]["ga"]["restarts"] = -1; });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.portfolio.ga"), std::string::npos);
  restore();
  ForgeCheckpoint(d, [](nlohmann::json& s) {
    auto& ind = s["algorithm_state"]["population"][0];
    ind["origin"] = "sample";
  });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.population[0].origin: a GA individual"), std::string::npos);
  restore();
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["population"].erase(0); });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.population: 7 individuals; the GA's population is 8"),
            std::string::npos);
  restore();
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm"] = "cmaes"; });
  EXPECT_NE(ResumeError(d).find("state.algorithm: 'cmaes' is not the config's evolution.algorithm portfolio"),
            std::string::npos);
  restore();
  EXPECT_EQ(ResumeError(d), "") << "the untouched checkpoint resumes";
  // Before the hand-over the state is CMA-ES's, and CMA-ES's checks apply.
  const fs::path early = FreshDir("forged_early");
  RunTo(early, 2, false, 1);
  ForgeCheckpoint(early, [](nlohmann::json& s) { s["algorithm_state"]["portfolio"]["cmaes"]["sigma"] = -1; });
  EXPECT_NE(ResumeError(early).find("state.algorithm_state.portfolio.cmaes.sigma: must be a finite number"),
            std::string::npos);
  // CMA-ES's state in a generation asked after its share of 12 was reached: that one was the GA's.
  const fs::path late = FreshDir("forged_late");
  RunTo(late, 2, false, 1);
  ForgeCheckpoint(late, [](nlohmann::json& s) { s["next_id"] = 16; });
  EXPECT_NE(ResumeError(late).find("state.algorithm_state.portfolio: CMA-ES's state at next_id 16, but its share of 12 "
                                   "bodies was reached before this generation"),
            std::string::npos)
      << ResumeError(late);

}

std::string ConfigError(const std::string& yaml) {
  try {
    ValidateForSearch(ParseConfig(yaml, "c.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SearchPortfolio, ConfigRulesNameTheFileLineAndKey) {
  EXPECT_EQ(ConfigError("evolution: {algorithm: portfolio, population: 8}\n"), "");
  EXPECT_NE(ConfigError("evolution:\n  algorithm: portfolio\n  population: 6\n")
                .find("c.yaml:3: evolution.population: 6 is not a multiple of 4"),
            std::string::npos)
      << "the GA's rule";
  EXPECT_NE(ConfigError("evolution:\n  algorithm: portfolio\n  cmaes_population: 1\n")
                .find("c.yaml:3: evolution.cmaes_population: 1 is too few"),
            std::string::npos)
      << "CMA-ES's rule";
  EXPECT_NE(ConfigError("evolution:\n  algorithm: portfolio\n  portfolio_cmaes_bodies: 0\n")
                .find("c.yaml:3: evolution.portfolio_cmaes_bodies: 0 is out of range [1, 1000000000]"),
            std::string::npos);
  EXPECT_NE(ConfigError("evolution:\n  algorithm: portfolio\n  population: 16\n  islands: 2\n")
                .find("c.yaml:4: evolution.islands: 2 islands"),
            std::string::npos);
}

TEST(SearchPortfolio, ItsShareIsWrittenToConfigYamlOnlyWhenNotTheDefault) {
  // The config.yaml (and config hash) of runs made before the key existed stay as they were, so
  // those runs still resume; a share that is set is written and read back.
  const Config defaults = Config::Defaults();
  EXPECT_EQ(ToYaml(defaults).find("portfolio_cmaes_bodies"), std::string::npos);
  const Config c = PortfolioConfig();
  EXPECT_NE(ToYaml(c).find("portfolio_cmaes_bodies: 12"), std::string::npos);
  EXPECT_EQ(ParseConfig(ToYaml(c), "c.yaml").evolution.portfolio_cmaes_bodies, 12);
}

}  // namespace
}  // namespace pdw
