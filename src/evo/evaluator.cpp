#include "evo/evaluator.hpp"

#include <cassert>
#include <thread>
#include <unordered_map>
#include <vector>

#include "evo/refine_batch.hpp"
#include "sim/evaluate.hpp"

namespace pdw {

std::optional<Evaluation> EvaluateTaskUnlessStopped(const EvaluationTask& task, const Config& config,
                                                    const std::atomic<bool>& stop) {
  if (task.noise_sample < 0) return EvaluateUnlessStopped(task.genome, config, stop);
  return EvaluateNoisyUnlessStopped(task.genome, config, {config.evolution.seed, task.individual, task.noise_sample},
                                    stop);
}

ThreadBackend::ThreadBackend(int workers) : workers_(std::max(1, workers)) {}

std::string ThreadBackend::Describe() const {
  return std::to_string(workers_) + (workers_ == 1 ? " worker" : " workers");
}

bool ThreadBackend::EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                                std::span<Evaluation> results, const std::atomic<bool>& stop) {
  assert(results.size() == tasks.size());
  std::atomic<std::size_t> next{0};
  std::atomic<bool> gave_up{false};
  auto work = [&] {
    for (std::size_t k = next++; k < tasks.size() && !stop.load(); k = next++) {
      const EvaluationTask& t = tasks[k];
      assert(t.config >= 0 && static_cast<std::size_t>(t.config) < configs.size());
      std::optional<Evaluation> r = EvaluateTaskUnlessStopped(t, configs[t.config], stop);
      if (!r) {
        gave_up = true;
        return;
      }
      results[k] = *r;
    }
  };
  const int threads = std::max(1, std::min<int>(workers_, static_cast<int>(tasks.size())));
  if (threads == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  }
  return !gave_up.load() && !stop.load();
}

bool EvaluationBackend::RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) {
  return RunTrialsOnThreads(TrialFunctionFor(batch.kind, batch.context), 0, batch.count, 1, out, stop);
}

bool ThreadBackend::RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) {
  return RunTrialsOnThreads(TrialFunctionFor(batch.kind, batch.context), 0, batch.count, workers_, out, stop);
}

namespace {

/// evolution.refine_launch for the bodies `todo` of `pop` just evaluated: the qualifying ones (the
/// refine_top fittest of them) get their launch refined (one batch of trials), and each refined
/// genome is evaluated (one batch of evaluations); a refined genome that scores higher replaces the
/// individual's genome and result.
bool RefineLaunches(Population& pop, const std::vector<std::size_t>& todo, const Config& config,
                    EvaluationBackend& backend, const std::atomic<bool>& stop, EvaluationCounts& counts) {
  std::vector<const Evaluation*> evaluated;
  for (std::size_t i : todo) evaluated.push_back(&pop[i].result);
  std::vector<std::size_t> chosen;
  std::vector<Genome> genomes;
  for (std::size_t k : ChooseForRefinement(evaluated, config.evolution.refine_top)) {
    chosen.push_back(todo[k]);
    genomes.push_back(pop[todo[k]].genome);
  }
  if (chosen.empty()) return true;
  const TrialBatch batch{kRefineLaunchTrials, EncodeRefineContext(config, genomes), static_cast<int>(chosen.size())};
  std::vector<std::string> out(chosen.size());
  if (!backend.RunTrials(batch, out, stop) || stop.load()) return false;
  std::vector<std::size_t> changed;
  std::vector<EvaluationTask> tasks;
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const RefineOutcome o = DecodeRefineOutcome(out[k]);
    ++counts.refined;
    counts.refine_simulations += o.simulations;
    // NOTE: only a launch that returned better is worth its evaluation; an unchanged genome is not
    // evaluated again (its result is the one it has).
    if (o.error_after < o.error_before && !(o.genome == pop[chosen[k]].genome)) {
      changed.push_back(chosen[k]);
      tasks.push_back({o.genome, 0});
    }
  }
  std::vector<Evaluation> results(tasks.size());
  if (!tasks.empty() && !backend.EvaluateAll(std::span(&config, 1), tasks, results, stop)) return false;
  if (stop.load()) return false;
  counts.refine_simulations += static_cast<int>(tasks.size());
  for (std::size_t k = 0; k < changed.size(); ++k) {
    Individual& ind = pop[changed[k]];
    if (results[k].fitness > ind.result.fitness) {
      ind.genome = tasks[k].genome;
      ind.result = results[k];
      ++counts.refine_improved;
    }
  }
  return true;
}

/// evaluation.noise: every individual of `pop` evaluated afresh, its nominal life and K noisy lives
/// as one batch of tasks (K + 1 per individual, so a backend spreads the samples of one body too).
/// NOTE: no reuse, of a survivor's result or of a duplicate's: each individual's noise is keyed by
/// its own id, so that a body that drew lucky noise once does not keep that fitness (a survivor is
/// judged again with new noise in every generation it lives), and two copies of a genome in a
/// generation are two independent samples of it, as any other two bodies are.
bool EvaluateNoisyPopulation(Population& pop, const Config& config, EvaluationBackend& backend,
                             const std::atomic<bool>& stop, EvaluationCounts& counts) {
  const NoiseDef& n = config.evaluation.noise;
  const std::size_t per = static_cast<std::size_t>(n.samples) + 1;
  std::vector<EvaluationTask> tasks;
  tasks.reserve(pop.size() * per);
  for (const Individual& ind : pop) {
    assert(ind.id >= 0);
    tasks.push_back({ind.genome, 0, -1, ind.id});
    for (int k = 0; k < n.samples; ++k) tasks.push_back({ind.genome, 0, k, ind.id});
  }
  std::vector<Evaluation> results(tasks.size());
  if (!tasks.empty() && !backend.EvaluateAll(std::span(&config, 1), tasks, results, stop)) return false;
  if (stop.load()) return false;
  std::vector<double> fitness(static_cast<std::size_t>(n.samples));
  for (std::size_t i = 0; i < pop.size(); ++i) {
    Individual& ind = pop[i];
    for (int k = 0; k < n.samples; ++k) fitness[static_cast<std::size_t>(k)] = results[i * per + 1 + static_cast<std::size_t>(k)].fitness;
    ind.result = results[i * per];
    ind.result.fitness = AggregateNoisyFitness(fitness, n.aggregate);
    ind.evaluated = true;
    ind.reused = false;
  }
  counts.evaluated = static_cast<int>(pop.size());
  return true;
}

}  // namespace

bool EvaluatePopulation(Population& pop, const Population& known, const Config& config,
                        EvaluationBackend& backend, const std::atomic<bool>& stop, EvaluationCounts& counts) {
  counts = {};
  // NOTE: Validate refuses evolution.refine_launch under noise, so the noisy road needs no refinement.
  if (config.evaluation.noise.samples > 0) return EvaluateNoisyPopulation(pop, config, backend, stop, counts);
  // Results already known, by genome hash (checked for exact equality, not only the hash).
  std::unordered_multimap<std::uint64_t, const Individual*> seen;
  for (const Individual& k : known) {
    if (k.evaluated) seen.emplace(k.genome.Hash(), &k);
  }
  std::vector<std::size_t> todo;
  std::vector<std::pair<std::size_t, std::size_t>> copies;  // (duplicate, first occurrence in pop)
  std::unordered_multimap<std::uint64_t, std::size_t> pending;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    Individual& ind = pop[i];
    if (ind.evaluated) {
      ++counts.reused;
      continue;
    }
    const std::uint64_t h = ind.genome.Hash();
    const Individual* match = nullptr;
    for (auto [it, end] = seen.equal_range(h); it != end; ++it) {
      if (it->second->genome == ind.genome) match = it->second;
    }
    if (match) {
      ind.result = match->result;
      ind.evaluated = ind.reused = true;
      ++counts.reused;
      continue;
    }
    bool duplicate = false;
    for (auto [it, end] = pending.equal_range(h); it != end; ++it) {
      if (pop[it->second].genome == ind.genome) {
        copies.emplace_back(i, it->second);
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    pending.emplace(h, i);
    todo.push_back(i);
  }

  std::vector<EvaluationTask> tasks;
  tasks.reserve(todo.size());
  for (std::size_t i : todo) tasks.push_back({pop[i].genome, 0});
  std::vector<Evaluation> results(tasks.size());
  if (!tasks.empty() && !backend.EvaluateAll(std::span(&config, 1), tasks, results, stop)) return false;
  if (stop.load()) return false;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    pop[todo[k]].result = results[k];
    pop[todo[k]].evaluated = true;
  }
  counts.evaluated = static_cast<int>(todo.size());
  if (config.evolution.refine_launch && !RefineLaunches(pop, todo, config, backend, stop, counts)) return false;
  for (auto [dup, first] : copies) {
    pop[dup].genome = pop[first].genome;  // the refined launch, if the first got one
    pop[dup].result = pop[first].result;
    pop[dup].evaluated = pop[dup].reused = true;
    ++counts.reused;
  }
  return true;
}

bool EvaluatePopulation(Population& pop, const Population& known, const Config& config, int workers,
                        const std::atomic<bool>& stop, EvaluationCounts& counts) {
  ThreadBackend threads(workers);
  return EvaluatePopulation(pop, known, config, threads, stop, counts);
}

}  // namespace pdw
