#pragma once
// evolution.refine_launch (docs/search.md, "Refining the launch"): for a body that takes a few steps
// and falls, a local optimiser over its launch genes (r_ini, p_ini, theta_ini, v_ini, omega_ini:
// those the config evolves) looks for the launch that lands it on its own cycle: it minimises the
// return error of the body's stride map over its first strides, in the gait analysis's section
// (walker_analysis/walker_section.hpp: up to 17 reduced coordinates at foot A's touchdowns). The refined
// launch is written back into the genome, so the result is an ordinary genome that `pdw simulate`
// reproduces. Why a local optimiser: a passive gait lives in a thin basin, which researchers find by
// solving for the stride map's fixed point (McGeer, Garcia), not by random launches.

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/refine_batch.hpp"

namespace pdw {

/// The number of returns (foot A's touchdown to the next) the objective judges.
inline constexpr int kRefineReturns = 3;

/// The objective: the mean distance (2-norm, in the section's dimensionless coordinates) between
/// successive section states over the first kRefineReturns returns of the life of `genome` in
/// `config`, cut at `horizon` (unit: s, > 0) of simulated time; each return that does not happen
/// (a fall, or the horizon) adds 1, larger than any return of a body that steps. Deterministic.
double LaunchReturnError(const Genome& genome, const Config& config, double horizon);

/// Refines the launch genes of `genome` in `config` with NLopt's BOBYQA, at most
/// config.evolution.refine_evaluations objective evaluations, from the genome's own launch, within
/// the genes' ranges. The horizon is fixed from the body's own life (its first return's time plus
/// twice kRefineReturns of its strides, at most simulation.max_time). The genome comes back
/// unchanged (error_after == error_before) when the config evolves no launch gene or the life has
/// fewer than two touchdowns of foot A. Deterministic: the same outcome on any thread or rank.
RefineOutcome RefineLaunch(const Genome& genome, const Config& config);

/// Makes the trial kind kRefineLaunchTrials known in this process (idempotent, thread-safe). Every
/// process (every MPI rank) that may run an evolution with refine_launch calls it first.
void RegisterLaunchRefinement();

}  // namespace pdw
