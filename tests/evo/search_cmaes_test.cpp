// CMA-ES through pdw: the adapter's mapping into the genes' ranges and its one sign flip, the run
// directory's lineage columns, the same files for 1 and 2 workers, a stopped and resumed run equal
// to one never stopped, kill -9 of pdw evolve then --resume, and the rules of a CMA-ES config.

#include "evo/cmaes_search.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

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

// A tiny CMA-ES run. NOTE: cmaes_max_iter 3 ends every CMA-ES run after three generations, so these
// eight generations cross two BIPOP restarts of both regimes and generations of different sizes
// (lambda 4 for generations 0-2, 4 to 8 for 3-5, 8 for 6-7), and a stop within a run leaves state
// (paths, covariance) that the next generations of that run depend on.
constexpr const char* kCmaesRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 1}\n"
    "evolution: {algorithm: cmaes, generations: 8, seed: 3, cmaes_population: 4, cmaes_max_iter: 3}\n";

fs::path Root() { return testing_support::ScratchRoot("pdw_search_cmaes_test"); }
fs::path FreshDir(const std::string& name) { return testing_support::FreshDir(Root(), name); }
std::string Read(const fs::path& p) { return testing_support::ReadFile(p); }

const fs::path& ConfigFile() {
  static const fs::path p = [] {
    fs::create_directories(Root() / "configs");
    const fs::path f = Root() / "configs" / "cmaes.yaml";
    std::ofstream(f) << kCmaesRun;
    return f;
  }();
  return p;
}

Config CmaesConfig() { return LoadConfig(ConfigFile().string()); }

EvolveOutcome RunTo(const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(CmaesConfig(), {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

struct Row {
  int generation = 0;
  std::int64_t id = 0, parent1 = 0, parent2 = 0;
  std::string origin;
};

std::vector<Row> Rows(const fs::path& dir) {
  std::vector<Row> rows;
  const auto& cols = IndividualColumns();
  const std::size_t c_gen = ColumnIndex(cols, "generation"), c_id = ColumnIndex(cols, "id"),
                    c_origin = ColumnIndex(cols, "origin"), c_p1 = ColumnIndex(cols, "parent1"),
                    c_p2 = ColumnIndex(cols, "parent2");
  ReadRunCsv((dir / "individuals.csv").string(), cols, [&](const CsvRecord& r) {
    rows.push_back({int(r.values[c_gen]), std::int64_t(r.values[c_id]), std::int64_t(r.values[c_p1]),
                    std::int64_t(r.values[c_p2]), std::string(OriginNames()[std::size_t(r.values[c_origin])])});
  });
  return rows;
}

TEST(SearchCmaes, MaximisesFitnessInTheGenesRanges) {
  // A fake evaluation, no ODE: fitness is highest where every searched gene sits 30% into its
  // range. Had the sign not been flipped (or flipped twice), CMA-ES would run away from it.
  Config c = Config::Defaults();
  c.evolution.algorithm = SearchAlgorithm::kCmaes;
  c.evolution.cmaes_restarts = CmaesRestarts::kNone;
  ValidateForCmaes(c);
  CmaesSearch search(c);
  auto fraction = [&](const Individual& ind, std::size_t g) {
    return (ind.genome.values[g] - c.genes[g].min) / (c.genes[g].max - c.genes[g].min);
  };
  std::int64_t next_id = 0;
  Population pop;
  for (int g = 0; g < 300 && !search.Finished(); ++g) {
    pop = search.Ask(pop, g, next_id);
    for (Individual& ind : pop) {
      double f = 0;
      for (std::size_t i = 0; i < kGeneCount; ++i) {
        const GeneBounds& b = c.genes[i];
        if (b.evolve) {
          ASSERT_GE(ind.genome.values[i], b.min);
          ASSERT_LE(ind.genome.values[i], b.max);
          f -= std::pow(fraction(ind, i) - 0.3, 2);
        } else {
          ASSERT_EQ(ind.genome.values[i], b.fixed) << kGenes[i].name;
        }
      }
      ind.result.fitness = f;
      ind.evaluated = true;
    }
    search.Tell(pop, g);
  }
  ASSERT_FALSE(pop.empty());
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (c.genes[i].evolve) {
      EXPECT_NEAR(fraction(pop[0], i), 0.3, 1e-3) << kGenes[i].name;
    }
  }
}

TEST(SearchCmaes, IndividualsCsvHoldsTheRestartAndTheSampleIndex) {
  const fs::path d = FreshDir("lineage");
  const EvolveOutcome r = RunTo(d, 2);
  ASSERT_EQ(r.stop_reason, "generations");
  const std::vector<Row> rows = Rows(d);
  ASSERT_FALSE(rows.empty());
  int generation = -1;
  std::int64_t k = 0, run = 0, lambda_changes = 0, previous_lambda = -1, in_generation = 0;
  for (std::size_t i = 0; i <= rows.size(); ++i) {
    if (i == rows.size() || rows[i].generation != generation) {
      if (generation >= 0 && in_generation != previous_lambda) ++lambda_changes;
      previous_lambda = generation >= 0 ? in_generation : previous_lambda;
      if (i == rows.size()) break;
      EXPECT_EQ(rows[i].generation, generation + 1);
      generation = rows[i].generation;
      k = 0;
      in_generation = 0;
    }
    const Row& row = rows[i];
    EXPECT_EQ(row.id, std::int64_t(i));
    EXPECT_EQ(row.origin, "sample");
    EXPECT_EQ(row.parent2, k++) << "sample index within the generation";
    EXPECT_GE(row.parent1, run) << "the run (restart) number never decreases";
    run = row.parent1;
    ++in_generation;
  }
  EXPECT_EQ(generation, 7);
  EXPECT_EQ(run, 2) << "the config is meant to cross two restarts";
  EXPECT_GT(lambda_changes, 1) << "and generations of different sizes";
}

TEST(SearchCmaes, SameFilesWithOneAndTwoWorkers) {
  const fs::path a = FreshDir("w1"), b = FreshDir("w2");
  RunTo(a, 1);
  RunTo(b, 2);
  ExpectSameRunAndCheckpoint(a, b);
}

TEST(SearchCmaes, StoppedAtAGenerationBoundaryAndResumedEqualsUninterrupted) {
  const fs::path whole = FreshDir("whole");
  RunTo(whole, 2);
  // Within the first run, on the first generation of a restart, and within the second run.
  for (int stop_after : {0, 3, 4}) {
    const fs::path split = FreshDir("split" + std::to_string(stop_after));
    EXPECT_TRUE(RunTo(split, 1, false, stop_after).interrupted);
    const EvolveOutcome rest = RunTo(split, 2, true);
    EXPECT_EQ(rest.stop_reason, "generations");
    ExpectSameRunAndCheckpoint(whole, split);
  }
}

TEST(SearchCmaes, KilledAndResumedEqualsUninterrupted) {
  const fs::path whole = FreshDir("kill_whole"), killed = FreshDir("kill_9");
  RunTo(whole, 1);
  testing_support::EvolveKilledAt(PDW_BINARY, ConfigFile(), killed, {40, 120, 200, 280});
  const EvolveOutcome rest = RunTo(killed, 2, fs::exists(killed / "checkpoint.json"));
  EXPECT_TRUE(rest.stop_reason == "generations") << rest.stop_reason;
  ExpectSameRunAndCheckpoint(whole, killed);
}

std::string ResumeError(const fs::path& dir) { return ResumeRefusal(CmaesConfig(), dir); }

TEST(SearchCmaes, ResumeRefusesAForgedState) {
  const fs::path d = FreshDir("forged");
  RunTo(d, 2, false, 4);
  const std::string cp = Read(d / "checkpoint.json");
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["cmaes"]["sigma"] = -1; });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.cmaes.sigma: must be a finite number"), std::string::npos);
  std::ofstream(d / "checkpoint.json", std::ios::binary) << cp;
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm_state"]["population"][0]["id"] = 0; });
  EXPECT_NE(ResumeError(d).find("state.algorithm_state.population[0].id"), std::string::npos);
  std::ofstream(d / "checkpoint.json", std::ios::binary) << cp;
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["algorithm"] = "ga"; });
  EXPECT_NE(ResumeError(d).find("state.algorithm: 'ga' is not the config's evolution.algorithm cmaes"), std::string::npos);
  std::ofstream(d / "checkpoint.json", std::ios::binary) << cp;
  ForgeCheckpoint(d, [](nlohmann::json& s) { s["next_id"] = s["next_id"].get<int>() + 1; });
  EXPECT_NE(ResumeError(d), "");
  std::ofstream(d / "checkpoint.json", std::ios::binary) << cp;
  EXPECT_EQ(ResumeError(d), "") << "the untouched checkpoint resumes";
}

std::string ConfigError(const std::string& yaml) {
  try {
    ValidateForCmaes(ParseConfig(yaml, "c.yaml"));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SearchCmaes, ConfigRulesNameTheFileLineAndKey) {
  EXPECT_EQ(ConfigError("evolution: {algorithm: cmaes, population: 6}\n"), "") << "P need not be a multiple of 4";
  EXPECT_NE(ConfigError("evolution:\n  algorithm: cmaes\n  cmaes_population: 1\n")
                .find("c.yaml:3: evolution.cmaes_population: 1 is too few"),
            std::string::npos);
  EXPECT_NE(ConfigError("evolution: {cmaes_sigma0: 0}\n").find("evolution.cmaes_sigma0: 0 is out of range [1e-06, 1]"),
            std::string::npos);
  EXPECT_NE(ConfigError("evolution: {cmaes_restarts: sometimes}\n").find("is not one of: none, ipop, bipop"),
            std::string::npos);
  std::string all_fixed = "evolution: {algorithm: cmaes}\ngenes:\n";
  for (const GeneInfo& g : kGenes) {
    if (g.table_one) all_fixed += "  " + std::string(g.name) + ": {fixed: " + std::to_string(g.min) + "}\n";
  }
  EXPECT_NE(ConfigError(all_fixed).find("genes: no gene evolves over a range wider than a point"), std::string::npos);
}

}  // namespace
}  // namespace pdw
