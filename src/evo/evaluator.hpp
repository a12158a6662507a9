#pragma once
// Evaluating many bodies: the dedup/reuse of identical genomes (EvaluatePopulation, here and nowhere
// else) and the backend seam that simulates the list of genomes left over. A backend runs the
// evaluations on threads (ThreadBackend) or on other processes (MpiBackend, src/mpi/); which thread
// or rank simulates which body never matters: each result is a pure function of (genome, config),
// made by EvaluateUnlessStopped (sim/evaluate.hpp), and is placed at its task's index.

#include <atomic>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/population.hpp"
#include "evo/trial_batch.hpp"
#include "sim/evaluation.hpp"

namespace pdw {

/// One evaluation to make: `genome` in the config at index `config` of the list handed over with it
/// (an evolution has one config; a slope sweep or a robustness study has one per variant).
struct EvaluationTask {
  Genome genome;
  int config = 0;  ///< index into the configs passed to EvaluationBackend::EvaluateAll (>= 0)
  /// evaluation.noise: -1 for the nominal life (Evaluate); k in [0, samples) for noisy sample k of
  /// the individual `individual` (EvaluateNoisy, seeded by the config's evolution.seed).
  /// NOTE: plain numbers, so the task stays trivially copyable: the MPI backend sends it as bytes.
  int noise_sample = -1;
  std::int64_t individual = -1;  ///< the individual's id (>= 0 when noise_sample >= 0)
};

/// The life a task asks for: EvaluateUnlessStopped, or EvaluateNoisyUnlessStopped for a noisy
/// sample. What every backend runs for each task, so threads and ranks cannot differ.
std::optional<Evaluation> EvaluateTaskUnlessStopped(const EvaluationTask& task, const Config& config,
                                                    const std::atomic<bool>& stop);

/// Where evaluations run. Implementations are used from one thread at a time.
class EvaluationBackend {
 public:
  virtual ~EvaluationBackend() = default;

  /// Evaluates every task: results[i] is the evaluation of tasks[i] (results.size() == tasks.size()).
  /// Returns false once `stop` is set (Ctrl-C, SIGTERM) or a peer stopped; the results are then
  /// partly written and must not be used. Every task's config index must lie in `configs`.
  virtual bool EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                           std::span<Evaluation> results, const std::atomic<bool>& stop) = 0;

  /// Runs every trial of `batch` (evo/trial_batch.hpp): out[i] is trial i's outcome (out.size() ==
  /// batch.count). Returns false once `stop` is set or a peer stopped; `out` must then not be used.
  /// The default runs them here on one thread.
  virtual bool RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop);

  /// What does the work, for banners: "4 workers", "3 ranks (2 evaluating, 4 workers in all)".
  virtual std::string Describe() const = 0;

  /// How the evaluations made so far were spread, for the closing line ("" when there is nothing
  /// to say, as for threads).
  virtual std::string WorkReport() const { return ""; }

  /// Threads this process may compute on itself, between batches (a champion's certification runs
  /// here: EvolveHooks::certify). 1 unless the backend says more.
  virtual int LocalThreads() const { return 1; }
};

/// Evaluations on `workers` threads of this process (>= 1), handed out one at a time as threads
/// become free (evaluation times differ by a factor of a thousand).
class ThreadBackend final : public EvaluationBackend {
 public:
  explicit ThreadBackend(int workers);
  bool EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                   std::span<Evaluation> results, const std::atomic<bool>& stop) override;
  bool RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) override;
  std::string Describe() const override;
  int LocalThreads() const override { return workers_; }
  int workers() const { return workers_; }

 private:
  int workers_;
};

struct EvaluationCounts {
  int evaluated = 0;  ///< simulated now
  int reused = 0;     ///< copied from an identical genome (a survivor, or a duplicate)
  /// evolution.refine_launch: bodies whose launch was refined (RefineLaunch ran), those that the
  /// refined launch replaced (it scored higher), and the simulations it cost: the optimiser's short
  /// ones and the full evaluation of each refined genome. Not in the run files (they stay as
  /// before); `pdw evolve` prints them.
  int refined = 0;
  int refine_improved = 0;
  int refine_simulations = 0;
};

/// Gives every individual without a result one: copied from an identical genome in `known` (the
/// previous generation) or earlier in `pop`, else evaluated by `backend` (each distinct genome once).
/// Under evaluation.noise (samples K > 0) nothing is reused and every individual, survivors too, is
/// evaluated afresh: its nominal life (the result's metrics, gait and limit cycle, what `pdw
/// simulate` shows) and K noisy lives keyed by its id, whose aggregate is the result's fitness
/// (docs/search.md, "Noise in evolution").
/// With evolution.refine_launch, each body just evaluated that QualifiesForRefinement
/// (evo/refine_batch.hpp; only the evolution.refine_top fittest of them when it is set) has its
/// launch refined on `backend` (the kind must be registered: RegisterLaunchRefinement); where the
/// refined genome scores a higher fitness it replaces the individual's genome and result (a
/// duplicate of it gets both).
/// Returns false, leaving the individuals that needed a simulation without a result, if `stop`
/// became true (Ctrl-C) or a peer stopped.
bool EvaluatePopulation(Population& pop, const Population& known, const Config& config,
                        EvaluationBackend& backend, const std::atomic<bool>& stop, EvaluationCounts& counts);

/// As above on a ThreadBackend of `workers` threads (>= 1).
bool EvaluatePopulation(Population& pop, const Population& known, const Config& config, int workers,
                        const std::atomic<bool>& stop, EvaluationCounts& counts);

}  // namespace pdw
