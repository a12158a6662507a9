#pragma once
// evolution.certify_top (docs/search.md, "The certified champion"): the gait analysis's certificate
// of a body, as the run loop's certify hook (evo/evolution.hpp, EvolveHooks::certify) needs it. It
// lives here, in pdw::refine, because pdw::walker_analysis is built on pdw::evo, which cannot call it.

#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "walker_analysis/walker_analysis.hpp"

namespace pdw {

/// The analysis of `genome` in `config` that `pdw analyze --no-robustness` makes (its options, no
/// robustness), for the orbits a certificate accepts: periods 1 and 2 only, not 4. Its life, the
/// stride map's orbit and the orbit's multipliers, Newton's Jacobians on `threads` threads.
/// Deterministic: the same bits for any number of threads.
WalkerAnalysis CertifyingAnalysis(const Genome& genome, const Config& config, int threads = 1);

/// A certified gait in the terms: the analysis converged to a period-1 or period-2 orbit
/// whose multipliers lie inside the unit circle (IsCertified), in a life with HasCertifiableSteps
/// for `target` (evo/evolution.hpp; fitness.target_gait, so a search for runners certifies no walker).
bool IsCertifiedChampion(const WalkerAnalysis& a, TargetGait target);

/// One line for the evolve log: the body's class, class steps, period and max |multiplier|, and
/// whether IsCertifiedChampion(a, target) holds.
std::string CertificationSummary(const WalkerAnalysis& a, TargetGait target);

/// The certify hook's judgement of a body (evolution.certify_top, stop_certified): IsCertifiedChampion
/// of CertifyingAnalysis for fitness.target_gait, and with evolution.certify_half_step the same at
/// half world.time_step for the same orbit, with the life there keeping to it (AnalyzeAtHalfTheStep,
/// CertifiedAtBothSteps). With that option the life at half the step is judged first: one without
/// HasCertifiableSteps, or repeating at neither period 1 nor 2 (RepeatsAtPeriodOneOrTwo), is
/// refused with no orbit searched at either step. `log`
/// receives one line per judgement made (CertificationSummary for an analysis), those at half the
/// step prefixed "at half the step: ". With evolution.certify_quarter_step as well, a body certified
/// at both steps is judged again one halving down: its life at a quarter of the step, then its orbit
/// at half the step continued to a quarter (CertifiedAtHalfTheStepToo of the config at half the
/// step), those lines prefixed "one halving down (STEP): ". The analyses run on `threads` threads; the verdict
/// does not depend on them.
bool CertifyChampion(const Genome& genome, const Config& config, std::vector<std::string>* log = nullptr,
                     int threads = 1);

/// The second half of CertifyChampion with evolution.certify_half_step, for a body whose analysis
/// `at_step` at config's own step is certified (IsCertifiedChampion for `target`): the orbit
/// continued to half the step is certified there too, of the same period, and the life there keeps
/// to it (AnalyzeAtHalfTheStep, CertifiedAtBothSteps). One line, prefixed "at half the step: ", to
/// `log`. bench/search_compare's --half-step judges a batch's runs by it. `half_out`, when given,
/// receives the analysis at half the step (for continuing that orbit one halving further).
bool CertifiedAtHalfTheStepToo(const Genome& genome, const Config& config, const WalkerAnalysis& at_step,
                               TargetGait target, std::vector<std::string>* log = nullptr, int threads = 1,
                               WalkerAnalysis* half_out = nullptr);

/// CertifyChampion's last judgement with evolution.certify_quarter_step, for a body certified at
/// config's step and at half of it (CertifiedAtHalfTheStepToo, whose `half_out` is `half`): its life
/// at a quarter of the step has the class steps of `target` and repeats at period 1 or 2, and the
/// orbit `half` continued to a quarter of the step is certified there, of the same period, with
/// that life keeping to it. Lines to `log` prefixed "one halving down (STEP): ". bench/search_compare's
/// --quarter-step judges a batch's runs by it.
bool CertifiedAtAQuarterOfTheStepToo(const Genome& genome, const Config& config, const WalkerAnalysis& half,
                                     TargetGait target, std::vector<std::string>* log = nullptr, int threads = 1);

}  // namespace pdw
