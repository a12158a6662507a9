#pragma once
// What one life on the incline produced: the paper's metrics, the fitness, why it ended, and the
// energy budget. A fall or a divergence is an outcome recorded here, never an exception.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "core/config.hpp"
#include "sim/gait.hpp"
#include "sim/limit_cycle.hpp"

namespace pdw {

enum class DeathReason {
  kTimeout,         ///< alive when the evolution timer ran out
  kTorsoContact,    ///< the hip (torso box) touched the slope
  kUpperLegContact, ///< an upper leg touched the slope
  kArmContact,      ///< an arm touched the slope
  kLegAboveTorso,   ///< a leg's lowest point rose above the hip (the torso's centre, unless body.torso_height moves it)
  kStalled,         ///< at rest for simulation.stall_time (a statically stable body)
  kNonFinite,       ///< the state turned NaN or infinite: a numerical failure, never a walk
  kExploded,        ///< a body exceeded simulation.speed_limit: a numerical failure, never a walk
};

/// The file names of the causes of death, indexed by DeathReason: the one list that individuals.csv,
/// champion.json, checkpoints and the report's figures use.
inline constexpr std::array<std::string_view, 8> kDeathReasonNames = {
    "timeout", "hip_touched", "upper_leg_touched", "arm_touched",
    "leg_above_torso", "stalled", "non_finite", "exploded"};
static_assert(kDeathReasonNames.size() == static_cast<std::size_t>(DeathReason::kExploded) + 1,
              "one name per DeathReason");

std::string_view ToString(DeathReason r);
/// True for the two numerical failures, whose fitness is forced to zero.
constexpr bool IsNumericalFailure(DeathReason r) {
  return r == DeathReason::kNonFinite || r == DeathReason::kExploded;
}
/// True when the life ended by a fall rule or a numerical failure: every reason but the timer and
/// a stall (what GaitRecorder::Summary calls `fell`).
constexpr bool IsFall(DeathReason r) { return r != DeathReason::kTimeout && r != DeathReason::kStalled; }

struct EnergyBudget {
  double initial = 0;   ///< total mechanical energy at t = 0 (unit: J)
  double final = 0;     ///< at death (unit: J)
  double max_rise = 0;  ///< largest rise of the total above its initial value (unit: J, >= 0)
};

struct Evaluation {
  int steps = 0;             ///< S: Fig. 6 double steps
  double distance = 0;       ///< d: the hip's travel along the slope (unit: m; negative is uphill)
  double lifetime = 0;       ///< t (unit: s)
  double avg_hip = 0;        ///< mean height of the hip above the lower foot (unit: m)
  double avg_roll = 0;       ///< mean |roll| of the torso (unit: rad)
  double froude = 0;         ///< Fr = v^2/(g l), v = d/t, l = WalkerSpec::LegLength()
  double flight_time = 0;    ///< time with no part of the body on the slope (unit: s)
  double fitness = 0;
  DeathReason death = DeathReason::kTimeout;
  EnergyBudget energy;
  int engine_messages = 0;   ///< ODE warnings/messages raised during the run (should be 0)
  int contacts_dropped = 0;  ///< contact points that did not fit the contact buffers (should be 0)
  LimitCycle limit_cycle;    ///< the Poincaré section at foot A's touchdowns (sim/limit_cycle.hpp)
  GaitSummary gait;          ///< gait descriptors, class and the steps that belong to it (sim/gait.hpp)
};

/// Eq. (1): d (S + eps) (1/avg_hip) ln(1 + 1/avg_roll) ln(1 + t), and for "running" eq. (1) times
/// eq. (2): ln(1 + 1/|Fr - Fr0|). Guards: avg_roll, avg_hip and |Fr - Fr0| are floored at the
/// FitnessDef floors so that a perfectly upright body scores a large finite number; d is used as is
/// (a body that went uphill scores negative, which selection counts as zero); a numerical failure
/// scores 0. "cycle" is eq. (1) times 1 + CycleReward (the paper's future work E). "staged" is eq. 1
/// times (1 + TargetClassSteps x StagedReward x FroudeShare): a body with no cycle to judge (a fall,
/// a roll, too few touchdowns) scores eq. 1, so the search climbs eq. 1's slope to the first steps;
/// a walker or a runner on a stable cycle up to 1 + TargetClassSteps times more, one on an unstable
/// cycle little more.
/// "certified_steps" is not built on eq. 1: it is CertifiedSteps, a fitness a wheel cannot win.
double Fitness(const Evaluation& e, const FitnessDef& def);

/// The "certified_steps" reward for keeping to the limit cycle: 1 / (1 + e / scale), with e the
/// return error of the gait's own period (LimitCycle::period), so 1 on an exact cycle, 1/2 at
/// e = scale and falling as 1/e beyond; 0 when there is no period (too few touchdowns to judge).
/// `scale` is FitnessDef::certified_scale (dimensionless, like e; > 0). Range [0, 1].
double CertifiedReward(const LimitCycle& c, double scale);

/// The class steps that `target` (FitnessDef::target_gait) credits: GaitSummary::class_steps for
/// kAny, and for kWalk or kRun only when the body is of that class, else 0. A search for runners
/// then treats a walker as it treats a wheel: a body with no steps of the gait it looks for.
int TargetClassSteps(const GaitSummary& g, TargetGait target);

/// The "certified_steps" fitness: the strides that belong to the body's own gait class and that
/// `target` credits (TargetClassSteps: 0 for a roll, a slide, a stand or a fall) times
/// CertifiedReward. So a wheel, a sliding or a falling body scores 0 however far it goes; a walker
/// or a runner scores up to its stride count. Range [0, class_steps].
double CertifiedSteps(const Evaluation& e, double scale, TargetGait target);

/// How much a measured contraction (LimitCycle::contraction, per stride) says the cycle is stable:
/// 1 / (1 + rho^16), a smooth step at the unit circle: 0.97 at rho = 0.8, 0.85 at 0.9, 1/2 at 1,
/// 0.15 at 1.1, 0.05 at 1.2. 1/2 when not measured (rho < 0): no evidence either way. Range (0, 1].
double StabilityReward(double contraction);

/// The "staged" fitness's reward per class step: CertifiedReward (the cycle's return error against
/// `scale`) times StabilityReward (its contraction). 0 without a period. Range [0, 1].
double StagedReward(const LimitCycle& c, double scale);

/// What the "staged" fitness multiplies eq. 1 by, less one: TargetClassSteps x StagedReward x
/// FroudeShare of `e` (0 for a numerical failure). fitness.staged_half_step keeps the smaller of
/// two lives' (sim/evaluate.cpp). Range [0, class_steps].
double StagedBonus(const Evaluation& e, const FitnessDef& def);

/// The "staged" fitness of `e` with `bonus` in place of its own StagedBonus: eq. 1 times
/// FroudeCeilingShare times (1 + bonus).
/// Fitness(e, def) for a staged def is StagedFitness(e, def, StagedBonus(e, def)).
double StagedFitness(const Evaluation& e, const FitnessDef& def, double bonus);

/// The share of the staged reward a body's speed earns: min(1, froude / froude_min)^power, and 1
/// when froude_min is 0 (FitnessDef::staged_froude_min off). Range [0, 1].
double FroudeShare(double froude, double froude_min, double power = 1.0);

/// What the "staged" fitness multiplies eq. 1 by for speed: min(1, sqrt(froude_max / froude)), and 1
/// when froude_max is 0 (FitnessDef::staged_froude_max off). As Fr = (d / t)^2 / (g L), a body
/// faster than the ceiling scores the eq. 1 of a body that covered sqrt(froude_max g L) t, what a
/// body at the ceiling covers in the same life. Range (0, 1].
double FroudeCeilingShare(double froude, double froude_max);

/// The "cycle" fitness's reward: ln(1 + scale/e) / p, with e the return error of the gait's period p
/// (1, 2 or 4): large for a gait that returns to the same state step after step, smaller for a limp
/// or a period doubling, 0 with too few touchdowns to judge. Eq. 1 is multiplied by 1 + this.
double CycleReward(const LimitCycle& c, double scale);

nlohmann::json ToJson(const Evaluation& e);

}  // namespace pdw

namespace pdw {
/// Inverse of ToJson (for checkpoints); throws nlohmann::json::exception on a malformed object.
/// An object without "gait" (written before gait analysis) reads as a default GaitSummary (class
/// `fall`, every descriptor 0).
Evaluation EvaluationFromJson(const nlohmann::json& j);
/// Parses a death reason name; nullopt when unknown.
std::optional<DeathReason> ParseDeathReason(std::string_view name);
}  // namespace pdw
