#include "sim/evaluate.hpp"

namespace pdw {

namespace {

// NOTE: the stop flag is read every kStopCheckInterval steps, not every step: an atomic load per
// step costs nothing measurable, but the interval keeps the hot loop free of it all the same and
// still answers within 1/4 s of simulated time at the default 1 ms step.
constexpr int kStopCheckInterval = 256;

std::optional<Evaluation> Live(const WalkerSpec& spec, const Config& config, const std::atomic<bool>* stop,
                               SimulationObserver* observer) {
  Simulation sim(spec, config.simulation);
  if (observer) observer->OnStart(sim);
  for (long long n = 1; sim.Step(); ++n) {
    if (observer) observer->OnStep(sim);
    if (stop && n % kStopCheckInterval == 0 && stop->load(std::memory_order_relaxed)) return std::nullopt;
  }
  Evaluation r = sim.Result(config.fitness);
  if (observer) observer->OnEnd(sim, r);
  return r;
}

}  // namespace

Evaluation Simulate(const WalkerSpec& spec, const Config& config, SimulationObserver* observer) {
  return *Live(spec, config, nullptr, observer);
}

WalkerSpec SpecFor(const Genome& genome, const Config& config) {
  return MakeWalkerSpec(ApplyFixedGenes(genome, config), config);
}

Evaluation Evaluate(const Genome& genome, const Config& config, SimulationObserver* observer) {
  return *Live(SpecFor(genome, config), config, nullptr, observer);
}

std::optional<Evaluation> EvaluateUnlessStopped(const Genome& genome, const Config& config,
                                                const std::atomic<bool>& stop, SimulationObserver* observer) {
  return Live(SpecFor(genome, config), config, &stop, observer);
}

}  // namespace pdw
