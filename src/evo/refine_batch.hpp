#pragma once
// The launch refinement (evolution.refine_launch, docs/search.md "Refining the launch") as a batch
// of trials (evo/trial_batch.hpp): trial i refines the launch of body i of the batch, so the
// refinements run on the evaluator's threads or MPI ranks like any evaluation, and each is a pure
// function of (genome, config): the same genome for any number of workers. The optimiser itself is
// in src/refine/ (pdw::refine, which knows the gait analysis's section); this layer knows only the
// bytes that cross: a batch names the kind, the context holds the config and the genomes, and a
// trial's outcome is the refined genome with the optimiser's costs.

#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluation.hpp"

namespace pdw {

/// The trial kind's name. RegisterLaunchRefinement (refine/launch_refinement.hpp) makes it known;
/// a process that evolves with refine_launch must call it (pdw does, on every rank).
inline constexpr const char* kRefineLaunchTrials = "refine_launch";

/// A body that refinement is for: it touched down with foot A at least twice (one return of its
/// stride map to judge) and then fell. A body alive at the timer, a stand and a numerical failure
/// are left as they are.
bool QualifiesForRefinement(const Evaluation& e);

/// The bodies of `results` (indices into it) that are refined: those that qualify, and when `top`
/// is positive only the `top` fittest of them (equal fitness: the lower index first), in index order.
std::vector<std::size_t> ChooseForRefinement(const std::vector<const Evaluation*>& results, int top);

/// What one refinement found.
struct RefineOutcome {
  Genome genome;             ///< the genome with its refined launch genes (the input's when nothing was better)
  double error_before = -1;  ///< the return error at the genome's own launch (RefineLaunch's objective)
  double error_after = -1;   ///< at the refined launch (<= error_before)
  int simulations = 0;       ///< short simulations the optimiser made
};

/// The batch context: the config (as its YAML) and the genomes, in order.
std::string EncodeRefineContext(const Config& config, const std::vector<Genome>& genomes);
/// Inverse of EncodeRefineContext. Throws std::invalid_argument on bytes it did not write.
void DecodeRefineContext(const std::string& context, Config& config, std::vector<Genome>& genomes);

/// A trial's outcome as bytes, and back (std::invalid_argument on a wrong length).
std::string EncodeRefineOutcome(const RefineOutcome& o);
RefineOutcome DecodeRefineOutcome(const std::string& bytes);

}  // namespace pdw
