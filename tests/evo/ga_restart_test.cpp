// GA restarts (evolution.restart_stall, evo/ga_search.hpp): the rule on made-up fitnesses, and a
// run with restarts: the restarted generation is a fresh uniform draw, off by default changes
// nothing, and a run with restarts gives the same files with 1 and 2 workers and resumed.

#include "evo/ga_search.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "sim/evaluate.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ExpectSameRun;

Population WithBest(double fitness, DeathReason death = DeathReason::kTorsoContact) {
  Population pop(4);
  for (Individual& ind : pop) {
    ind.result.fitness = 0.5;
    ind.result.death = DeathReason::kTorsoContact;
  }
  pop[2].result.fitness = fitness;
  pop[2].result.death = death;
  return pop;
}

TEST(GaRestartRule, RestartsAfterStallGenerationsWithoutAOnePercentRise) {
  GaRestartState s;
  UpdateGaRestart(s, WithBest(10.0), 0, 3);
  UpdateGaRestart(s, WithBest(10.09), 1, 3);  // +0.9%: not progress
  UpdateGaRestart(s, WithBest(10.0), 2, 3);
  EXPECT_FALSE(s.restart_next);
  EXPECT_EQ(s.best_generation, 0);
  UpdateGaRestart(s, WithBest(10.1), 3, 3);  // still within 1% of the line's best (10.09)
  EXPECT_TRUE(s.restart_next);
  EXPECT_DOUBLE_EQ(s.best, 10.1);
}

TEST(GaRestartRule, ARiseOfOnePercentResetsTheCount) {
  GaRestartState s;
  UpdateGaRestart(s, WithBest(10.0), 0, 2);
  UpdateGaRestart(s, WithBest(10.2), 1, 2);  // +2%
  EXPECT_EQ(s.best_generation, 1);
  UpdateGaRestart(s, WithBest(10.2), 2, 2);
  EXPECT_FALSE(s.restart_next);
  UpdateGaRestart(s, WithBest(5.0), 3, 2);  // a worse generation is no progress either
  EXPECT_TRUE(s.restart_next);
}

TEST(GaRestartRule, NeverRestartsALineWithABodyAliveAtTheTimer) {
  GaRestartState s;
  UpdateGaRestart(s, WithBest(10.0), 0, 1);
  UpdateGaRestart(s, WithBest(3.0, DeathReason::kTimeout), 1, 1);
  EXPECT_FALSE(s.restart_next);
  UpdateGaRestart(s, WithBest(3.0), 2, 1);  // the walker is gone from the population, not from the line
  EXPECT_FALSE(s.restart_next);
}

// restart_stall_timer: a line at the timer that stalls longer is restarted after all, and only
// after the longer count (a rule that used `stall` for it, or ignored the timer, fails here).
TEST(GaRestartRule, ALineAtTheTimerRestartsAfterTheTimersLongerStall) {
  GaRestartState s;
  UpdateGaRestart(s, WithBest(10.0, DeathReason::kTimeout), 0, 1, 3);
  UpdateGaRestart(s, WithBest(10.0), 1, 1, 3);
  UpdateGaRestart(s, WithBest(10.05), 2, 1, 3);  // +0.5%: no progress
  EXPECT_FALSE(s.restart_next);                  // 2 stalled generations: past `stall`, not `stall_timer`
  UpdateGaRestart(s, WithBest(10.0), 3, 1, 3);
  EXPECT_TRUE(s.restart_next);
  GaRestartState rising;
  UpdateGaRestart(rising, WithBest(10.0, DeathReason::kTimeout), 0, 1, 2);
  for (int g = 1; g <= 4; ++g) {
    UpdateGaRestart(rising, WithBest(10.0 * (1.0 + 0.02 * g)), g, 1, 2);  // +2% a generation
    EXPECT_FALSE(rising.restart_next) << g;
  }
}

// A body that takes a certificate's class steps on a life repeating at period 1 or 2 spares its
// line from restart_stall_timer (the line the certificate needs); 19 steps or period 4 do not.
TEST(GaRestartRule, TheTimersStallSparesALineWithABodyOnACycle) {
  const auto on_cycle = [](int class_steps, int period) {
    Population pop = WithBest(10.0, DeathReason::kTimeout);
    pop[1].result.gait.gait = GaitClass::kWalk;
    pop[1].result.gait.class_steps = class_steps;
    pop[1].result.limit_cycle.period = period;
    pop[1].result.limit_cycle.periodic = true;
    return pop;
  };
  GaRestartState spared, shy, long_period;
  UpdateGaRestart(spared, on_cycle(20, 2), 0, 1, 2);
  UpdateGaRestart(shy, on_cycle(19, 1), 0, 1, 2);
  UpdateGaRestart(long_period, on_cycle(25, 4), 0, 1, 2);
  EXPECT_TRUE(spared.reached_cycle);
  EXPECT_FALSE(shy.reached_cycle);
  EXPECT_FALSE(long_period.reached_cycle);
  for (int g = 1; g <= 4; ++g) {
    UpdateGaRestart(spared, WithBest(10.0), g, 1, 2);  // the cycle's body is gone from the population, not the line
    UpdateGaRestart(shy, WithBest(10.0), g, 1, 2);
    UpdateGaRestart(long_period, WithBest(10.0), g, 1, 2);
    EXPECT_FALSE(spared.restart_next) << g;
    EXPECT_EQ(shy.restart_next, g >= 2) << g;
    EXPECT_EQ(long_period.restart_next, g >= 2) << g;
  }
  // A runner search's cycle is a runner's: a walking body on a cycle spares nothing there.
  GaRestartState runner_search;
  UpdateGaRestart(runner_search, on_cycle(20, 1), 0, 1, 2, TargetGait::kRun);
  EXPECT_FALSE(runner_search.reached_cycle);
}

TEST(GaRestartRule, ANewLineStartsItsOwnCount) {
  GaRestartState s;
  s.line_start = 5;
  s.best = 1e9;  // the last line's best does not count against the new one
  UpdateGaRestart(s, WithBest(2.0), 5, 1);
  EXPECT_DOUBLE_EQ(s.best, 2.0);
  EXPECT_EQ(s.best_generation, 5);
  EXPECT_FALSE(s.restart_next);
}

constexpr const char* kRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 2}\n"
    "evolution: {population: 16, generations: 10, seed: 5, restart_stall: 2}\n";

fs::path Dir(const std::string& name) {
  return testing_support::FreshDir(testing_support::ScratchRoot("pdw_ga_restart_test"), name);
}

EvolveOutcome RunEvolution(const Config& c, const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(c, {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

/// Runs the config's GA by hand through the seam, returning each generation's population.
std::vector<Population> Generations(const Config& c, std::vector<GaRestartState>& states) {
  GaSearch ga(c);
  std::vector<Population> gens;
  std::int64_t next_id = 0;
  Population last;
  for (int g = 0; g < c.evolution.generations; ++g) {
    Population pop = ga.Ask(last, g, next_id);
    for (Individual& ind : pop) {
      ind.result = Evaluate(ind.genome, c);
      ind.evaluated = true;
    }
    ga.Tell(pop, g);
    states.push_back(ga.restart_state());
    gens.push_back(pop);
    last = pop;
  }
  return gens;
}

TEST(GaRestart, TheGenerationAfterAStallIsAFreshUniformDraw) {
  const Config c = ParseConfig(kRun, "restart.yaml");
  std::vector<GaRestartState> states;
  const std::vector<Population> gens = Generations(c, states);
  int restarts = 0;
  for (std::size_t g = 1; g < gens.size(); ++g) {
    if (!states[g - 1].restart_next) {
      EXPECT_EQ(gens[g][0].origin, Origin::kSurvivor) << g;
      continue;
    }
    ++restarts;
    EXPECT_EQ(states[g].line_start, static_cast<int>(g));
    std::int64_t id = gens[g][0].id;
    const Population fresh = FreshPopulation(c, static_cast<int>(g), id);
    for (std::size_t i = 0; i < gens[g].size(); ++i) {
      EXPECT_EQ(gens[g][i].origin, Origin::kInitial);
      EXPECT_EQ(gens[g][i].parent1, -1);
      EXPECT_EQ(gens[g][i].genome, fresh[i].genome);
      EXPECT_NE(gens[g][i].genome, gens[0][i].genome) << "a restart draws new bodies, not generation 0's";
    }
  }
  // This run's lines stall (2 s of life on 10 degrees: everything falls), so the rule must fire.
  EXPECT_GE(restarts, 1);
  EXPECT_EQ(states.back().restarts, restarts);
}

// evolution.restart_stall_timer reaches the rule through Tell (a GaSearch that dropped it would
// never restart this line at the timer).
TEST(GaRestart, TheConfigsTimerStallRestartsALineAtTheTimer) {
  Config c = ParseConfig(kRun, "restart.yaml");
  c.evolution.restart_stall = 1;
  for (const int stall_timer : {0, 2}) {
    c.evolution.restart_stall_timer = stall_timer;
    GaSearch ga(c);
    ga.Tell(WithBest(10.0, DeathReason::kTimeout), 0);
    ga.Tell(WithBest(10.0), 1);
    EXPECT_FALSE(ga.restart_state().restart_next) << stall_timer;
    ga.Tell(WithBest(10.0), 2);
    EXPECT_EQ(ga.restart_state().restart_next, stall_timer == 2);
  }
}

TEST(GaRestart, OffByDefaultIsThePaperGa) {
  Config c = ParseConfig(kRun, "restart.yaml");
  c.evolution.restart_stall = 0;
  std::vector<GaRestartState> states;
  const std::vector<Population> gens = Generations(c, states);
  for (std::size_t g = 1; g < gens.size(); ++g) {
    std::int64_t id = gens[g][0].id;
    const Population expected = NextGeneration(gens[g - 1], c, static_cast<int>(g), id);
    for (std::size_t i = 0; i < gens[g].size(); ++i) EXPECT_EQ(gens[g][i].genome, expected[i].genome);
  }
  EXPECT_TRUE(GaSearch(c).SaveState().is_null());
}

TEST(GaRestart, SameFilesWithOneAndTwoWorkersAndResumed) {
  const Config c = ParseConfig(kRun, "restart.yaml");
  const fs::path one = Dir("w1"), two = Dir("w2"), split = Dir("split");
  EXPECT_EQ(RunEvolution(c, one, 1).stop_reason, "generations");
  RunEvolution(c, two, 2);
  ExpectSameRun(one, two);
  // Stopped in the middle of the restarts and resumed: the restart memory is in the checkpoint.
  EXPECT_TRUE(RunEvolution(c, split, 2, false, 4).interrupted);
  EXPECT_EQ(RunEvolution(c, split, 1, true).stop_reason, "generations");
  ExpectSameRun(one, split);
}

TEST(GaRestart, RefusesARestartStateNoRunCouldReach) {
  const Config c = ParseConfig(kRun, "restart.yaml");
  GaSearch ga(c);
  nlohmann::json s = ga.SaveState();
  ga.LoadState(s, "checkpoint.json", "state.algorithm_state.ga");
  s["restarts"] = 3;  // more restarts than generations since the start
  try {
    ga.LoadState(s, "checkpoint.json", "state.algorithm_state.ga");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.algorithm_state.ga"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ga.LoadState(nullptr, "checkpoint.json", "k"), InputError);
  Config off = c;
  off.evolution.restart_stall = 0;
  EXPECT_THROW(GaSearch(off).LoadState(s, "checkpoint.json", "k"), InputError);
  // With restart_stall_timer the memory holds reached_cycle too, and only then.
  Config timer = c;
  timer.evolution.restart_stall_timer = 40;
  const nlohmann::json with_cycle = GaSearch(timer).SaveState();
  EXPECT_TRUE(with_cycle.contains("reached_cycle"));
  EXPECT_FALSE(ga.SaveState().contains("reached_cycle"));
  EXPECT_THROW(GaSearch(timer).LoadState(ga.SaveState(), "checkpoint.json", "k"), InputError);
  EXPECT_THROW(ga.LoadState(with_cycle, "checkpoint.json", "k"), InputError);
  GaSearch(timer).LoadState(with_cycle, "checkpoint.json", "k");
}

// With restart_stall_timer, the restart memory (reached_cycle with it) survives a stop and resume.
// This run's bodies all fall, so it checks the memory's layout round-trips, not the timer's rule
// (the GaRestartRule tests above do that).
TEST(GaRestart, WithTheTimersStallTheSameFilesResumed) {
  Config c = ParseConfig(kRun, "restart.yaml");
  c.evolution.restart_stall_timer = 3;
  const fs::path one = Dir("timer_w1"), split = Dir("timer_split");
  EXPECT_EQ(RunEvolution(c, one, 1).stop_reason, "generations");
  EXPECT_TRUE(RunEvolution(c, split, 2, false, 4).interrupted);
  EXPECT_EQ(RunEvolution(c, split, 1, true).stop_reason, "generations");
  ExpectSameRun(one, split);
}

}  // namespace
}  // namespace pdw
