#include "evo/operators.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace pdw {

std::vector<int> StochasticUniversalSampling(const std::vector<double>& fitness, int count, double start_fraction) {
  assert(count > 0 && !fitness.empty() && start_fraction >= 0.0 && start_fraction < 1.0);
  std::vector<double> weight(fitness.size());
  double total = 0.0;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    weight[i] = std::isfinite(fitness[i]) ? std::max(fitness[i], 0.0) : 0.0;
    total += weight[i];
  }
  if (total <= 0.0) {
    std::fill(weight.begin(), weight.end(), 1.0);
    total = static_cast<double>(weight.size());
  }
  std::size_t last_positive = weight.size() - 1;
  while (last_positive > 0 && weight[last_positive] == 0.0) --last_positive;
  const double spacing = total / count;
  std::vector<int> picked;
  picked.reserve(count);
  double cumulative = 0.0;
  std::size_t i = 0;
  for (int k = 0; k < count; ++k) {
    const double pointer = (start_fraction + k) * spacing;
    // NOTE: skip zero-weight individuals explicitly, so rounding in the running sum can never land
    // a pointer on an individual of zero fitness.
    while (i + 1 < weight.size() && (cumulative + weight[i] <= pointer || weight[i] == 0.0)) {
      cumulative += weight[i];
      ++i;
    }
    if (weight[i] == 0.0) i = last_positive;  // a pointer past the bar's end by rounding
    picked.push_back(static_cast<int>(i));
  }
  return picked;
}

void Shuffle(std::vector<int>& items, RandomStream& rng) {
  for (std::size_t i = items.size(); i > 1; --i) {
    std::swap(items[i - 1], items[rng.Below(i)]);
  }
}

Genome RandomGenome(const Config& config, RandomStream& rng) {
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = config.genes[i];
    g.values[i] = b.evolve ? b.min + rng.Uniform() * (b.max - b.min) : b.fixed;
  }
  return g;
}

void Crossover(Genome& a, Genome& b, const Config& config, RandomStream& rng) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (!config.genes[i].evolve) continue;
    if (rng.Chance(config.evolution.crossover_rate)) std::swap(a.values[i], b.values[i]);
  }
}

void Mutate(Genome& g, const Config& config, RandomStream& rng) {
  const EvolutionDef& e = config.evolution;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = config.genes[i];
    if (!b.evolve) continue;
    if (!rng.Chance(e.mutation_rate)) continue;
    const double sign = rng.Chance(0.5) ? 1.0 : -1.0;
    bool by_range = false;
    switch (e.mutation_scale) {
      case MutationScale::kValue: by_range = false; break;
      case MutationScale::kRange: by_range = true; break;
      case MutationScale::kMixed: by_range = b.min <= 0.0 && b.max >= 0.0; break;
    }
    const double step = e.mutation_amount * (by_range ? (b.max - b.min) : std::abs(g.values[i]));
    g.values[i] = std::clamp(g.values[i] + sign * step, b.min, b.max);
  }
}

}  // namespace pdw
