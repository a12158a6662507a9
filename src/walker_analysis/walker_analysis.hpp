#pragma once
// The whole analysis of one body that `pdw analyze` prints (issue 9; docs/analysis.md, "pdw
// analyze"): its life and gait class, the periodic orbit of its stride map (Newton from the simulated
// gait, periods 1, 2 and 4), the orbit's Floquet multipliers, and robustness numbers it can be ranked
// by. Every random draw is keyed by (seed, estimator, sample): the same bits for any number of threads.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "analysis/continuation.hpp"
#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/robustness.hpp"
#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluation.hpp"

namespace pdw {

class EvaluationBackend;

struct WalkerAnalysisOptions {
  /// Which touchdown of foot A in the life seeds the search: 0-based, negative from the last
  /// (-2: the last one that has a successor, the most settled).
  int base = -2;
  std::vector<int> periods = {1, 2, 4};  ///< tried in this order; the first that converges is reported
  /// Newton on the stride map. NOTE: the touchdown-aligned map is smooth at the scale of 1e-6
  /// (docs/analysis.md), so the small difference step of a smooth map serves, and the orbit is
  /// found to 1e-9. Where it fails, the larger steps of `fallback_steps` are tried.
  double tolerance = 1e-9;
  double relative_step = 1e-6;
  std::vector<double> fallback_steps = {1e-4, 1e-3};
  int max_iterations = 20;
  /// When the orbit found from the base touchdown is unstable: strides the map walks on from there
  /// before Newton is tried again (a life cut short ends in its transient); 0: no second try.
  int settle_strides = 30;
  /// Newton's start instead of the base touchdown's section state (of the section's size): an orbit
  /// continued from elsewhere, as AnalyzeAtHalfTheStep continues the one found at the config's step.
  std::optional<Eigen::VectorXd> guess;

  bool robustness = true;      ///< estimate the robustness numbers (the costly part)
  std::uint64_t seed = 1;      ///< of every random draw
  int threads = 1;             ///< for Newton's Jacobians and the estimators (results do not depend on it)
  /// Where the robustness trials run (not owned; e.g. MPI ranks under mpirun). Null: on `threads`
  /// threads of this process. The results do not depend on it.
  EvaluationBackend* backend = nullptr;
  /// Back on the cycle: within `return_tolerance` (scaled max norm) of the orbit within
  /// `max_returns` strides.
  double return_tolerance = 1e-3;
  int max_returns = 40;
  /// When in the stride the pushes act: a fraction in [0, 1) of the orbit's stride time after the
  /// section (foot A's touchdown). 0 is at the section itself, a change of the section state.
  double push_phase = 0;
  double push_max = 0.5;       ///< largest push tried, as a speed change / sqrt(g l)
  double push_resolution = 0.005;
  double basin_size = 0.02;    ///< size of the random section perturbations (scaled units)
  int basin_samples = 32;
  double build_error = 0.02;   ///< error of every evolved gene, as a fraction of its range
  int build_samples = 16;
  int build_steps = 10;        ///< a body built with errors must still take this many steps
  double slope_sigma_deg = 0.2;  ///< standard deviation of the slope from stride to stride (degree)
  int slope_samples = 16;
  int slope_strides = 20;      ///< strides walked on the varying slope
};

/// Robustness of a body that has a periodic orbit.
struct WalkerRobustness {
  /// The largest push down the slope (and across it) at push_phase of the stride (0: at foot A's
  /// touchdown) from which the body returns to its cycle: a change of every part's velocity, so an
  /// impulse of size * sqrt(g l) * total mass. (At phase 0 on a pinned section, WalkerSection::
  /// PushDirection: the hip's speed across the stance leg.)
  BisectionResult push_forward;
  double push_phase = 0;          ///< the phase the pushes acted at (WalkerAnalysisOptions::push_phase)
  double push_time = 0;           ///< the same in time after the section (unit: s)
  std::optional<BisectionResult> push_lateral;  ///< nullopt for a planar body (no sideways motion)
  double impulse_forward = 0, impulse_lateral = 0;  ///< the same as impulses (unit: N s)
  FractionEstimate basin;         ///< random section perturbations of basin_size that return
  FractionEstimate build_errors;  ///< bodies with every gene off by up to build_error that step on
  FractionEstimate slope_noise;   ///< lives on a slope varying stride to stride that do not fall
};

struct WalkerAnalysis {
  Evaluation evaluation;          ///< the life as evolution scored it (its gait class is here)
  int touchdowns = 0;             ///< touchdowns of foot A in it with a section state
  bool has_section = false;       ///< a base touchdown existed (else nothing below was computed)
  std::vector<std::string> coordinates;  ///< the section coordinates' names (WalkerSection::Names)
  int stride_variable = -1;       ///< index of the inter-leg angle among them (-1 without a section)
  std::vector<Eigen::VectorXd> crossings;  ///< the life's section state at each touchdown of foot A
  FixedPoint fixed_point;
  Floquet floquet;                ///< of the fixed point, when converged
  double relative_step = 0;       ///< the difference step that found it
  /// 0, or the strides walked on from the base touchdown before Newton found the reported (stable)
  /// orbit, when the orbit found from the base itself was unstable (WalkerAnalysisOptions::settle_strides).
  int settled_strides = 0;
  /// What the orbit's own strides are (foot A's, `period` of them from the fixed point, judged as
  /// the gait class judges a life's; sim/gait.hpp KindOf): an orbit found near a life that falls
  /// is a run, a skip or a walk by these, not by the life's class. Empty unless converged.
  std::vector<StrideKind> orbit_strides;
  std::optional<WalkerRobustness> robustness;
  /// In one sentence: what the body does and whether its gait is a certified limit cycle.
  std::string verdict;
};

/// "one_foot", "twice", "together", "walking", "running" or "mixed" (docs/gaits.md, the strides).
std::string_view StrideKindName(StrideKind kind);

/// Makes the robustness trials known to this process's backends (evo/trial_batch.hpp). Every rank
/// of an MPI job that may run them calls it before serving; AnalyzeWalker calls it itself.
void RegisterWalkerAnalysisTrials();

/// Analyses the body of `genome` in `config`'s world. Throws std::invalid_argument for options
/// out of range.
WalkerAnalysis AnalyzeWalker(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options);

/// A certified gait: a converged periodic orbit whose multipliers lie inside the unit circle.
bool IsCertified(const WalkerAnalysis& a);

/// `config` at half its world.time_step: where `pdw analyze --half-step` and
/// evolution.certify_half_step analyse a body again. The stride map carries the step (the
/// integrator's error, the contact and springs built from it, the life whose touchdown seeds
/// Newton), so an orbit certified at one step only can be the step grid's (docs/analysis.md).
Config AtHalfTheTimeStep(Config config);

/// The analysis of the same body at half world.time_step (AtHalfTheTimeStep), robustness off, of
/// the orbit `at_step` (its analysis at config's step) found, continued in the step: Newton starts
/// from that orbit's fixed point, at its period only, with no second try from the life (a body can
/// have several orbits, and another one found from the life is not this one's continuation). When
/// at_step found no orbit, the analysis is `options`' own. `pdw analyze --half-step`, the report and
/// evolution.certify_half_step all ask this.
WalkerAnalysis AnalyzeAtHalfTheStep(const Genome& genome, const Config& config, const WalkerAnalysis& at_step,
                                    WalkerAnalysisOptions options);

/// One halving further: the orbit `half` (AnalyzeAtHalfTheStep's, at half config's step) continued
/// to a quarter of config's world.time_step: what `pdw analyze --quarter-step` and the report's
/// champion row ask of a body (evolution.certify_quarter_step asks it of the search's one life).
WalkerAnalysis AnalyzeAtAQuarterOfTheStep(const Genome& genome, const Config& config, const WalkerAnalysis& half,
                                          WalkerAnalysisOptions options);

/// The orbit is the body's, not the step grid's: certified in `at_step` and, at the same period, in
/// `half` (AnalyzeAtHalfTheStep), and the body's own life at half the step keeps to that orbit's
/// cycle (LifeKeepsToTheOrbit). A period-2 orbit at half the step does not stand in for a period-1
/// one; a stable orbit the life does not keep to is not evidence of the gait.
bool CertifiedAtBothSteps(const WalkerAnalysis& at_step, const WalkerAnalysis& half);

/// The orbit's part of CertifiedAtBothSteps alone: certified in both, at the same period.
bool OrbitCertifiedAtBothSteps(const WalkerAnalysis& at_step, const WalkerAnalysis& half);

/// The analysis's own life repeats, within simulation.limit_cycle_tolerance, at a period that
/// divides its orbit's (LimitCycle::periodic; a life's period is the shortest that repeats, so a
/// period-1 life keeps to a period-2 orbit, a period-2 life not to a period-1 one).
bool LifeKeepsToTheOrbit(const WalkerAnalysis& a);

/// `pdw analyze --json`: {gait, evaluation, touchdowns, coordinates, fixed_point, floquet,
/// robustness, verdict}.
nlohmann::json ToJson(const WalkerAnalysis& a);

/// The slope sweep: `analysis`'s orbit (AnalyzeWalker of the same genome and config) continued at
/// its period, with the difference step that found it, over `slopes_rad` outwards from the body's
/// own slope (both ways), with the attractor's returns; the points in ascending slope. Without an
/// orbit the branch starts at the first of options.periods (1 by default) from the life's
/// touchdown (the map's base state), with options.relative_step.
Continuation SweepSlope(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options,
                        const WalkerAnalysis& analysis, const std::vector<double>& slopes_rad, int transients,
                        int returns);

/// Whether a sweep may vary `gene`: the masses, the springs and the dampers (m_h, m_l1, m_l2,
/// m_foot, k_leg, c_leg, kappa_hip, C_hip). They leave the body's shape, and so its section, as it
/// is; a length, a radius or the launch would change what the orbit's coordinates mean.
bool IsSweepableGene(Gene gene);
/// Those genes' names, comma-separated, in gene-table order (for messages that list what is allowed).
std::string SweepableGeneNames();

/// As SweepSlope, over `values` of `gene` (IsSweepableGene; in its Table I unit, as in genome
/// files; the points' parameter likewise) outwards from the body's own value, everything else the
/// body's. A gene the config fixes is swept all the same. Throws std::invalid_argument for a gene
/// that is not sweepable.
Continuation SweepGene(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options,
                       const WalkerAnalysis& analysis, Gene gene, const std::vector<double>& values, int transients,
                       int returns);

}  // namespace pdw
