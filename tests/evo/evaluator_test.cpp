#include "evo/evaluator.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::RandomGenome;
using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;

bool SameBits(const Evaluation& a, const Evaluation& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

Config Short(double slope_deg) {
  Config c = ReferenceConfig();
  c.simulation.max_time = 1.5;
  c.world.slope_deg = slope_deg;
  c.genes[Index(Gene::slope)].fixed = slope_deg;
  c.genes[Index(Gene::slope)].evolve = false;
  return c;
}

/// Records what it is asked to evaluate and answers with a result that names the task.
class RecordingBackend final : public EvaluationBackend {
 public:
  std::vector<Genome> asked;
  bool EvaluateAll(std::span<const Config>, std::span<const EvaluationTask> tasks, std::span<Evaluation> results,
                   const std::atomic<bool>&) override {
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      results[i] = {};
      results[i].fitness = static_cast<double>(asked.size());
      asked.push_back(tasks[i].genome);
    }
    return true;
  }
  std::string Describe() const override { return "recording"; }
};

TEST(ThreadBackend, PlacesEachResultAtItsTaskWithItsOwnConfig) {
  // Two worlds that give the same body different lives: a task must be evaluated in its own.
  const std::vector<Config> configs{Short(3), Short(9)};
  std::vector<EvaluationTask> tasks;
  for (int i = 0; i < 6; ++i) tasks.push_back({RandomGenome(configs[0], 100 + i), i % 2});
  tasks.push_back({ReferenceGenome(configs[0]), 1});
  tasks.push_back({ReferenceGenome(configs[0]), 0});
  for (int workers : {1, 3}) {
    std::vector<Evaluation> results(tasks.size());
    std::atomic<bool> stop{false};
    ASSERT_TRUE(ThreadBackend(workers).EvaluateAll(configs, tasks, results, stop));
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      EXPECT_TRUE(SameBits(results[i], Evaluate(tasks[i].genome, configs[tasks[i].config]))) << "task " << i;
    }
  }
  // The check above can tell the configs apart: the reference body lives differently on each.
  EXPECT_NE(Evaluate(tasks[6].genome, configs[0]).distance, Evaluate(tasks[6].genome, configs[1]).distance);
}

TEST(ThreadBackend, GivesUpWhenStopped) {
  const std::vector<Config> configs{Short(3)};
  const std::vector<EvaluationTask> tasks{{ReferenceGenome(configs[0]), 0}};
  std::vector<Evaluation> results(1);
  std::atomic<bool> stop{true};
  EXPECT_FALSE(ThreadBackend(2).EvaluateAll(configs, tasks, results, stop));
}

TEST(EvaluatePopulation, HandsTheBackendEachNewGenomeOnceAndPlacesResultsByIndex) {
  const Config c = Short(3);
  Population known(2);
  known[0].genome = RandomGenome(c, 1);
  known[0].result.fitness = 42;
  known[0].evaluated = true;
  known[1].genome = RandomGenome(c, 2);  // not evaluated: no result to reuse
  Population pop(6);
  pop[0].genome = RandomGenome(c, 3);
  pop[1].genome = RandomGenome(c, 1);  // known
  pop[2].genome = RandomGenome(c, 2);
  pop[3].genome = RandomGenome(c, 3);  // a duplicate of pop[0]
  pop[4].genome = RandomGenome(c, 4);
  pop[5].genome = RandomGenome(c, 5);
  pop[5].result.fitness = 7;
  pop[5].evaluated = true;             // a survivor
  RecordingBackend backend;
  std::atomic<bool> stop{false};
  EvaluationCounts counts;
  ASSERT_TRUE(EvaluatePopulation(pop, known, c, backend, stop, counts));
  ASSERT_EQ(backend.asked.size(), 3u);
  EXPECT_EQ(backend.asked[0], pop[0].genome);
  EXPECT_EQ(backend.asked[1], pop[2].genome);
  EXPECT_EQ(backend.asked[2], pop[4].genome);
  EXPECT_EQ(pop[0].result.fitness, 0);
  EXPECT_EQ(pop[1].result.fitness, 42);
  EXPECT_EQ(pop[2].result.fitness, 1);
  EXPECT_EQ(pop[3].result.fitness, 0);
  EXPECT_EQ(pop[4].result.fitness, 2);
  EXPECT_EQ(pop[5].result.fitness, 7);
  EXPECT_EQ(counts.evaluated, 3);
  EXPECT_EQ(counts.reused, 3);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    EXPECT_TRUE(pop[i].evaluated) << i;
    EXPECT_EQ(pop[i].reused, i == 1 || i == 3) << i;  // a survivor keeps its own flag
  }
}

}  // namespace
}  // namespace pdw
