#pragma once
// Evaluations on the ranks of an MPI job. Rank 0 runs the search and holds an MpiBackend; every
// other rank runs ServeEvaluations, which evaluates what rank 0 hands it on its own threads. Work is
// handed out in batches as ranks become free (evaluation times differ by a factor of a thousand),
// and every result is placed at its task's index, so the results are the same for any number of
// ranks and threads. docs/cluster.md describes the protocol and how a job ends.

#include <atomic>
#include <string>
#include <vector>

#include "evo/evaluator.hpp"
#include "mpi/mpi_session.hpp"

namespace pdw {

/// Rank 0's side. With a single rank it evaluates on `local_workers` threads itself.
class MpiBackend final : public EvaluationBackend {
 public:
  /// Collective with ServeEvaluations on every other rank (learns their thread counts).
  /// `session` must outlive the backend.
  MpiBackend(const MpiSession& session, int local_workers);
  /// Tells every other rank to leave ServeEvaluations (also when the search failed on bad input).
  ~MpiBackend() override;
  MpiBackend(const MpiBackend&) = delete;
  MpiBackend& operator=(const MpiBackend&) = delete;

  bool EvaluateAll(std::span<const Config> configs, std::span<const EvaluationTask> tasks,
                   std::span<Evaluation> results, const std::atomic<bool>& stop) override;
  /// Trials as evaluations are shared: the context once per (kind, context) to every rank, then
  /// ranges of trial indices as ranks become free; each outcome placed at its index.
  bool RunTrials(const TrialBatch& batch, std::span<std::string> out, const std::atomic<bool>& stop) override;
  std::string Describe() const override;
  /// "evaluations by rank: 1: 40, 2: 36 (19 batches, rank 0 busy 9.1 us a batch)" (and "trials by
  /// rank: ..." when trials were run, "; "-separated): the last
  /// figure is the median of rank 0's own CPU time per batch (take back, copy, hand out the next;
  /// not its idle polling), which bounds how many batches a second one master can hand out.
  std::string WorkReport() const override;
  /// Rank 0's own threads (local_workers): the other ranks wait while rank 0 certifies.
  int LocalThreads() const override { return local_.workers(); }

 private:
  void SendConfigs(std::span<const Config> configs);
  void SendTrialContext(const TrialBatch& batch);

  const MpiSession& session_;
  ThreadBackend local_;
  std::vector<int> threads_;              ///< evaluation threads of each rank (index: rank; [0] unused)
  std::vector<std::string> sent_configs_; ///< what the other ranks hold, as YAML
  std::string sent_trials_;               ///< the trial kind and context the other ranks hold, encoded
  bool trials_sent_ = false;              ///< sent_trials_ has been sent
  std::vector<long long> evaluated_;      ///< evaluations each rank handed back (index: rank)
  std::vector<long long> trials_;         ///< trials each rank handed back (index: rank)
  long long batches_ = 0;                 ///< batches handed back
  std::vector<float> busy_;               ///< rank 0's CPU time for each batch taken back and the next handed out (unit: s)
};

/// Evaluations per batch for a rank with `threads` threads, when `tasks` evaluations go to
/// `ranks` evaluating ranks: about four batches per rank, so that a rank that drew the slow bodies
/// gets fewer batches, but at least one evaluation per thread and at most eight per thread.
int BatchSize(int tasks, int ranks, int threads);

/// The loop of every rank but 0: evaluates the batches (and runs the trials) rank 0 sends on `workers` threads (>= 1) and
/// returns when rank 0's MpiBackend is destroyed. `stop` (this process's Ctrl-C/SIGTERM flag)
/// abandons the batch in hand; rank 0 then ends the evaluation as if it had been stopped itself.
void ServeEvaluations(const MpiSession& session, int workers, const std::atomic<bool>& stop);

}  // namespace pdw
