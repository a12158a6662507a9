#pragma once
// Evaluates a population on worker threads. Which thread simulates which body never matters:
// each result is a pure function of (genome, config) and is stored at the individual's index.

#include <atomic>

#include "core/config.hpp"
#include "evo/population.hpp"

namespace pdw {

struct EvaluationCounts {
  int evaluated = 0;  ///< simulated now
  int reused = 0;     ///< copied from an identical genome (a survivor, or a duplicate)
};

/// Gives every individual without a result one: copied from an identical genome in `known` (the
/// previous generation) or earlier in `pop`, else simulated on `workers` threads (>= 1).
/// Returns false, leaving `pop` partly evaluated, if `stop` became true (Ctrl-C).
bool EvaluatePopulation(Population& pop, const Population& known, const Config& config, int workers,
                        const std::atomic<bool>& stop, EvaluationCounts& counts);

}  // namespace pdw
