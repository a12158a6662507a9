// GA islands (evolution.islands, evo/ga_search.hpp): K GAs side by side in one population. Each
// island breeds only from itself with streams of its own, generation 0 is the single population's
// draw, a stalled island restarts alone while one that creeps keeps its line, and a run with islands
// and restarts gives the same files with 1 and 2 workers and resumed.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "evo/ga_search.hpp"
#include "evo/search_algorithm.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

constexpr const char* kRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 2}\n"
    "evolution: {population: 16, generations: 10, seed: 5, islands: 2}\n";

/// Fitnesses made up per slot, so the test decides which island progresses: island 0's best rises
/// 10% a generation, island 1's stays flat.
void FakeEvaluate(Population& pop, int generation) {
  const std::size_t half = pop.size() / 2;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    pop[i].result.fitness = i < half ? 1.0 + 0.1 * generation + 0.01 * static_cast<double>(i) : 1.0 + 0.01 * static_cast<double>(i - half);
    pop[i].result.death = DeathReason::kTorsoContact;
    pop[i].evaluated = true;
  }
}

Population Slots(const Population& pop, std::size_t first, std::size_t count) {
  return Population(pop.begin() + static_cast<std::ptrdiff_t>(first), pop.begin() + static_cast<std::ptrdiff_t>(first + count));
}

TEST(GaIslands, GenerationZeroIsTheSinglePopulationsDraw) {
  const Config c = ParseConfig(kRun, "islands.yaml");
  Config one = c;
  one.evolution.islands = 1;
  std::int64_t a = 0, b = 0;
  GaSearch islands(c);
  const Population split = islands.Ask({}, 0, a);
  const Population whole = InitialPopulation(one, b);
  ASSERT_EQ(split.size(), whole.size());
  for (std::size_t i = 0; i < split.size(); ++i) {
    EXPECT_EQ(split[i].id, static_cast<std::int64_t>(i));
    EXPECT_EQ(split[i].genome, whole[i].genome) << i;
  }
}

TEST(GaIslands, EachIslandBreedsOnlyFromItselfWithItsOwnStreams) {
  const Config c = ParseConfig(kRun, "islands.yaml");
  GaSearch ga(c);
  std::int64_t next_id = 0;
  Population last = ga.Ask({}, 0, next_id);
  FakeEvaluate(last, 0);
  ga.Tell(last, 0);
  const std::int64_t first_id = next_id;
  const Population next = ga.Ask(last, 1, next_id);
  ASSERT_EQ(next.size(), 16u);
  for (int k = 0; k < 2; ++k) {
    // The island is exactly NextGeneration of its own 8 slots, under its own number.
    std::int64_t id = first_id + 8 * k;
    const Population expected = NextGeneration(Slots(last, 8 * k, 8), c, 1, id, k);
    for (std::size_t i = 0; i < 8; ++i) {
      const Individual& ind = next[8 * k + i];
      EXPECT_EQ(ind.id, first_id + 8 * k + static_cast<std::int64_t>(i));
      EXPECT_EQ(ind.genome, expected[i].genome) << k << " " << i;
      // No migration: every parent is one of the island's own slots of the last generation.
      for (std::int64_t p : {ind.parent1, ind.parent2}) {
        if (p < 0) continue;
        EXPECT_GE(p, 8 * k);
        EXPECT_LT(p, 8 * k + 8);
      }
    }
  }
  // Every parent the same body: selection and pairing then choose nothing, and the islands'
  // offspring can differ only by their variation streams, which must be keyed by the island.
  Population same = last;
  for (Individual& ind : same) {
    ind.genome = last[0].genome;
    ind.result = last[0].result;
  }
  std::int64_t id0 = 0, id1 = 0;
  const Population from0 = NextGeneration(Slots(same, 0, 8), c, 1, id0, 0);
  const Population from1 = NextGeneration(Slots(same, 8, 8), c, 1, id1, 1);
  int differ = 0;
  for (std::size_t i = 4; i < 8; ++i) differ += from0[i].genome != from1[i].genome;
  EXPECT_GT(differ, 0);
}

TEST(GaIslands, AStalledIslandRestartsAloneAndTheOtherKeepsItsLine) {
  Config c = ParseConfig(kRun, "islands.yaml");
  c.evolution.restart_stall = 2;
  GaSearch ga(c);
  std::int64_t next_id = 0;
  Population last;
  int restarted_at = -1;
  for (int g = 0; g < 6; ++g) {
    const std::int64_t first_id = next_id;
    Population pop = ga.Ask(last, g, next_id);
    if (g > 0) {
      // Island 0 rises 10% a generation: never a fresh draw.
      for (std::size_t i = 0; i < 8; ++i) EXPECT_NE(pop[i].origin, Origin::kInitial) << g;
      if (pop[8].origin == Origin::kInitial && restarted_at < 0) {
        restarted_at = g;
        std::int64_t id = first_id + 8;
        const Population fresh = FreshPopulation(c, g, id, 1);
        for (std::size_t i = 0; i < 8; ++i) {
          EXPECT_EQ(pop[8 + i].origin, Origin::kInitial);
          EXPECT_EQ(pop[8 + i].genome, fresh[i].genome);
        }
      }
    }
    FakeEvaluate(pop, g);
    ga.Tell(pop, g);
    last = pop;
  }
  // Island 1 is flat from generation 0: after 2 generations without a rise it restarts at 3.
  EXPECT_EQ(restarted_at, 3);
  ASSERT_EQ(ga.lines().size(), 2u);
  EXPECT_EQ(ga.lines()[0].restarts, 0);
  EXPECT_GE(ga.lines()[1].restarts, 1);
  EXPECT_GE(ga.lines()[1].line_start, 3);
}

TEST(GaIslands, SameFilesWithOneAndTwoWorkersAndResumed) {
  Config c = ParseConfig(kRun, "islands.yaml");
  c.evolution.restart_stall = 2;
  const fs::path root = testing_support::ScratchRoot("pdw_ga_islands_test");
  const fs::path one = testing_support::FreshDir(root, "w1"), two = testing_support::FreshDir(root, "w2"),
                 split = testing_support::FreshDir(root, "split");
  auto run = [&](const fs::path& dir, int workers, bool resume, int stop_after) {
    std::atomic<bool> stop{false};
    return Evolve(c, {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
      if (r.generation == stop_after) stop = true;
    });
  };
  EXPECT_EQ(run(one, 1, false, -1).stop_reason, "generations");
  // The run must restart an island for the resume below to carry per-island memory that matters.
  const nlohmann::json lines =
      nlohmann::json::parse(testing_support::ReadFile(one / "checkpoint.json"))["state"]["algorithm_state"]["ga"];
  ASSERT_TRUE(lines.is_array());
  int restarts = 0;
  for (const nlohmann::json& l : lines) restarts += l.at("restarts").get<int>();
  EXPECT_GE(restarts, 1);
  run(two, 2, false, -1);
  testing_support::ExpectSameRun(one, two);
  EXPECT_TRUE(run(split, 2, false, 4).interrupted);
  EXPECT_EQ(run(split, 1, true, -1).stop_reason, "generations");
  testing_support::ExpectSameRun(one, split);
}

TEST(GaIslands, RefusesWhatNoIslandRunCouldBe) {
  auto message = [](const std::string& yaml) -> std::string {
    try {
      ValidateForSearch(ParseConfig(yaml, "islands.yaml"));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  // 16 bodies in 8 islands of 2: an island cannot pair P/2 parents two by two.
  const std::string odd = message("evolution: {population: 16, islands: 8}\n");
  EXPECT_NE(odd.find("evolution.islands"), std::string::npos) << odd;
  EXPECT_NE(odd.find("islands.yaml"), std::string::npos) << odd;
  EXPECT_EQ(message("evolution: {population: 16, islands: 4}\n"), "");
  const std::string cmaes = message("evolution: {algorithm: cmaes, islands: 2}\n");
  EXPECT_NE(cmaes.find("evolution.islands"), std::string::npos) << cmaes;
  EXPECT_NE(message("evolution: {population: 16, islands: 65}\n").find("evolution.islands"), std::string::npos);

  // A checkpoint's restart memory must hold one state per island.
  Config c = ParseConfig(kRun, "islands.yaml");
  c.evolution.restart_stall = 2;
  GaSearch ga(c);
  nlohmann::json s = ga.SaveState();
  ASSERT_TRUE(s.is_array());
  ASSERT_EQ(s.size(), 2u);
  ga.LoadState(s, "checkpoint.json", "state.algorithm_state.ga");
  EXPECT_THROW(ga.LoadState(s[0], "checkpoint.json", "state.algorithm_state.ga"), InputError);
  nlohmann::json three = s;
  three.push_back(s[0]);
  EXPECT_THROW(ga.LoadState(three, "checkpoint.json", "state.algorithm_state.ga"), InputError);
  s[1]["restarts"] = 7;
  try {
    ga.LoadState(s, "checkpoint.json", "state.algorithm_state.ga");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.algorithm_state.ga[1]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pdw
