#pragma once
// The one road from a genome to its result (STYLE 15). Every command that evaluates a body
// (simulate, evolve, render, report, analyze) calls these, so what a video or `simulate --json`
// shows is exactly what evolution scored: the config's fixed genes applied, the same defaults,
// the same observer hooks.

#include <atomic>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluation.hpp"
#include "sim/simulation.hpp"
#include "sim/walker_spec.hpp"

namespace pdw {

/// The body that `genome` describes in `config`'s world: the config's fixed genes replace the
/// genome's values for every gene the config does not evolve, then units are converted once.
WalkerSpec SpecFor(const Genome& genome, const Config& config);

/// Simulates one life of an already-made body (tests and benchmarks of hand-built specs use this;
/// everything that starts from a genome calls Evaluate).
Evaluation Simulate(const WalkerSpec& spec, const Config& config, SimulationObserver* observer = nullptr);

/// Simulates one life of `genome` in `config` from birth to death. `observer`, if given, sees the
/// start, every step and the end (trajectories, gait analysis); it must not change the simulation.
/// With fitness.staged_half_step a body with a staged reward lives once more, unobserved, at half
/// world.time_step, and its fitness keeps the smaller of the two lives' StagedBonus (the rest of
/// the result is the first life's).
Evaluation Evaluate(const Genome& genome, const Config& config, SimulationObserver* observer = nullptr);

/// As Evaluate, but gives up between two steps once `stop` is set (Ctrl-C, SIGTERM), so that even a
/// body with a long life stops within a fraction of a second. nullopt when it gave up: an abandoned
/// life is not a result.
std::optional<Evaluation> EvaluateUnlessStopped(const Genome& genome, const Config& config,
                                                const std::atomic<bool>& stop,
                                                SimulationObserver* observer = nullptr);

/// Which noisy life of evaluation.noise to live: sample `sample` (in [0, samples)) of the individual
/// with id `individual` (>= 0, unique in the run) of the run seeded `seed` (sim/noise.hpp, NoiseStream).
struct NoiseSample {
  std::uint64_t seed = 0;
  std::int64_t individual = 0;
  int sample = 0;
};

/// One life of `genome` in `config` under config.evaluation.noise, whatever its `samples`: the body
/// built with build errors, pushed on the torso at random times, on an incline drawn afresh at every
/// touchdown (docs/search.md, "Noise in evolution"). A pure function of (genome, config, which):
/// the same bits on any thread or rank. A kind whose size is 0 is not applied at all, so with every
/// size 0 this is Evaluate's life bit for bit.
Evaluation EvaluateNoisy(const Genome& genome, const Config& config, const NoiseSample& which);

/// As EvaluateNoisy, giving up between two steps once `stop` is set (nullopt then).
std::optional<Evaluation> EvaluateNoisyUnlessStopped(const Genome& genome, const Config& config,
                                                     const NoiseSample& which, const std::atomic<bool>& stop);

/// The fitness of a body judged over noisy lives (evaluation.noise.aggregate): the mean of
/// `fitness` (as a running mean, so K equal values give that value exactly) or its least value.
/// `fitness` must not be empty.
double AggregateNoisyFitness(const std::vector<double>& fitness, NoiseAggregate aggregate);

}  // namespace pdw
