// evolution.refine_launch (refine/launch_refinement.hpp, evo/refine_batch.hpp): the optimiser lowers
// the return error of a body launched off the reference walker's cycle; the refined genome is an
// ordinary genome (its result is what Evaluate gives it); the evaluator changes nothing with the
// option off, and gives the same genomes for 1 and 2 workers with it on.

#include "refine/launch_refinement.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/input_error.hpp"
#include "evo/evaluator.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;

bool SameBits(const Evaluation& a, const Evaluation& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

constexpr Gene kLaunch[] = {Gene::r_ini, Gene::p_ini, Gene::theta_ini, Gene::v_ini, Gene::omega_ini};

bool IsLaunchGene(std::size_t i) {
  for (Gene g : kLaunch) {
    if (Index(g) == i) return true;
  }
  return false;
}

/// The reference walker's world, with every launch gene evolving over Table I's ranges.
Config World() {
  Config c = ReferenceConfig();
  c.simulation.max_time = 12;
  c.evolution.refine_evaluations = 30;
  return c;
}

/// The reference walker launched off its cycle: faster and with its legs closer together.
Genome OffCycle(const Config& c, double dv) {
  Genome g = ReferenceGenome(c);
  g[Gene::v_ini] += dv;
  g[Gene::theta_ini] -= 3.0;
  return g;
}

TEST(LaunchRefinement, LowersTheReturnErrorOfABodyLaunchedOffItsCycle) {
  const Config c = World();
  const Genome start = OffCycle(c, 0.15);
  const RefineOutcome o = RefineLaunch(start, c);
  ASSERT_GE(o.error_before, 0.0);
  EXPECT_LT(o.error_after, 0.5 * o.error_before) << "before " << o.error_before << ", after " << o.error_after;
  EXPECT_GT(o.simulations, 10);
  EXPECT_LE(o.simulations, 2 + c.evolution.refine_evaluations);
  // Only the launch genes moved, each within its range.
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (!IsLaunchGene(i)) {
      EXPECT_EQ(o.genome.values[i], start.values[i]) << kGenes[i].name;
    } else {
      EXPECT_GE(o.genome.values[i], c.genes[i].min) << kGenes[i].name;
      EXPECT_LE(o.genome.values[i], c.genes[i].max) << kGenes[i].name;
    }
  }
  // Deterministic: the same genome again.
  EXPECT_EQ(RefineLaunch(start, c).genome, o.genome);
}

TEST(LaunchRefinement, LeavesABodyWithoutLaunchGenesToRefineAsItIs) {
  Config c = World();
  for (Gene g : kLaunch) c.genes[Index(g)].evolve = false;
  const Genome start = OffCycle(c, 0.15);
  const RefineOutcome o = RefineLaunch(start, c);
  EXPECT_EQ(o.genome, start);
  EXPECT_EQ(o.error_after, o.error_before);
}

TEST(LaunchRefinement, TheBatchBytesReadBack) {
  const Config c = World();
  const std::vector<Genome> genomes{OffCycle(c, 0.1), OffCycle(c, 0.2)};
  Config c2;
  std::vector<Genome> g2;
  DecodeRefineContext(EncodeRefineContext(c, genomes), c2, g2);
  EXPECT_TRUE(c2 == c);
  EXPECT_EQ(g2, genomes);
  const RefineOutcome o{genomes[1], 0.25, 0.125, 17};
  const RefineOutcome back = DecodeRefineOutcome(EncodeRefineOutcome(o));
  EXPECT_EQ(back.genome, o.genome);
  EXPECT_EQ(back.error_before, 0.25);
  EXPECT_EQ(back.error_after, 0.125);
  EXPECT_EQ(back.simulations, 17);
  EXPECT_THROW(DecodeRefineOutcome(EncodeRefineOutcome(o).substr(1)), std::invalid_argument);
}

/// Bodies launched off the reference walker's cycle by different amounts: some fall after a few
/// steps (these qualify), some do not.
Population OffCyclePopulation(const Config& c) {
  Population pop;
  for (int i = 0; i < 6; ++i) {
    Individual ind;
    ind.id = i;
    ind.genome = OffCycle(c, 0.05 * i);
    pop.push_back(ind);
  }
  return pop;
}

TEST(LaunchRefinement, OffTheEvaluatorChangesNoGenome) {
  Config c = World();
  c.evolution.refine_launch = false;
  Population pop = OffCyclePopulation(c);
  const Population before = pop;
  EvaluationCounts counts;
  std::atomic<bool> stop{false};
  ASSERT_TRUE(EvaluatePopulation(pop, {}, c, 2, stop, counts));
  EXPECT_EQ(counts.refined, 0);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    EXPECT_EQ(pop[i].genome, before[i].genome);
    EXPECT_TRUE(SameBits(pop[i].result, Evaluate(pop[i].genome, c)));
  }
}

TEST(LaunchRefinement, OnTheEvaluatorWritesBackOrdinaryGenomesTheSameForAnyNumberOfWorkers) {
  RegisterLaunchRefinement();
  Config c = World();
  c.evolution.refine_launch = true;
  const Population start = OffCyclePopulation(c);
  std::vector<Population> runs;
  for (int workers : {1, 2}) {
    Population pop = start;
    EvaluationCounts counts;
    std::atomic<bool> stop{false};
    ASSERT_TRUE(EvaluatePopulation(pop, {}, c, workers, stop, counts));
    int qualified = 0;
    for (const Individual& ind : start) qualified += QualifiesForRefinement(Evaluate(ind.genome, c));
    EXPECT_EQ(counts.refined, qualified);
    ASSERT_GT(counts.refine_improved, 0) << "no refined launch scored higher";
    int changed = 0;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      // Every result is what the one road gives the genome now in the population.
      EXPECT_TRUE(SameBits(pop[i].result, Evaluate(pop[i].genome, c))) << i;
      if (!(pop[i].genome == start[i].genome)) {
        ++changed;
        EXPECT_GT(pop[i].result.fitness, Evaluate(start[i].genome, c).fitness) << i;
      }
    }
    EXPECT_EQ(changed, counts.refine_improved);
    runs.push_back(pop);
  }
  for (std::size_t i = 0; i < start.size(); ++i) {
    EXPECT_EQ(runs[0][i].genome, runs[1][i].genome) << i;
    EXPECT_TRUE(SameBits(runs[0][i].result, runs[1][i].result)) << i;
  }
}

/// A fallen body after `crossings` touchdowns of foot A, or one alive at the timer.
Evaluation Fallen(double fitness, int crossings, DeathReason death = DeathReason::kTorsoContact) {
  Evaluation e;
  e.fitness = fitness;
  e.limit_cycle.crossings = crossings;
  e.death = death;
  return e;
}

TEST(LaunchRefinement, RefineTopChoosesTheFittestQualifyingBodiesInPopulationOrder) {
  const std::vector<Evaluation> e{
      Fallen(5, 3),                          // 0
      Fallen(9, 1),                          // 1: one touchdown, no return to judge
      Fallen(7, 4),                          // 2
      Fallen(99, 6, DeathReason::kTimeout),  // 3: alive at the timer
      Fallen(7, 2),                          // 4: ties with 2, which comes first
      Fallen(2, 2),                          // 5
      Fallen(50, 5, DeathReason::kNonFinite),  // 6: a numerical failure
  };
  std::vector<const Evaluation*> results;
  for (const Evaluation& x : e) results.push_back(&x);
  using V = std::vector<std::size_t>;
  EXPECT_EQ(ChooseForRefinement(results, 0), (V{0, 2, 4, 5}));  // 0: every qualifying body
  EXPECT_EQ(ChooseForRefinement(results, 1), (V{2}));
  EXPECT_EQ(ChooseForRefinement(results, 2), (V{2, 4}));
  EXPECT_EQ(ChooseForRefinement(results, 3), (V{0, 2, 4}));
  EXPECT_EQ(ChooseForRefinement(results, 4), (V{0, 2, 4, 5}));
  EXPECT_EQ(ChooseForRefinement(results, 100), (V{0, 2, 4, 5}));
  EXPECT_TRUE(ChooseForRefinement({}, 3).empty());
}

/// Threads that also keep the genomes of every refinement batch they are handed.
class RecordingBackend final : public EvaluationBackend {
 public:
  bool EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                   std::span<Evaluation> results, const std::atomic<bool>& stop) override {
    return threads_.EvaluateAll(configs, tasks, results, stop);
  }
  bool RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) override {
    Config c;
    std::vector<Genome> genomes;
    DecodeRefineContext(batch.context, c, genomes);
    refined.insert(refined.end(), genomes.begin(), genomes.end());
    return threads_.RunTrials(batch, out, stop);
  }
  std::string Describe() const override { return "recording"; }
  std::vector<Genome> refined;

 private:
  ThreadBackend threads_{2};
};

TEST(LaunchRefinement, RefineTopRefinesTheFittestOfTheBodiesJustEvaluated) {
  RegisterLaunchRefinement();
  Config c = World();
  c.evolution.refine_launch = true;
  c.evolution.refine_top = 1;
  Population start = OffCyclePopulation(c);
  std::vector<Evaluation> own;
  for (const Individual& ind : start) own.push_back(Evaluate(ind.genome, c));
  std::vector<const Evaluation*> all;
  for (const Evaluation& x : own) all.push_back(&x);
  ASSERT_GE(ChooseForRefinement(all, 0).size(), 3u) << "the test needs three qualifying bodies";
  // The fittest qualifying body moved to the front and made known: the bodies evaluated now are
  // slots 1 to 5, so a choice read as a slot of the population rather than of those just evaluated
  // names another body.
  const std::size_t first = ChooseForRefinement(all, 1).at(0);
  std::rotate(start.begin(), start.begin() + static_cast<std::ptrdiff_t>(first),
              start.begin() + static_cast<std::ptrdiff_t>(first) + 1);
  std::rotate(own.begin(), own.begin() + static_cast<std::ptrdiff_t>(first),
              own.begin() + static_cast<std::ptrdiff_t>(first) + 1);
  const std::size_t fittest = 0;
  Population known{start[fittest]};
  known[0].result = own[fittest];
  known[0].evaluated = true;
  std::vector<const Evaluation*> rest;
  std::size_t expected = start.size();  // the fittest qualifying body of the others
  for (std::size_t i = 0; i < start.size(); ++i) {
    if (i == fittest) continue;
    rest.push_back(&own[i]);
    if (QualifiesForRefinement(own[i]) &&
        (expected == start.size() || own[i].fitness > own[expected].fitness)) {
      expected = i;
    }
  }
  Population pop = start;
  RecordingBackend backend;
  EvaluationCounts counts;
  std::atomic<bool> stop{false};
  ASSERT_TRUE(EvaluatePopulation(pop, known, c, backend, stop, counts));
  EXPECT_EQ(counts.reused, 1);
  EXPECT_EQ(counts.refined, 1);
  ASSERT_EQ(backend.refined.size(), 1u);
  EXPECT_EQ(backend.refined[0], start[expected].genome) << "refined another body than the fittest new one";
  for (std::size_t i = 0; i < pop.size(); ++i) {
    if (i != expected) {
      EXPECT_EQ(pop[i].genome, start[i].genome) << i << " changed";
    }
  }
  // With refine_top 0 every qualifying body evaluated now is refined.
  c.evolution.refine_top = 0;
  RecordingBackend every;
  Population again = start;
  ASSERT_TRUE(EvaluatePopulation(again, known, c, every, stop, counts));
  EXPECT_EQ(every.refined.size(), ChooseForRefinement(rest, 0).size());
}

TEST(LaunchRefinement, RefineTopIsLeftOutOfConfigYamlAtItsDefault) {
  Config c = World();
  EXPECT_EQ(ToYaml(c).find("refine_top"), std::string::npos);
  c.evolution.refine_top = 4;
  EXPECT_NE(ToYaml(c).find("refine_top: 4"), std::string::npos);
  EXPECT_EQ(ParseConfig(ToYaml(c), "c.yaml").evolution.refine_top, 4);
  try {
    ParseConfig("evolution:\n  refine_launch: true\n  refine_top: -1\n", "c.yaml");
    ADD_FAILURE() << "refine_top -1 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml:3: evolution.refine_top: -1 is out of range [0, 1000000]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pdw
