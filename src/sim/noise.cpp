#include "sim/noise.hpp"

#include <algorithm>
#include <cassert>
#include <numbers>

namespace pdw {

Genome WithBuildErrors(const Genome& genome, const Config& config, double fraction, RandomStream& rng) {
  Genome g = genome;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneBounds& b = config.genes[i];
    if (!b.evolve) continue;
    // NOTE: of the range, not of the value: a gene whose value is near 0 (an initial roll) is as
    // uncertain as any other, as pdw analyze's build_errors has always drawn it.
    const double e = (2.0 * rng.Uniform() - 1.0) * fraction * (b.max - b.min);
    g.values[i] = std::clamp(g.values[i] + e, b.min, b.max);
  }
  return g;
}

double VariedSlope(double slope, double sigma_deg, RandomStream& rng) {
  const double sigma = sigma_deg * std::numbers::pi / 180.0;
  return slope + sigma * NormalDeviate(rng);
}

RandomStream NoiseStream(std::uint64_t seed, std::int64_t individual, int sample, NoiseKind kind) {
  assert(individual >= 0 && sample >= 0);
  return RandomStream(seed, static_cast<std::uint64_t>(individual), Purpose::kEvaluationNoise,
                      3 * static_cast<std::uint64_t>(sample) + static_cast<std::uint64_t>(kind));
}

}  // namespace pdw
