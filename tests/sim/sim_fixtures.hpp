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

/// A walk's evaluation built by hand, for the fitness functions' closed forms: 30 Fig. 6 steps, 2 m
/// in 10 s, 12 strides of class walk on a period-2 cycle whose return error at its period, 0.01, is
/// half certified_scale's 0.02; `contraction` as LimitCycle's (-1: not measured).
inline Evaluation ConstructedWalk(double contraction = -1.0) {
  Evaluation e;
  e.steps = 30;  // Fig. 6 steps: not what the class-step fitnesses count
  e.distance = 2.0;
  e.lifetime = 10.0;
  e.avg_hip = 0.5;
  e.avg_roll = 0.1;
  e.gait.gait = GaitClass::kWalk;
  e.gait.class_steps = 12;
  e.limit_cycle.crossings = 13;
  e.limit_cycle.period = 2;
  e.limit_cycle.return_error = {0.5, 0.01, 0.3};
  e.limit_cycle.contraction = contraction;
  return e;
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
