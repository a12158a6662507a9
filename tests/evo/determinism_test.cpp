// Box2D's determinism check, for pdw: the same bodies evaluated with 1, 2, 4 and 8 workers give the
// same results, and those results are the stored ones (tests/evo/golden/evaluations.jsonl). A change
// of physics, contact model or metrics shows here first, line by line; when it is meant, re-bless
// with PDW_BLESS=1 and say why in the commit.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "evo/evaluator.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

const std::string kGolden = std::string(PDW_SOURCE_DIR) + "/tests/evo/golden/evaluations.jsonl";

/// The reference walker and seven random bodies of its config, 10 s each.
Population Bodies(Config& c) {
  c = testing_support::ReferenceConfig();
  c.simulation.max_time = 10.0;
  Population pop(8);
  pop[0].genome = testing_support::ReferenceGenome(c);
  for (std::size_t i = 1; i < pop.size(); ++i) pop[i].genome = testing_support::RandomGenome(c, 1000 + i);
  return pop;
}

std::string Results(int workers) {
  Config c;
  Population pop = Bodies(c);
  EvaluationCounts counts;
  std::atomic<bool> stop{false};
  EXPECT_TRUE(EvaluatePopulation(pop, {}, c, workers, stop, counts));
  EXPECT_EQ(counts.evaluated, 8);
  std::string text;
  for (const Individual& ind : pop) text += ToJson(ind.result).dump() + "\n";
  return text;
}

TEST(Determinism, OneTwoFourAndEightWorkersGiveTheStoredResults) {
  const std::string one = Results(1);
  if (std::getenv("PDW_BLESS")) std::ofstream(kGolden) << one;
  std::ifstream in(kGolden);
  ASSERT_TRUE(in) << "missing " << kGolden << " (PDW_BLESS=1 writes it)";
  std::stringstream stored;
  stored << in.rdbuf();
  EXPECT_EQ(one, stored.str()) << "the evaluations changed";
  for (int workers : {2, 4, 8}) EXPECT_EQ(Results(workers), one) << workers << " workers";
}

}  // namespace
}  // namespace pdw
