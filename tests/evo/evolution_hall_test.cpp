// evolution.certify_hall (evo/evolution.hpp, UpdateHall): the hall's rule on made-up walkers, its
// place among certify_top's candidates, and whole runs: a hall member of an earlier generation
// becomes the champion with its own generation, the same files with 1 and 2 workers, after an
// interruption and after kill -9 at any moment and a resume; the checkpoint's hall checked on
// resume; the option off writes no hall.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "evo/evolve_fixtures.hpp"
#include "evo/search_algorithm.hpp"
#include "refine/champion_certification.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"
#include "util/fnv1a.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ExpectSameRun;
using testing_support::ReadFile;

/// A made-up evaluated walker: `error` its return error at period 1 (period 2 and 4 worse).
Individual Walker(std::int64_t id, double fitness, int class_steps, double error, double gene0) {
  Individual ind;
  ind.id = id;
  ind.genome[static_cast<Gene>(0)] = gene0;
  ind.result.fitness = fitness;
  ind.result.gait.class_steps = class_steps;
  ind.result.limit_cycle.return_error = {error, 2 * error, 3 * error};
  ind.evaluated = true;
  return ind;
}

std::vector<std::int64_t> Ids(const std::vector<HallEntry>& hall) {
  std::vector<std::int64_t> ids;
  for (const HallEntry& h : hall) ids.push_back(h.individual.id);
  return ids;
}

TEST(HallError, IsTheSmallerReturnErrorOfPeriodsOneAndTwo) {
  Evaluation e;
  e.limit_cycle.return_error = {0.3, 0.1, 0.01};  // period 4 is not a certificate's: ignored
  EXPECT_EQ(HallError(e), 0.1);
  e.limit_cycle.return_error = {0.05, 0.1, 0.01};
  EXPECT_EQ(HallError(e), 0.05);
  e.limit_cycle.return_error = {-1, 0.2, -1};  // -1: not measured
  EXPECT_EQ(HallError(e), 0.2);
  e.limit_cycle.return_error = {-1, -1, -1};
  EXPECT_EQ(HallError(e), std::numeric_limits<double>::infinity());
}

TEST(HallOfWalkers, KeepsTheDistinctWalkersClosestToACycleOverGenerations) {
  std::vector<HallEntry> hall;
  UpdateHall(hall, {Walker(0, 10, 25, 0.04, 0.1), Walker(1, 90, 40, 0.20, 0.2), Walker(2, 50, 19, 0.001, 0.3) /* 19 steps */,
                    Walker(3, 20, 20, 0.04, 0.4) /* ties 0: by id */},
             0, 3, TargetGait::kAny);
  EXPECT_EQ(Ids(hall), (std::vector<std::int64_t>{0, 3, 1}));
  // The next generation: a survivor of body 0 (the same genome, a new id) stays body 0 of
  // generation 0; a closer walker comes first; the farthest falls off the end.
  UpdateHall(hall, {Walker(4, 10, 25, 0.04, 0.1), Walker(5, 5, 22, 0.01, 0.5), Walker(6, 99, 30, 0.5, 0.6)}, 1, 3,
             TargetGait::kAny);
  EXPECT_EQ(Ids(hall), (std::vector<std::int64_t>{5, 0, 3}));
  EXPECT_EQ(hall[0].generation, 1);
  EXPECT_EQ(hall[1].generation, 0);
  // Fitness plays no part: the fittest body (6, 99) is not kept.
  for (const HallEntry& h : hall) EXPECT_NE(h.individual.id, 6);
}

TEST(CertificationCandidates, TheHallComesBetweenTheChampionAndTheLastGeneration) {
  RunState s;
  s.champion = Walker(3, 50, 30, 0.3, 0.1);
  s.hall = {{Walker(7, 5, 21, 0.001, 0.7), 1}, {Walker(3, 50, 30, 0.3, 0.1) /* the champion */, 0},
            {Walker(8, 6, 20, 0.01, 0.8), 1}};
  s.population = {Walker(10, 40, 25, 0.1, 0.2), Walker(11, 5, 25, 0.001, 0.7) /* hall body 7's genome */};
  std::vector<std::int64_t> ids;
  for (const Individual* c : CertificationCandidates(s, 10, TargetGait::kAny)) ids.push_back(c->id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 7, 8, 10}));
  ids.clear();
  for (const Individual* c : CertificationCandidates(s, 2, TargetGait::kAny)) ids.push_back(c->id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 7}));
}

TEST(HallOfWalkers, ASearchForRunnersKeepsOnlyRunners) {
  Individual runner = Walker(1, 5, 25, 0.03, 0.2);
  runner.result.gait.gait = GaitClass::kRun;
  Individual walker = Walker(0, 50, 40, 0.001, 0.1);
  walker.result.gait.gait = GaitClass::kWalk;
  std::vector<HallEntry> hall;
  UpdateHall(hall, {walker, runner}, 0, 3, TargetGait::kRun);
  EXPECT_EQ(Ids(hall), (std::vector<std::int64_t>{1}));
  hall.clear();
  UpdateHall(hall, {walker, runner}, 0, 3, TargetGait::kWalk);
  EXPECT_EQ(Ids(hall), (std::vector<std::int64_t>{0}));
  // The candidates too: the fittest walker is passed over for the runner.
  RunState s;
  s.champion = walker;
  s.population = {walker, runner};
  std::vector<std::int64_t> ids;
  for (const Individual* c : CertificationCandidates(s, 10, TargetGait::kRun)) ids.push_back(c->id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{1}));
}

// ---- whole runs ----------------------------------------------------------------------------------

/// The reference walker's body with its launch evolved (as champion_certification_test's launch
/// search): a population of walkers of 20 double steps and fallers, over 5 generations.
Config HallSearch(int certify_hall) {
  Config c = testing_support::NearTheReferenceWalker({Gene::v_ini, Gene::theta_ini});
  c.evolution.generations = 5;
  c.evolution.certify_top = 5;  // the fittest and a hall of 4
  c.evolution.certify_hall = certify_hall;
  return c;
}

fs::path FreshDir(const std::string& name) {
  return testing_support::FreshDir(testing_support::ScratchRoot("pdw_evo_hall_test"), name);
}

/// A stand-in certificate, a pure function of the body: it refuses the run's fittest body (the
/// first candidate, whose fitness is the highest of all) and certifies any other.
struct RefuseTheFittest {
  double fittest;
  bool operator()(const Individual& ind) const { return ind.result.fitness < fittest; }
};

EvolveOutcome RunTo(const Config& c, const fs::path& dir, int workers, const EvolveHooks& hooks, bool resume = false,
                    int stop_after = -1) {
  return testing_support::EvolveOnThreads(c, dir, workers, hooks, resume, stop_after);
}

/// The run without certification (and no hall), once: its fittest body and its files.
const fs::path& PlainDir() {
  static const fs::path d = FreshDir("plain");
  return d;
}
const EvolveOutcome& Plain() {
  static const EvolveOutcome r = [] {
    EvolveHooks none;
    return RunTo(HallSearch(0), PlainDir(), 2, none);
  }();
  return r;
}

TEST(CertifyHall, AHallWalkerOfAnEarlierGenerationBecomesTheChampionWithItsGeneration) {
  const Config c = HallSearch(4);
  const double fittest = Plain().state.champion->result.fitness;
  // A stand-in that also refuses every body of the last generation (ids from P (G - 1) on), so the
  // champion must be a hall member born earlier, which the last generation alone cannot offer.
  const std::int64_t last_first = static_cast<std::int64_t>(c.evolution.population) * (c.evolution.generations - 1);
  std::vector<std::int64_t> asked;
  EvolveHooks hooks;
  hooks.certify = [&](const Individual& ind) {
    asked.push_back(ind.id);
    return RefuseTheFittest{fittest}(ind) && ind.id < last_first;
  };
  const fs::path d = FreshDir("hall");
  const EvolveOutcome r = RunTo(c, d, 2, hooks);
  ASSERT_EQ(r.stop_reason, "generations");
  // The run is the plain run (the hall only watches), and its hall is the walkers closest to a cycle.
  EXPECT_EQ(ReadFile(d / "individuals.csv"), ReadFile(PlainDir() / "individuals.csv"));
  ASSERT_GE(r.state.hall.size(), 2u) << "the search must find walkers of 20 double steps";
  for (std::size_t i = 1; i < r.state.hall.size(); ++i) {
    EXPECT_LE(HallError(r.state.hall[i - 1].individual.result), HallError(r.state.hall[i].individual.result));
  }
  // Asked: the fittest (refused), then the hall in its order until the first born before the last
  // generation, which is the champion.
  const std::int64_t champion_id = Plain().state.champion->id;
  std::vector<std::int64_t> expected{champion_id};
  const HallEntry* chosen = nullptr;
  for (const HallEntry& h : r.state.hall) {
    if (chosen || h.individual.id == champion_id) continue;
    expected.push_back(h.individual.id);
    if (h.individual.id < last_first) chosen = &h;
  }
  ASSERT_TRUE(chosen) << "the hall must hold a walker of an earlier generation than the last";
  EXPECT_EQ(asked, expected);
  EXPECT_EQ(r.state.champion->id, chosen->individual.id);
  EXPECT_EQ(r.state.champion_generation, chosen->generation);
  EXPECT_LT(chosen->generation, c.evolution.generations - 1);
  // champion.json says so, and the finished run reads back (the champion's generation is checked
  // against individuals.csv).
  const nlohmann::json champion = nlohmann::json::parse(ReadFile(d / "champion.json"));
  EXPECT_EQ(champion.at("origin").at("id"), chosen->individual.id);
  EXPECT_EQ(champion.at("origin").at("generation"), chosen->generation);
  EXPECT_TRUE(RunTo(c, d, 1, hooks, true).already_finished);
}

TEST(CertifyHall, SameFilesWithOneAndTwoWorkersAndInterruptedAndResumed) {
  EvolveHooks hooks;
  hooks.certify = RefuseTheFittest{Plain().state.champion->result.fitness};
  const Config c = HallSearch(4);
  const fs::path one = FreshDir("w1"), two = FreshDir("w2"), split = FreshDir("split");
  const EvolveOutcome whole = RunTo(c, one, 1, hooks);
  RunTo(c, two, 2, hooks);
  ExpectSameRun(one, two);
  // Stopped after generation 0, whose walker stays in the whole run's hall to the end (the test's
  // premise, checked first): a resumed run that lost the hall would keep that body, if at all,
  // under a survivor's later id, and its hall and checkpoint would differ.
  bool from_generation_0 = false;
  for (const HallEntry& h : whole.state.hall) from_generation_0 = from_generation_0 || h.generation == 0;
  ASSERT_TRUE(from_generation_0) << "the whole run's hall must keep a walker of generation 0";
  EXPECT_TRUE(RunTo(c, split, 2, hooks, false, 0).interrupted);
  const EvolveOutcome resumed = RunTo(c, split, 1, hooks, true);
  EXPECT_EQ(resumed.stop_reason, "generations");
  ExpectSameRun(one, split);
  ASSERT_EQ(resumed.state.hall.size(), whole.state.hall.size());
  for (std::size_t i = 0; i < whole.state.hall.size(); ++i) {
    EXPECT_EQ(resumed.state.hall[i].individual.id, whole.state.hall[i].individual.id) << i;
  }
}

TEST(CertifyHall, KilledAtAnyMomentResumesToTheSameRun) {
  // Through the binary, with pdw evolve's own certificate (refine/champion_certification.hpp).
  const Config c = HallSearch(4);
  EvolveHooks hooks;
  hooks.certify = [&c](const Individual& ind) { return IsCertifiedChampion(CertifyingAnalysis(ind.genome, c), TargetGait::kAny); };
  const fs::path whole = FreshDir("kill_whole"), killed = FreshDir("kill_9");
  RunTo(c, whole, 2, hooks);
  fs::create_directories(killed.parent_path());
  const fs::path cfg = killed.parent_path() / "hall.yaml";
  std::ofstream(cfg) << RunConfigText(c);
  testing_support::EvolveKilledAt(PDW_BINARY, cfg, killed, {300, 900, 1500, 2100, 2700});
  RunTo(c, killed, 2, hooks, true);
  ExpectSameRun(whole, killed);
  auto hall = [](const fs::path& d) { return nlohmann::json::parse(ReadFile(d / "checkpoint.json")).at("state").at("hall"); };
  EXPECT_EQ(hall(whole), hall(killed));
  EXPECT_FALSE(hall(whole).empty());
}

TEST(CertifyHall, OffWritesNoHallAndTheCheckpointsHallIsChecked) {
  const fs::path off = FreshDir("off"), on = FreshDir("on");
  EvolveHooks hooks;
  hooks.certify = RefuseTheFittest{Plain().state.champion->result.fitness};
  Config c = HallSearch(0);
  RunTo(c, off, 1, hooks);
  EXPECT_FALSE(nlohmann::json::parse(ReadFile(off / "checkpoint.json")).at("state").contains("hall"));
  c.evolution.certify_hall = 4;
  EXPECT_TRUE(RunTo(c, on, 1, hooks, false, 3).interrupted);
  const fs::path cp = on / "checkpoint.json";
  const std::string good = ReadFile(cp);
  nlohmann::json j = nlohmann::json::parse(good);
  ASSERT_GE(j.at("state").at("hall").size(), 2u);
  // Each damage, the checksum made right again so that only the hall's check can refuse it.
  auto refused = [&](const std::function<void(nlohmann::json&)>& damage, const std::string& key) {
    nlohmann::json k = nlohmann::json::parse(good);
    damage(k.at("state"));
    k["checksum"] = Fnv1a(k.at("state").dump());
    std::ofstream(cp) << k.dump() << "\n";
    try {
      RunTo(c, on, 1, hooks, true);
      ADD_FAILURE() << "accepted a damaged hall (" << key << ")";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused([](nlohmann::json& s) { std::swap(s["hall"][0], s["hall"][1]); }, "state.hall");
  refused([](nlohmann::json& s) { s["hall"][0]["individual"]["result"]["gait"]["class_steps"] = 19; },
          "state.hall[0].individual.result");
  refused([](nlohmann::json& s) { s["hall"][1] = s["hall"][0]; }, "state.hall[1].individual");
  refused([](nlohmann::json& s) { s["hall"][0]["generation"] = 7; }, "state.hall[0].generation");  // after generation 3
  refused([](nlohmann::json& s) { s["hall"][0]["generation"] = s["hall"][0]["generation"].get<int>() == 0 ? 1 : 0; },
          "state.hall[0].individual.id");
  refused([](nlohmann::json& s) { s.erase("hall"); }, "state.hall");
  // Put back, the run resumes and finishes.
  std::ofstream(cp) << good;
  EXPECT_EQ(RunTo(c, on, 1, hooks, true).stop_reason, "generations");
}

TEST(CertifyHall, AResumedHallIsCheckedAgainstTheTargetGait) {
  // A search for walkers keeps walkers in its hall; a checkpoint whose hall holds a runner is not
  // one it wrote (its class steps credit nothing under target_gait walk), and resuming refuses it.
  const fs::path d = FreshDir("target");
  EvolveHooks hooks;
  hooks.certify = RefuseTheFittest{Plain().state.champion->result.fitness};
  Config c = HallSearch(4);
  c.fitness.target_gait = TargetGait::kWalk;
  ASSERT_TRUE(RunTo(c, d, 1, hooks, false, 3).interrupted);
  const fs::path cp = d / "checkpoint.json";
  nlohmann::json k = nlohmann::json::parse(ReadFile(cp));
  ASSERT_GE(k.at("state").at("hall").size(), 1u);
  ASSERT_EQ(k["state"]["hall"][0]["individual"]["result"]["gait"]["class"], "walk");
  k["state"]["hall"][0]["individual"]["result"]["gait"]["class"] = "run";
  k["checksum"] = Fnv1a(k.at("state").dump());
  std::ofstream(cp) << k.dump() << "\n";
  try {
    RunTo(c, d, 1, hooks, true);
    ADD_FAILURE() << "accepted a runner in a walker search's hall";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("state.hall[0].individual.result"), std::string::npos) << e.what();
  }
}

TEST(CertifyHall, TheConfigRefusesAHallOutOfRangeOrWithoutCertification) {
  try {
    ParseConfig("evolution: {certify_top: 8, certify_hall: 1001}\n", "hall.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("hall.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("evolution.certify_hall"), std::string::npos) << m;
    EXPECT_NE(m.find("[0, 1000]"), std::string::npos) << m;
  }
  const Config lone = ParseConfig("evolution:\n  population: 8\n  certify_hall: 4\n", "lone.yaml");
  try {
    ValidateForSearch(lone);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("lone.yaml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("evolution.certify_hall"), std::string::npos) << m;
    EXPECT_NE(m.find("certify_top"), std::string::npos) << m;
  }
  EXPECT_NO_THROW(ValidateForSearch(ParseConfig("evolution: {population: 8, certify_top: 2, certify_hall: 4}\n", "ok.yaml")));
}

}  // namespace
}  // namespace pdw
