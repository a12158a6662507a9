#pragma once
// The one road from a genome to its result (STYLE 15). Every command that evaluates a body
// (simulate, evolve, render, report, analyze) calls these, so what a video or `simulate --json`
// shows is exactly what evolution scored: the config's fixed genes applied, the same defaults,
// the same observer hooks.

#include <atomic>
#include <optional>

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
Evaluation Evaluate(const Genome& genome, const Config& config, SimulationObserver* observer = nullptr);

/// As Evaluate, but gives up between two steps once `stop` is set (Ctrl-C, SIGTERM), so that even a
/// body with a long life stops within a fraction of a second. nullopt when it gave up: an abandoned
/// life is not a result.
std::optional<Evaluation> EvaluateUnlessStopped(const Genome& genome, const Config& config,
                                                const std::atomic<bool>& stop,
                                                SimulationObserver* observer = nullptr);

}  // namespace pdw
