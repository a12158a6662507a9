#include "sim/evaluate.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <memory>
#include <numbers>

#include "sim/body_layout.hpp"
#include "sim/noise.hpp"

namespace pdw {

namespace {

// NOTE: the stop flag is read every kStopCheckInterval steps, not every step: an atomic load per
// step costs nothing measurable, but the interval keeps the hot loop free of it all the same and
// still answers within 1/4 s of simulated time at the default 1 ms step.
constexpr int kStopCheckInterval = 256;

/// Whether a life of `config` with result `r` is judged by a second life at half the step
/// (fitness.staged_half_step): only a body with a staged reward above 0. NOTE: one with none (a
/// fall, a roll, no cycle) cannot lose it: its fitness is eq. 1 whatever its life at half the step,
/// which is then not lived at all.
bool NeedsHalfStepLife(const Evaluation& r, const FitnessDef& def) {
  return def.staged_half_step && def.function == FitnessFunction::kStaged && StagedBonus(r, def) > 0.0;
}

/// One life of `spec`. With fitness.staged_half_step (and `judge_half_step`) a rewarded body is
/// lived again at half the step, unobserved, and its fitness keeps the smaller of the two rewards;
/// everything else in the result is the life at the config's step, and the observer's OnEnd sees
/// that final result (a trajectory's result line is what `simulate --json` prints).
std::optional<Evaluation> Live(const WalkerSpec& spec, const Config& config, const std::atomic<bool>* stop,
                               SimulationObserver* observer, bool judge_half_step = true) {
  Simulation sim(spec, config.simulation);
  if (observer) observer->OnStart(sim);
  for (long long n = 1; sim.Step(); ++n) {
    if (observer) observer->OnStep(sim);
    if (stop && n % kStopCheckInterval == 0 && stop->load(std::memory_order_relaxed)) return std::nullopt;
  }
  Evaluation r = sim.Result(config.fitness);
  if (judge_half_step && NeedsHalfStepLife(r, config.fitness)) {
    WalkerSpec half = spec;
    half.time_step /= 2;
    const std::optional<Evaluation> h = Live(half, config, stop, nullptr, false);
    if (!h) return std::nullopt;
    r.fitness = StagedFitness(r, config.fitness, std::min(StagedBonus(r, config.fitness), StagedBonus(*h, config.fitness)));
  }
  if (observer) observer->OnEnd(sim, r);
  return r;
}

/// Gives every part of the body the velocity change of `impulse` (slope frame, unit: N s) on the
/// torso (mass `torso_mass`, kg) at the end of this step. NOTE: only the torso's velocity is set;
/// the joints pass the impulse on in the next step's constraint solve, exactly as an impulse on
/// the torso through ideal joints would (the constrained impulse problem is that solve).
void PushTorso(Simulation& sim, const Eigen::Vector3d& impulse, double torso_mass) {
  SimState state = sim.SaveState();
  auto& torso = state.bodies.bodies[static_cast<int>(Part::kTorso)];
  for (int k = 0; k < 3; ++k) torso.linear_velocity[k] += impulse[k] / torso_mass;
  sim.RestoreState(state);
}

/// The time to the next push of a Poisson process of `rate` (unit: s^-1, > 0): exponential, from
/// one uniform of `rng` (1 - U lies in (0, 1], so the logarithm is finite).
double NextPushAfter(double rate, RandomStream& rng) { return -std::log(1.0 - rng.Uniform()) / rate; }

std::optional<Evaluation> NoisyLife(const Genome& genome, const Config& config, const NoiseSample& which,
                                    const std::atomic<bool>* stop) {
  const NoiseDef& n = config.evaluation.noise;
  RandomStream build = NoiseStream(which.seed, which.individual, which.sample, NoiseKind::kBuild);
  RandomStream push = NoiseStream(which.seed, which.individual, which.sample, NoiseKind::kPush);
  RandomStream slope = NoiseStream(which.seed, which.individual, which.sample, NoiseKind::kSlope);
  WalkerSpec spec = SpecFor(n.build_error > 0 ? WithBuildErrors(genome, config, n.build_error, build) : genome, config);
  const double nominal_slope = spec.slope;
  const bool pushes = n.push_impulse > 0 && n.push_rate > 0;
  const bool slopes = n.slope_sigma_deg > 0;
  const double torso_mass = pushes ? LayOutBody(spec).part(Part::kTorso).mass : 0.0;
  // NOTE: a unique_ptr, since a new incline is a new Simulation: the state is saved and restored
  // into one built on the drawn slope, as pdw analyze's slope_noise re-simulates each stride.
  auto sim = std::make_unique<Simulation>(spec, config.simulation);
  double next_push = pushes ? NextPushAfter(n.push_rate, push) : 0.0;
  for (long long k = 1; sim->Step(); ++k) {
    // A push lands at the end of the first step at or past its time (more than one if the rate is
    // above one per step).
    while (pushes && sim->time() >= next_push) {
      const double angle = 2.0 * std::numbers::pi * push.Uniform();
      PushTorso(*sim, n.push_impulse * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0), torso_mass);
      next_push += NextPushAfter(n.push_rate, push);
    }
    if (slopes && std::any_of(sim->events().begin(), sim->events().end(),
                              [](const SimEvent& e) { return e.kind == SimEvent::Kind::kTouchdown; })) {
      const SimState state = sim->SaveState();
      spec.slope = VariedSlope(nominal_slope, n.slope_sigma_deg, slope);
      sim = std::make_unique<Simulation>(spec, config.simulation);
      sim->RestoreState(state);
    }
    if (stop && k % kStopCheckInterval == 0 && stop->load(std::memory_order_relaxed)) return std::nullopt;
  }
  return sim->Result(config.fitness);
}

}  // namespace

Evaluation EvaluateNoisy(const Genome& genome, const Config& config, const NoiseSample& which) {
  return *NoisyLife(genome, config, which, nullptr);
}

std::optional<Evaluation> EvaluateNoisyUnlessStopped(const Genome& genome, const Config& config,
                                                     const NoiseSample& which, const std::atomic<bool>& stop) {
  return NoisyLife(genome, config, which, &stop);
}

double AggregateNoisyFitness(const std::vector<double>& fitness, NoiseAggregate aggregate) {
  assert(!fitness.empty());
  if (aggregate == NoiseAggregate::kMin) return *std::min_element(fitness.begin(), fitness.end());
  double mean = 0;
  for (std::size_t k = 0; k < fitness.size(); ++k) mean += (fitness[k] - mean) / static_cast<double>(k + 1);
  return mean;
}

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
