#pragma once
// The genetic operators of the paper's Section IV, as pure functions of their inputs and a stream.

#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/random.hpp"

namespace pdw {

/// Stochastic universal sampling (Baker 1987): `count` pointers spaced F/count apart along the
/// fitness bar, from one start drawn in [0, F/count). Negative fitness counts as zero; when every
/// fitness is zero, selection is uniform. Each individual is picked floor or ceil of its expected
/// count count*f/F. Returns indices in increasing order.
std::vector<int> StochasticUniversalSampling(const std::vector<double>& fitness, int count, double start_fraction);

/// Fisher-Yates shuffle driven by `rng`.
void Shuffle(std::vector<int>& items, RandomStream& rng);

/// A genome drawn uniformly within the config's ranges (fixed genes take their fixed values).
Genome RandomGenome(const Config& config, RandomStream& rng);

/// Two offspring start as copies of a and b; each evolving gene is swapped with probability p_c.
void Crossover(Genome& a, Genome& b, const Config& config, RandomStream& rng);

/// Each evolving gene mutates with probability p_m by +-M (sign at random) of its value (the paper),
/// of its range ("range"), or of its value unless its range includes zero ("mixed"), then is kept
/// within its range.
void Mutate(Genome& g, const Config& config, RandomStream& rng);

}  // namespace pdw
