#pragma once
// Reference scenarios for the simulation tests, written once.

#include <random>
#include <string>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluate.hpp"
#include "sim/walker_spec.hpp"

namespace pdw::testing_support {

inline std::string SourcePath(const std::string& relative) { return std::string(PDW_SOURCE_DIR) + "/" + relative; }

inline Config ReferenceConfig() { return LoadConfig(SourcePath("configs/reference.yaml")); }
inline Genome ReferenceGenome(const Config& c) { return LoadGenome(SourcePath("configs/genomes/reference.json"), c); }
inline WalkerSpec ReferenceSpec() {
  const Config c = ReferenceConfig();
  return SpecFor(ReferenceGenome(c), c);
}

inline Config RunnerConfig() { return LoadConfig(SourcePath("configs/runner.yaml")); }
inline WalkerSpec RunnerSpec() {
  const Config c = RunnerConfig();
  return SpecFor(LoadGenome(SourcePath("configs/genomes/runner.json"), c), c);
}

/// A genome drawn uniformly from the config's ranges, from raw engine bits (the same on every
/// toolchain, unlike std distributions).
inline Genome RandomGenome(const Config& c, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const GeneBounds& b = c.genes[i];
    g.values[i] = b.evolve ? b.min + u * (b.max - b.min) : b.fixed;
  }
  return g;
}

}  // namespace pdw::testing_support
