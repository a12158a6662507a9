#pragma once
// The run loop: evaluate, record, select and vary, generation after generation, until a stop rule.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "evo/evaluator.hpp"
#include "evo/run_directory.hpp"

namespace pdw {

struct EvolveOptions {
  std::string out_dir;
  int workers = 1;      ///< threads that simulate (>= 1), when Evolve makes the backend itself
  bool resume = false;
};

struct GenerationReport {
  int generation = 0;
  int generations = 0;          ///< G
  EvaluationCounts counts;
  double wall_time = 0;         ///< this generation (unit: s)
  double elapsed = 0;           ///< since this process started the run (unit: s)
  double best_fitness = 0;      ///< of this generation
  int best_steps = 0;           ///< most steps in this generation
  double champion_fitness = 0;  ///< best so far
  std::int64_t bodies = 0;      ///< bodies asked for so far, this generation's included (next_id)
  std::int64_t max_bodies = 0;  ///< the budget, evolution.max_evaluations (0: none)
  int first_generation = 0;     ///< the first generation this process ran (after a resume: the checkpoint's next)
  std::int64_t first_bodies = 0;  ///< bodies asked for before this process started
};

/// The part of the run done after `generations_done` generations and `bodies` bodies, in [0, 1]:
/// of its generations or, when the budget ends it sooner (CMA-ES's small generations, the
/// portfolio), of its bodies.
double RunPartDone(const GenerationReport& r, int generations_done, std::int64_t bodies);

/// The seconds the run has left at report `r`, from this process's pace: its elapsed time over the
/// part of the run it did itself (a resumed run's earlier part took time this process did not see).
double SecondsLeft(const GenerationReport& r);

struct EvolveOutcome {
  bool interrupted = false;     ///< stopped by the stop flag; the run can be resumed
  bool already_finished = false;
  std::string stop_reason;      ///< generations, target_fitness, target_steps, max_evaluations, converged, wall_time_limit, interrupted
  RunState state;
};

struct EvolveHooks {
  /// Called once the run directory is open and checked, before any evaluation: a banner printed
  /// here never precedes a refusal of bad input.
  std::function<void()> on_start;
  /// Called after each generation is on disk.
  std::function<void(const GenerationReport&)> on_generation;
  /// evolution.certify_top: whether a body's gait is certified (a converged period-1 or period-2
  /// orbit, multipliers inside the unit circle). Called from the run loop's thread, after the last
  /// generation is evaluated and before it is written, for the candidates of CertificationCandidates
  /// in order until one is certified. Must be a pure function of (genome, config), so a run killed
  /// while it certifies resumes to the same champion. Unset: no certification.
  std::function<bool(const Individual&)> certify;
};

/// A certified walker takes at least this many double steps of its class (docs/gaits.md).
inline constexpr int kCertifiedMinClassSteps = 20;

/// Whether a life has the steps a certificate asks for: at least kCertifiedMinClassSteps class
/// steps that `target` credits (TargetClassSteps, sim/evaluation.hpp: a search for runners
/// certifies no walker). The one rule of the hall, the candidates, the stop and the certificate.
inline bool HasCertifiableSteps(const GaitSummary& gait, TargetGait target) {
  return TargetClassSteps(gait, target) >= kCertifiedMinClassSteps;
}

/// Whether a life, by its own record, is worth a certificate's analysis: HasCertifiableSteps for
/// `target` and a life that repeats at period 1 or 2 (RepeatsAtPeriodOneOrTwo). StopCandidate's
/// screen, and the line that evolution.restart_stall_timer spares (evo/ga_search.hpp).
inline bool RepeatsWithCertifiableSteps(const Evaluation& e, TargetGait target) {
  return HasCertifiableSteps(e.gait, target) && RepeatsAtPeriodOneOrTwo(e.limit_cycle);
}

/// evolution.certify_top's candidates: the run's champion (the fittest ever), then the hall
/// (state.hall, closest to a cycle first; empty without evolution.certify_hall), then the last
/// generation's bodies by fitness (highest first; a tie keeps population order), one per distinct
/// genome, each with HasCertifiableSteps for `target`, at most `top`.
std::vector<const Individual*> CertificationCandidates(const RunState& state, int top, TargetGait target);

/// evolution.stop_certified's candidate in an evaluated generation: of its bodies that were
/// simulated (not reused: a survivor or a duplicate was judged where it first appeared), with
/// HasCertifiableSteps for `target` and a life that repeats at period 1 or 2
/// (LimitCycle::periodic, within simulation.limit_cycle_tolerance), the one with the smallest
/// return error at its period, the lowest id on a tie; null if none.
const Individual* StopCandidate(const Population& generation, TargetGait target);

/// How far a life is from repeating, for the hall: the smaller of its section return errors at
/// periods 1 and 2 (LimitCycle::return_error; dimensionless, >= 0), the periods a certificate
/// accepts; +infinity when neither was measured (too few touchdowns of foot A).
double HallError(const Evaluation& result);

/// evolution.certify_hall: `hall` (best first, at most `size`) with the bodies of `generation`
/// (evaluated, born in generation `g`) with HasCertifiableSteps for `target` merged in, ordered by
/// HallError and then by id (the earlier body first), one per distinct genome (the first kept),
/// cut to `size`. A pure function of its arguments: the same hall for any number of workers, and
/// after a resume, which reads the hall back from the checkpoint.
void UpdateHall(std::vector<HallEntry>& hall, const Population& generation, int g, int size, TargetGait target);

/// Runs (or resumes) an evolution, its evaluations on `backend` (threads or MPI ranks; the results
/// do not depend on which). Setting `stop` abandons the generation in progress; the last
/// checkpoint stays valid. Throws InputError for a run directory it must not write or resume.
EvolveOutcome Evolve(const Config& config, const EvolveOptions& options, EvaluationBackend& backend,
                     const std::atomic<bool>& stop, const EvolveHooks& hooks);

/// As above on a ThreadBackend of `options.workers` threads.
EvolveOutcome Evolve(const Config& config, const EvolveOptions& options, const std::atomic<bool>& stop,
                     const std::function<void(const GenerationReport&)>& on_generation = {});

}  // namespace pdw
