#pragma once
// Whole evolutions for the run-loop tests (tests/evo/evolution_*_test.cpp), written once: a search
// near the reference walker, where some bodies walk to the timer on a cycle within a few
// generations of 8, a run on threads that can be stopped after a given generation, and the
// refusal of a resume.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string>

#include "core/config.hpp"
#include "core/input_error.hpp"
#include "evo/evaluator.hpp"
#include "evo/evolution.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw::testing_support {

/// The reference walker's config with the genes it evolves, and `also_evolved`, confined to
/// `width` of the reference genome's value (at least width x 0.1) around it, P = 8, and an 18 s
/// timer (room for 20 double steps of 0.75 s). Generations and the options under test are the
/// caller's.
inline Config NearTheReferenceWalker(std::initializer_list<Gene> also_evolved, double width = 0.02) {
  Config c = ReferenceConfig();
  c.simulation.max_time = 18;
  for (Gene g : also_evolved) c.genes[Index(g)].evolve = true;
  const Genome ref = ReferenceGenome(c);
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    GeneBounds& b = c.genes[i];
    if (!b.evolve) continue;
    const double v = ref[static_cast<Gene>(i)], w = width * std::max(std::abs(v), 0.1);
    b.min = std::max(v - w, Info(static_cast<Gene>(i)).limit_lo);
    b.max = std::min(v + w, Info(static_cast<Gene>(i)).limit_hi);
  }
  c.evolution.population = 8;
  return c;
}

/// Evolve on `workers` threads into `dir` (resuming if asked), stopped cleanly after generation
/// `stop_after` (-1: never); `hooks.on_generation`, if any, is called first.
inline EvolveOutcome EvolveOnThreads(const Config& c, const std::filesystem::path& dir, int workers,
                                     const EvolveHooks& hooks, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  ThreadBackend threads(workers);
  EvolveHooks h = hooks;
  h.on_generation = [&](const GenerationReport& r) {
    if (hooks.on_generation) hooks.on_generation(r);
    if (r.generation == stop_after) stop = true;
  };
  return Evolve(c, {dir.string(), workers, resume}, threads, stop, h);
}

/// The one-line message with which resuming the run in `dir` under `c` is refused; "" when it resumes
/// (and then runs to its end on one thread).
inline std::string ResumeRefusal(const Config& c, const std::filesystem::path& dir) {
  std::atomic<bool> stop{false};
  try {
    Evolve(c, {dir.string(), 1, true}, stop);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace pdw::testing_support
