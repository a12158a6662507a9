#include "evo/population.hpp"

#include <cassert>
#include <string>

#include "evo/operators.hpp"
#include "evo/random.hpp"

namespace pdw {

std::string_view ToString(Origin o) {
  switch (o) {
    case Origin::kInitial: return "initial";
    case Origin::kSurvivor: return "survivor";
    case Origin::kOffspring: return "offspring";
    case Origin::kSample: return "sample";
  }
  return "?";
}

void ValidateForGa(const Config& config) {
  Validate(config);
  const int p = config.evolution.population;
  if (p % 4 != 0) {
    ThrowConfigError(config, "evolution.population",
                     std::to_string(p) + " is not a multiple of 4 (the GA pairs P/2 parents to make P/2 offspring)");
  }
  const int k = config.evolution.islands;
  if (p % (4 * k) != 0) {
    ThrowConfigError(config, "evolution.islands",
                     std::to_string(k) + " islands of evolution.population " + std::to_string(p) +
                         ": each island's P/K must be a multiple of 4; use a K that divides P/4 = " + std::to_string(p / 4));
  }
  // NOTE: refused rather than ignored: the timer's limit qualifies the restarts, and without them
  // a user who set it would get a GA that never restarts.
  if (config.evolution.restart_stall_timer > 0 && config.evolution.restart_stall == 0) {
    ThrowConfigError(config, "evolution.restart_stall_timer",
                     std::to_string(config.evolution.restart_stall_timer) +
                         " generations, but evolution.restart_stall is 0 (no restarts); "
                         "set restart_stall in [1, 1000000] or restart_stall_timer to 0");
  }
}

Population InitialPopulation(const Config& config, std::int64_t& next_id) {
  return FreshPopulation(config, 0, next_id);
}

Population FreshPopulation(const Config& config, int generation, std::int64_t& next_id, int island) {
  const std::size_t size = static_cast<std::size_t>(config.evolution.population / config.evolution.islands);
  const std::size_t first = size * static_cast<std::size_t>(island);
  Population pop(size);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    // NOTE: keyed by the generation, so generation 0 is InitialPopulation's draw bit for bit and
    // every restart draws bodies of its own (no new Purpose needed); by the population slot, so an
    // island drawn at the same generation as another gets bodies of its own.
    RandomStream rng(config.evolution.seed, static_cast<std::uint64_t>(generation), Purpose::kInitial, first + i);
    pop[i].id = next_id++;
    pop[i].origin = Origin::kInitial;
    pop[i].genome = RandomGenome(config, rng);
  }
  return pop;
}

Population NextGeneration(const Population& parents, const Config& config, int generation, std::int64_t& next_id,
                          int island) {
  const int p = static_cast<int>(parents.size());
  const int n = p / 2;
  assert(p % 4 == 0);
  const std::uint64_t seed = config.evolution.seed;
  std::vector<double> fitness(p);
  for (int i = 0; i < p; ++i) fitness[i] = parents[i].result.fitness;

  // NOTE: island 0 draws exactly the streams of a run without islands; island k's selection and
  // pairing take index k, and its P/4 pairs the variation indices from k p (p its size) on, which
  // no other island's reach.
  const auto isl = static_cast<std::uint64_t>(island);
  RandomStream select(seed, generation, Purpose::kSelection, isl);
  std::vector<int> chosen = StochasticUniversalSampling(fitness, n, select.Uniform());

  Population next;
  next.reserve(p);
  for (int idx : chosen) {
    Individual s = parents[idx];  // keeps genome and result: a survivor is never simulated again
    s.id = next_id++;
    s.origin = Origin::kSurvivor;
    s.parent1 = parents[idx].id;
    s.parent2 = -1;
    s.reused = true;
    next.push_back(std::move(s));
  }

  // NOTE: SUS returns parents in population order; pairing neighbours of that order would mate an
  // individual picked twice with itself and make clones. Shuffle first.
  RandomStream pairing(seed, generation, Purpose::kPairing, isl);
  Shuffle(chosen, pairing);
  for (int k = 0; k + 1 < n; k += 2) {
    const Individual& a = parents[chosen[k]];
    const Individual& b = parents[chosen[k + 1]];
    RandomStream rng(seed, generation, Purpose::kVariation, isl * static_cast<std::uint64_t>(p) + k / 2);
    Genome ga = a.genome, gb = b.genome;
    Crossover(ga, gb, config, rng);
    Mutate(ga, config, rng);
    Mutate(gb, config, rng);
    for (Genome* g : {&ga, &gb}) {
      Individual child;
      child.id = next_id++;
      child.origin = Origin::kOffspring;
      child.parent1 = a.id;
      child.parent2 = b.id;
      child.genome = *g;
      next.push_back(std::move(child));
    }
  }
  return next;
}

}  // namespace pdw
