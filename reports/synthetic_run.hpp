#pragma once
// A synthetic run directory with the exact files and columns `pdw evolve` writes, for the report's
// tests and benchmark: fitness and steps that grow over the generations, every cause of death, and
// a champion. Deterministic: the same arguments give byte-identical files.

#include <cstdint>
#include <string>

namespace pdw::reports {

struct SyntheticRunDef {
  int population = 8;          ///< individuals per generation (even, >= 4)
  int generations = 3;         ///< (>= 1)
  std::uint64_t seed = 1;      ///< raw engine bits only, so the files match on every toolchain
  double slope_deg = 25.0;     ///< world.slope_deg of config.yaml (unit: degree)
  bool feet = true;            ///< world.feet of config.yaml
};

/// Writes config.yaml, individuals.csv, generations.csv and champion.json into `dir` (created).
void WriteSyntheticRun(const std::string& dir, const SyntheticRunDef& def);

}  // namespace pdw::reports
