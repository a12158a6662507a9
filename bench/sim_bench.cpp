// Simulation and evaluation throughput (docs/benchmarks.md, "## Simulation" and "## Evolution").
//   BM_ReferenceBody      pdw's full step (physics, sensing, metrics, energy) per simulated second
//   BM_BareOdeLoop        the same bodies and contacts, engine work only: the floor for our overhead
//   BM_Evaluations/W      evaluations per second of a fixed population with W worker threads
//   BM_SpinLoop/W         plain arithmetic on W threads: the machine's own scaling ceiling

#include <benchmark/benchmark.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/evaluator.hpp"
#include "evo/population.hpp"
#include "sim/evaluate.hpp"
#include "sim/simulation.hpp"
#include "sim/walker_spec.hpp"

namespace {

const std::string kSrc = PDW_SOURCE_DIR;

pdw::Config ReferenceConfig() { return pdw::LoadConfig(kSrc + "/configs/reference.yaml"); }

pdw::WalkerSpec ReferenceSpec() {
  const pdw::Config c = ReferenceConfig();
  return pdw::SpecFor(pdw::LoadGenome(kSrc + "/configs/genomes/reference.json", c), c);
}

constexpr double kSimulatedSeconds = 5.0;

// Both loops run a fixed number of steps of the reference body so that they do the same engine work;
// the death rules are off (a long timer) so that the full loop does not stop early.
void BM_ReferenceBody(benchmark::State& state) {
  const pdw::WalkerSpec spec = ReferenceSpec();
  pdw::SimulationDef def = ReferenceConfig().simulation;
  def.max_time = 1e9;
  def.stall_time = 0;
  const int steps = static_cast<int>(kSimulatedSeconds / spec.time_step);
  for (auto _ : state) {
    pdw::Simulation sim(spec, def);
    for (int i = 0; i < steps && sim.Step(); ++i) {
    }
    benchmark::DoNotOptimize(sim.time());
  }
  // Simulated seconds per second of CPU: the real-time factor.
  state.counters["sim_s_per_s"] = benchmark::Counter(kSimulatedSeconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceBody)->Unit(benchmark::kMillisecond);

void BM_BareOdeLoop(benchmark::State& state) {
  const pdw::WalkerSpec spec = ReferenceSpec();
  pdw::SimulationDef def = ReferenceConfig().simulation;
  const int steps = static_cast<int>(kSimulatedSeconds / spec.time_step);
  for (auto _ : state) {
    pdw::Simulation sim(spec, def);
    for (int i = 0; i < steps; ++i) sim.StepPhysicsOnly();
    benchmark::DoNotOptimize(sim.pose(pdw::Part::kTorso).position.x());
  }
  // Simulated seconds per second of CPU: the real-time factor.
  state.counters["sim_s_per_s"] = benchmark::Counter(kSimulatedSeconds * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareOdeLoop)->Unit(benchmark::kMillisecond);

// A fixed population (P = 256) of the quick config, evaluated from scratch with W workers.
void BM_Evaluations(benchmark::State& state) {
  const pdw::Config c = pdw::LoadConfig(kSrc + "/configs/quick.yaml");
  pdw::Config big = c;
  big.evolution.population = 256;  // the paper's P: a batch long enough that its tail (one thread idle at the end) is small
  std::int64_t next_id = 0;
  const pdw::Population initial = pdw::InitialPopulation(big, next_id);
  const std::atomic<bool> stop{false};
  std::int64_t evaluations = 0;
  for (auto _ : state) {
    pdw::Population pop = initial;
    pdw::EvaluationCounts counts;
    pdw::EvaluatePopulation(pop, {}, big, static_cast<int>(state.range(0)), stop, counts);
    evaluations += counts.evaluated;
  }
  state.counters["evals_per_s"] = benchmark::Counter(static_cast<double>(evaluations), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Evaluations)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The machine's own ceiling for the scaling ratio: the same fixed arithmetic on W threads.
void BM_SpinLoop(benchmark::State& state) {
  const int workers = static_cast<int>(state.range(0));
  for (auto _ : state) {
    std::vector<std::jthread> pool;
    for (int t = 0; t < workers; ++t) {
      pool.emplace_back([] {
        double x = 0;
        for (long i = 0; i < 20000000; ++i) x += 1e-9 * static_cast<double>(i);
        benchmark::DoNotOptimize(x);
      });
    }
  }
  state.counters["loops_per_s"] = benchmark::Counter(static_cast<double>(workers * state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SpinLoop)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
