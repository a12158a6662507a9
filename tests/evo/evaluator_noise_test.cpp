// evaluation.noise in EvaluatePopulation (evo/evaluator.hpp): a noisy individual's result is its
// nominal life with the aggregate of its K noisy lives as fitness; nothing is reused under noise
// (a survivor and a duplicate are judged with their own noise); any number of workers gives the
// same bits; zero-size noise gives exactly the noiseless results.

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <vector>

#include "evo/evaluator.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::RandomGenome;
using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;

bool SameBits(const Evaluation& a, const Evaluation& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The reference world with 4 s lives, the reference walker and five random bodies, ids from 100.
Population Bodies(Config& c) {
  c = ReferenceConfig();
  c.simulation.max_time = 4.0;
  Population pop(6);
  pop[0].genome = ReferenceGenome(c);
  for (std::size_t i = 1; i < pop.size(); ++i) pop[i].genome = RandomGenome(c, 500 + i);
  for (std::size_t i = 0; i < pop.size(); ++i) pop[i].id = static_cast<std::int64_t>(100 + i);
  return pop;
}

NoiseDef SomeNoise() { return {3, NoiseAggregate::kMean, 0.01, 1.0, 1.0, 0.2}; }

Population Evaluated(Population pop, const Config& c, int workers, EvaluationCounts* counts = nullptr,
                     const Population& known = {}) {
  EvaluationCounts n;
  std::atomic<bool> stop{false};
  EXPECT_TRUE(EvaluatePopulation(pop, known, c, workers, stop, n));
  if (counts) *counts = n;
  return pop;
}

TEST(EvaluatorNoise, ZeroSizeNoiseGivesExactlyTheNoiselessResults) {
  Config c;
  const Population bodies = Bodies(c);
  const Population plain = Evaluated(bodies, c, 2);
  c.evaluation.noise.samples = 4;  // K lives each, every kind of size 0
  const Population noisy = Evaluated(bodies, c, 2);
  for (std::size_t i = 0; i < bodies.size(); ++i) EXPECT_TRUE(SameBits(noisy[i].result, plain[i].result)) << i;
}

TEST(EvaluatorNoise, TheResultIsTheNominalLifeWithTheMeanOfItsNoisyLivesAsFitness) {
  Config c;
  const Population bodies = Bodies(c);
  c.evaluation.noise = SomeNoise();
  const Population noisy = Evaluated(bodies, c, 2);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    Evaluation expected = Evaluate(bodies[i].genome, c);
    std::vector<double> f;
    for (int k = 0; k < 3; ++k) f.push_back(EvaluateNoisy(bodies[i].genome, c, {c.evolution.seed, bodies[i].id, k}).fitness);
    expected.fitness = (f[0] + (f[1] - f[0]) / 2);
    expected.fitness += (f[2] - expected.fitness) / 3;
    EXPECT_TRUE(SameBits(noisy[i].result, expected)) << i;
    EXPECT_FALSE(noisy[i].reused);
  }
  // The noise matters: the reference walker's fitness is not its nominal one.
  EXPECT_NE(noisy[0].result.fitness, Evaluate(bodies[0].genome, c).fitness);
  // min: the least of the same three lives.
  c.evaluation.noise.aggregate = NoiseAggregate::kMin;
  const Population worst = Evaluated(bodies, c, 1);
  double least = 1e300;
  for (int k = 0; k < 3; ++k) least = std::min(least, EvaluateNoisy(bodies[0].genome, c, {c.evolution.seed, 100, k}).fitness);
  EXPECT_EQ(worst[0].result.fitness, least);
}

TEST(EvaluatorNoise, OneTwoAndFourWorkersGiveTheSameBits) {
  Config c;
  const Population bodies = Bodies(c);
  c.evaluation.noise = SomeNoise();
  const Population one = Evaluated(bodies, c, 1);
  for (int workers : {2, 4}) {
    const Population many = Evaluated(bodies, c, workers);
    for (std::size_t i = 0; i < bodies.size(); ++i) EXPECT_TRUE(SameBits(many[i].result, one[i].result)) << workers;
  }
}

TEST(EvaluatorNoise, NothingIsReusedAndTheSameBodyGetsNewNoiseUnderANewId) {
  Config c;
  Population bodies = Bodies(c);
  c.evaluation.noise = SomeNoise();
  const Population first = Evaluated(bodies, c, 2);
  // The next generation: the reference walker survives (evaluated, under a new id, as the GA makes
  // survivors) and a duplicate of it is bred; both are judged again, each with its own noise.
  Population next(3);
  next[0] = first[0];
  next[0].id = 200;
  next[0].reused = true;
  next[1].genome = first[0].genome;
  next[1].id = 201;
  next[2].genome = first[0].genome;
  next[2].id = 202;
  EvaluationCounts counts;
  const Population second = Evaluated(next, c, 2, &counts, first);
  EXPECT_EQ(counts.reused, 0);
  EXPECT_EQ(counts.evaluated, 3);
  EXPECT_NE(second[0].result.fitness, first[0].result.fitness);
  EXPECT_NE(second[1].result.fitness, second[0].result.fitness);
  EXPECT_NE(second[2].result.fitness, second[1].result.fitness);
  for (const Individual& ind : second) {
    EXPECT_FALSE(ind.reused);
    // The nominal part is the body's, whatever its noise.
    EXPECT_EQ(ind.result.steps, first[0].result.steps);
    EXPECT_EQ(ind.result.distance, first[0].result.distance);
  }
}

TEST(EvaluatorNoise, ATaskAsksForTheLifeItNames) {
  Config c = ReferenceConfig();
  c.simulation.max_time = 3.0;
  c.evaluation.noise = SomeNoise();
  const Genome g = ReferenceGenome(c);
  const std::atomic<bool> stop{false};
  EXPECT_TRUE(SameBits(*EvaluateTaskUnlessStopped({g, 0, -1, 7}, c, stop), Evaluate(g, c)));
  EXPECT_TRUE(SameBits(*EvaluateTaskUnlessStopped({g, 0, 2, 7}, c, stop), EvaluateNoisy(g, c, {c.evolution.seed, 7, 2})));
}

}  // namespace
}  // namespace pdw
