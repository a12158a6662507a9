// evolution.stop_certified (evo/evolution.hpp, StopCandidate): the candidate's rule on made-up
// lives, and whole runs near the reference walker (every body walks): the run stops at the first
// generation whose candidate is certified, with that body as its champion and no further
// certification; a run that certifies none ends as before; the same files with 1 and 2 workers and
// interrupted and resumed; the config refuses the option without certify_top.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "evo/search_algorithm.hpp"
#include "evo/evolve_fixtures.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

/// A made-up simulated life: `period` its cycle's (0: none), `error` its return error there.
Individual Life(std::int64_t id, int class_steps, int period, double error, bool reused = false) {
  Individual ind;
  ind.id = id;
  ind.reused = reused;
  ind.evaluated = true;
  ind.result.gait.class_steps = class_steps;
  LimitCycle& lc = ind.result.limit_cycle;
  lc.period = period;
  lc.periodic = period > 0;
  lc.return_error = {0.5, 0.5, 0.5};
  if (period > 0) lc.return_error[static_cast<std::size_t>(period == 4 ? 2 : period - 1)] = error;
  return ind;
}

TEST(StopCandidate, IsTheNewWalkerClosestToARepeatingLife) {
  const Population pop = {Life(0, 30, 1, 0.001, /*reused=*/true),  // a survivor: judged where it first appeared
                          Life(1, 19, 1, 0.0005),                    // too few class steps
                          Life(2, 40, 4, 0.0001),                    // period 4: not a certificate's
                          Life(3, 40, 0, 0.0),                       // no cycle
                          Life(4, 25, 2, 0.008), Life(6, 22, 1, 0.004), Life(5, 20, 1, 0.004)};
  const Individual* c = StopCandidate(pop, TargetGait::kAny);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->id, 5);  // 0.004 at period 1, tied with 6: the lower id
  EXPECT_EQ(StopCandidate({Life(0, 30, 1, 0.001, true), Life(1, 19, 1, 0.0)}, TargetGait::kAny), nullptr);
}

TEST(StopCandidate, ASearchForRunnersStopsOnlyOnARunner) {
  Individual walker = Life(0, 30, 1, 0.0001);
  walker.result.gait.gait = GaitClass::kWalk;
  Individual runner = Life(1, 25, 1, 0.004);
  runner.result.gait.gait = GaitClass::kRun;
  EXPECT_EQ(StopCandidate({walker, runner}, TargetGait::kAny)->id, 0);
  EXPECT_EQ(StopCandidate({walker, runner}, TargetGait::kRun)->id, 1);
  EXPECT_EQ(StopCandidate({walker}, TargetGait::kRun), nullptr);
}

Config NearTheReferenceWalker() {
  Config c = testing_support::NearTheReferenceWalker({Gene::v_ini});
  c.evolution.generations = 6;
  c.evolution.certify_top = 3;
  c.evolution.stop_certified = true;
  return c;
}

fs::path Dir(const std::string& name) {
  return testing_support::FreshDir(testing_support::ScratchRoot("pdw_evo_stop_certified_test"), name);
}

EvolveOutcome RunTo(const Config& c, const fs::path& dir, int workers, const EvolveHooks& hooks, bool resume = false,
                    int stop_after = -1) {
  return testing_support::EvolveOnThreads(c, dir, workers, hooks, resume, stop_after);
}

/// A stand-in certificate, a pure function of the body: generation 0's bodies (ids 0 to 7) are
/// refused, any later one certified. It records whom it was asked.
struct CertifyAfterGenerationZero {
  std::vector<std::int64_t>* asked;
  bool operator()(const Individual& ind) const {
    asked->push_back(ind.id);
    return ind.id >= 8;
  }
};

TEST(StopCertified, StopsAtTheFirstCertifiedCandidateWhichBecomesTheChampion) {
  const Config c = NearTheReferenceWalker();
  std::vector<std::int64_t> asked;
  EvolveHooks hooks;
  hooks.certify = CertifyAfterGenerationZero{&asked};
  const fs::path d = Dir("stop");
  const EvolveOutcome r = RunTo(c, d, 2, hooks);
  ASSERT_EQ(r.stop_reason, "certified");
  // Generation 0's candidate is refused; the next generation with a candidate (a new walker on its
  // cycle: most bodies here fall or stand) is the last analysed, and its candidate the champion.
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_LT(asked[0], 8);
  EXPECT_GE(asked[1], 8);
  EXPECT_EQ(r.state.generation, asked[1] / 8);
  ASSERT_TRUE(r.state.champion);
  EXPECT_EQ(r.state.champion->id, asked[1]);
  EXPECT_EQ(r.state.champion_generation, r.state.generation);
  EXPECT_LT(r.state.generation, c.evolution.generations - 1) << "the run must stop early for this test to mean anything";
  // Finished: a resume finds the run complete and reads its champion back.
  std::vector<std::int64_t> again;
  EvolveHooks h2;
  h2.certify = CertifyAfterGenerationZero{&again};
  const EvolveOutcome resumed = RunTo(c, d, 1, h2, true);
  EXPECT_TRUE(resumed.already_finished);
  EXPECT_EQ(resumed.stop_reason, "certified");
  EXPECT_TRUE(again.empty());
}

TEST(StopCertified, ASearchForRunnersAmongWalkersAsksForNoCertificate) {
  // The same run with fitness.target_gait run: its walkers are no candidates, so neither the stop
  // rule nor the final certification asks for an analysis, and the run ends on its generations.
  Config c = NearTheReferenceWalker();
  c.fitness.target_gait = TargetGait::kRun;
  std::vector<std::int64_t> asked;
  EvolveHooks hooks;
  hooks.certify = CertifyAfterGenerationZero{&asked};
  const EvolveOutcome r = RunTo(c, Dir("runners"), 1, hooks);
  EXPECT_EQ(r.stop_reason, "generations");
  EXPECT_TRUE(asked.empty());
}

TEST(StopCertified, ARunThatCertifiesNoneEndsAsBeforeWithTheFinalCertification) {
  Config c = NearTheReferenceWalker();
  // Whom the certificate was asked, and in which generation's step (the run's last generation is
  // ended by "generations", so every analysis there is the final certification's).
  struct Ask {
    int generation;
    std::int64_t id;
    Genome genome;
  };
  std::vector<Ask> asked;
  int running = 0;
  EvolveHooks hooks;
  hooks.on_generation = [&running](const GenerationReport& r) { running = r.generation + 1; };
  hooks.certify = [&](const Individual& ind) {
    asked.push_back({running, ind.id, ind.genome});
    return false;
  };
  const EvolveOutcome r = RunTo(c, Dir("none"), 1, hooks);
  EXPECT_EQ(r.stop_reason, "generations");
  const int last = c.evolution.generations - 1;
  std::vector<Ask> in_loop, final_on;
  for (const Ask& a : asked) (a.generation < last ? in_loop : final_on).push_back(a);
  // Off: only the final certification, of the same run (nothing was certified, so nothing changed).
  c.evolution.stop_certified = false;
  asked.clear();
  running = 0;
  EXPECT_EQ(RunTo(c, Dir("off"), 1, hooks).stop_reason, "generations");
  const std::vector<Ask> off = asked;
  ASSERT_FALSE(off.empty());
  ASSERT_FALSE(in_loop.empty());
  // On: at most one analysis a generation, each of a body born in it (not a survivor), and never
  // twice of one genome (one refused is refused again without an analysis)...
  for (std::size_t i = 0; i < in_loop.size(); ++i) {
    EXPECT_EQ(in_loop[i].id / 8, in_loop[i].generation);
    if (i > 0) {
      EXPECT_LT(in_loop[i - 1].generation, in_loop[i].generation);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(in_loop[j].genome == in_loop[i].genome) << in_loop[i].id;
  }
  // ...then the final certification's candidates, less those already refused (not analysed twice).
  std::vector<std::int64_t> expected, got;
  for (const Ask& a : off) {
    bool refused = false;
    for (const Ask& b : in_loop) refused = refused || b.genome == a.genome;
    if (!refused) expected.push_back(a.id);
  }
  for (const Ask& a : final_on) got.push_back(a.id);
  EXPECT_EQ(got, expected);
  EXPECT_LT(got.size(), off.size()) << "a candidate refused in the loop is offered again at the end here";
}

TEST(StopCertified, SameFilesWithOneAndTwoWorkersAndInterruptedAndResumed) {
  const Config c = NearTheReferenceWalker();
  std::vector<std::int64_t> a, b, s;
  EvolveHooks ha, hb, hs;
  ha.certify = CertifyAfterGenerationZero{&a};
  hb.certify = CertifyAfterGenerationZero{&b};
  hs.certify = CertifyAfterGenerationZero{&s};
  const fs::path one = Dir("w1"), two = Dir("w2"), split = Dir("split");
  EXPECT_EQ(RunTo(c, one, 1, ha).stop_reason, "certified");
  RunTo(c, two, 2, hb);
  testing_support::ExpectSameRun(one, two);
  EXPECT_TRUE(RunTo(c, split, 2, hs, false, 0).interrupted);
  EXPECT_EQ(RunTo(c, split, 1, hs, true).stop_reason, "certified");
  testing_support::ExpectSameRun(one, split);
}

TEST(StopCertified, TheConfigRefusesItWithoutCertification) {
  const Config lone = ParseConfig("evolution:\n  population: 8\n  stop_certified: true\n", "lone.yaml");
  try {
    ValidateForSearch(lone);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("lone.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("evolution.stop_certified"), std::string::npos) << m;
    EXPECT_NE(m.find("certify_top"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(ValidateForSearch(ParseConfig("evolution: {population: 8, certify_top: 2, stop_certified: true}\n", "ok.yaml")));
  EXPECT_THROW(ParseConfig("evolution: {stop_certified: 3}\n", "bad.yaml"), InputError);
}

}  // namespace
}  // namespace pdw
