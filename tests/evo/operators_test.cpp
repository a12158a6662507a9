#include "evo/operators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "core/input_error.hpp"
#include "evo/population.hpp"

namespace pdw {
namespace {

TEST(StochasticUniversalSampling, PicksFloorOrCeilOfTheExpectedCount) {
  const std::vector<double> f = {5.0, 0.0, 1.0, 3.0, 0.5, 7.5, 2.0, 1.0};
  const double total = 20.0;
  const int n = 4;
  RandomStream rng(3, 0, Purpose::kSelection);
  for (int trial = 0; trial < 2000; ++trial) {
    const auto picked = StochasticUniversalSampling(f, n, rng.Uniform());
    ASSERT_EQ(picked.size(), static_cast<std::size_t>(n));
    std::map<int, int> count;
    for (int i : picked) ++count[i];
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double expected = n * f[i] / total;
      ASSERT_GE(count[i], std::floor(expected)) << "individual " << i;
      ASSERT_LE(count[i], std::ceil(expected)) << "individual " << i;
    }
  }
}

TEST(StochasticUniversalSampling, NeverPicksZeroFitnessUnlessAllAreZero) {
  const std::vector<double> f = {0.0, -3.0, 4.0, 0.0, 1e-9, 0.0};
  for (double u : {0.0, 0.25, 0.5, 0.999999}) {
    for (int i : StochasticUniversalSampling(f, 3, u)) EXPECT_TRUE(i == 2 || i == 4) << i;
  }
  const std::vector<double> zero(8, 0.0);
  const auto picked = StochasticUniversalSampling(zero, 4, 0.5);
  EXPECT_EQ(picked, (std::vector<int>{1, 3, 5, 7}));  // uniform: evenly spaced
}

TEST(StochasticUniversalSampling, OneStartDrawDeterminesTheSelection) {
  // Cumulative fitness 1, 3, 6, 10, 15, 21, 28, 36: four pointers 9 apart, the first at 9 u.
  const std::vector<double> f = {1, 2, 3, 4, 5, 6, 7, 8};
  // u = 0: pointers at 0, 9, 18, 27.
  EXPECT_EQ(StochasticUniversalSampling(f, 4, 0.0), (std::vector<int>{0, 3, 5, 6}));
  // u = 0.3: at 2.7, 11.7, 20.7, 29.7.
  EXPECT_EQ(StochasticUniversalSampling(f, 4, 0.3), (std::vector<int>{1, 4, 5, 7}));
  // u = 0.9: at 8.1, 17.1, 26.1, 35.1.
  EXPECT_EQ(StochasticUniversalSampling(f, 4, 0.9), (std::vector<int>{3, 5, 6, 7}));
}

Config Rates(double pc, double pm) {
  Config c = Config::Defaults();
  c.evolution.crossover_rate = pc;
  c.evolution.mutation_rate = pm;
  return c;
}

TEST(Variation, CrossoverSwapsGenesAtTheCrossoverRate) {
  const Config c = Rates(0.7, 0.0);
  RandomStream rng(11, 1, Purpose::kVariation);
  Genome a, b;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    a.values[i] = c.genes[i].min;
    b.values[i] = c.genes[i].max;
  }
  int swapped = 0, total = 0;
  for (int t = 0; t < 4000; ++t) {
    Genome x = a, y = b;
    Crossover(x, y, c, rng);
    for (std::size_t i = 0; i < kGeneCount; ++i) {
      if (!c.genes[i].evolve) {
        EXPECT_EQ(x.values[i], a.values[i]);
        continue;
      }
      ++total;
      swapped += x.values[i] == b.values[i];
    }
  }
  // 80,000 Bernoulli trials: 4 standard deviations is 0.0065.
  EXPECT_NEAR(static_cast<double>(swapped) / total, 0.7, 0.0065);
}

TEST(Variation, MutationRateAmountAndRange) {
  const Config c = Rates(0.0, 0.25);
  RandomStream rng(12, 1, Purpose::kVariation);
  Genome mid;
  for (std::size_t i = 0; i < kGeneCount; ++i) mid.values[i] = 0.5 * (c.genes[i].min + c.genes[i].max);
  int mutated = 0, total = 0;
  for (int t = 0; t < 4000; ++t) {
    Genome g = mid;
    Mutate(g, c, rng);
    for (std::size_t i = 0; i < kGeneCount; ++i) {
      ASSERT_GE(g.values[i], c.genes[i].min);
      ASSERT_LE(g.values[i], c.genes[i].max);
      if (!c.genes[i].evolve || mid.values[i] == 0.0) continue;
      ++total;
      if (g.values[i] != mid.values[i]) {
        ++mutated;
        // The paper's rule: +-M of the value.
        EXPECT_NEAR(std::abs(g.values[i] - mid.values[i]), 0.10 * std::abs(mid.values[i]), 1e-9 * std::abs(mid.values[i]));
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(mutated) / total, 0.25, 0.006);
}

TEST(Variation, MixedScaleMovesGenesOffZero) {
  Config c = Rates(0.0, 1.0);
  Genome g;
  g[Gene::c_leg] = 0.0;  // range [0, 200] includes zero
  c.evolution.mutation_scale = MutationScale::kValue;
  RandomStream rng(13, 1, Purpose::kVariation);
  Genome v = g;
  Mutate(v, c, rng);
  EXPECT_EQ(v[Gene::c_leg], 0.0);  // stuck at zero under the paper's rule
  c.evolution.mutation_scale = MutationScale::kMixed;
  bool moved = false;
  for (int t = 0; t < 10 && !moved; ++t) {
    Genome m = g;
    Mutate(m, c, rng);
    moved = m[Gene::c_leg] > 0.0;
  }
  EXPECT_TRUE(moved);
}

TEST(Variation, RangeScaleMovesEachGeneByAFractionOfItsRange) {
  Config c = Rates(0.0, 1.0);
  c.evolution.mutation_scale = MutationScale::kRange;
  c.evolution.mutation_amount = 0.01;
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) g.values[i] = 0.5 * (c.genes[i].min + c.genes[i].max);
  RandomStream rng(14, 1, Purpose::kVariation);
  Genome m = g;
  Mutate(m, c, rng);
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = c.genes[i];
    if (!b.evolve) {
      EXPECT_EQ(m.values[i], g.values[i]) << kGenes[i].name;
      continue;
    }
    // p_m = 1: every evolving gene moves by exactly M of its range, whatever its value.
    EXPECT_NEAR(std::abs(m.values[i] - g.values[i]), 0.01 * (b.max - b.min), 1e-12 * (b.max - b.min)) << kGenes[i].name;
  }
}

TEST(Variation, MixedScaleUsesTheValueForGenesWhoseRangeExcludesZero) {
  Config c = Rates(0.0, 1.0);
  c.evolution.mutation_scale = MutationScale::kMixed;
  Genome g;
  g[Gene::m_h] = 4.0;     // range [1, 10]: by value, +-0.4
  g[Gene::r_ini] = 1.0;   // range [-5, 5] spans zero: by range, +-1.0
  RandomStream rng(15, 1, Purpose::kVariation);
  Genome m = g;
  Mutate(m, c, rng);
  EXPECT_NEAR(std::abs(m[Gene::m_h] - 4.0), 0.4, 1e-12);
  EXPECT_NEAR(std::abs(m[Gene::r_ini] - 1.0), 1.0, 1e-12);
}

std::string GaError(const Config& c) {
  try {
    ValidateForGa(c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Population, TheGaRefusesAPopulationNotAMultipleOfFour) {
  const Config parsed = ParseConfig("evolution:\n  population: 34\n", "odd.yaml");
  EXPECT_EQ(GaError(parsed),
            "odd.yaml:2: evolution.population: 34 is not a multiple of 4 (the GA pairs P/2 parents to make P/2 offspring)");
  Config built = Config::Defaults();
  built.evolution.population = 18;
  EXPECT_EQ(GaError(built), "evolution.population: 18 is not a multiple of 4 (the GA pairs P/2 parents to make P/2 offspring)");
  built.evolution.population = 20;
  EXPECT_EQ(GaError(built), "");
  // The GA runs the generic checks too.
  built.world.gravity = 0.0;
  EXPECT_EQ(GaError(built), "world.gravity: 0 is out of range [0.1, 30] m s^-2");
}

TEST(Population, NextGenerationKeepsParentsAndPairsThemAtRandom) {
  Config c = Config::Defaults();
  c.evolution.population = 16;
  std::int64_t next_id = 0;
  Population pop = InitialPopulation(c, next_id);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    pop[i].result.fitness = static_cast<double>(i);
    pop[i].evaluated = true;
  }
  const Population next = NextGeneration(pop, c, 1, next_id);
  ASSERT_EQ(next.size(), 16u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(next[i].origin, Origin::kSurvivor);
    EXPECT_TRUE(next[i].evaluated);
    const auto& parent = pop[next[i].parent1];
    EXPECT_EQ(parent.genome, next[i].genome);
    EXPECT_NE(next[i].parent1, 0);  // fitness 0 is never selected
  }
  for (int i = 8; i < 16; ++i) {
    EXPECT_EQ(next[i].origin, Origin::kOffspring);
    EXPECT_FALSE(next[i].evaluated);
  }
  // Ids are unique and increasing.
  for (std::size_t i = 1; i < next.size(); ++i) EXPECT_GT(next[i].id, next[i - 1].id);
  EXPECT_GT(next.front().id, pop.back().id);
}

}  // namespace
}  // namespace pdw
