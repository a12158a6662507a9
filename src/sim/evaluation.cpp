#include "sim/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace pdw {

std::string_view ToString(DeathReason r) {
  const auto i = static_cast<std::size_t>(r);
  return i < kDeathReasonNames.size() ? kDeathReasonNames[i] : "unknown";
}

double CycleReward(const LimitCycle& c, double scale) {
  if (c.period == 0) return 0.0;
  const double error = PeriodError(c);
  // The shape of eq. 2: a decaying reward as the error approaches zero, floored so it stays finite.
  return std::log1p(scale / std::max(error, 1e-9 * scale)) / c.period;
}

double CertifiedReward(const LimitCycle& c, double scale) {
  const double error = PeriodError(c);
  // NOTE: no period (fewer than five touchdowns of foot A) is no evidence of a cycle: no reward,
  // rather than the benefit of the doubt a wheel or a few lucky strides would collect.
  if (!(error >= 0.0)) return 0.0;
  return 1.0 / (1.0 + error / scale);
}

int TargetClassSteps(const GaitSummary& g, TargetGait target) {
  switch (target) {
    case TargetGait::kAny: return g.class_steps;
    case TargetGait::kWalk: return g.gait == GaitClass::kWalk ? g.class_steps : 0;
    case TargetGait::kRun: return g.gait == GaitClass::kRun ? g.class_steps : 0;
  }
  return 0;
}

double CertifiedSteps(const Evaluation& e, double scale, TargetGait target) {
  const double error = PeriodError(e.limit_cycle);
  if (!(error >= 0.0)) return 0.0;  // as CertifiedReward
  // NOTE: steps / (1 + e / scale) rather than steps x CertifiedReward: one rounding, not two.
  return static_cast<double>(TargetClassSteps(e.gait, target)) / (1.0 + error / scale);
}

double StabilityReward(double contraction) {
  if (!(contraction >= 0.0)) return 0.5;
  // NOTE: rho^16 and not a step: a contraction is estimated from a dozen noisy returns, so a body
  // just inside the unit circle is not sure to be stable, nor one just outside to be unstable.
  const double r2 = contraction * contraction, r4 = r2 * r2, r8 = r4 * r4;
  return 1.0 / (1.0 + r8 * r8);
}

double StagedReward(const LimitCycle& c, double scale) {
  return CertifiedReward(c, scale) * StabilityReward(c.contraction);
}

double FroudeShare(double froude, double froude_min, double power) {
  if (!(froude_min > 0.0)) return 1.0;
  const double share = std::clamp(froude / froude_min, 0.0, 1.0);
  // power 1 returns the share itself, so the proportional share's fitnesses stay bit for bit.
  return power == 1.0 ? share : std::pow(share, power);
}

double FroudeCeilingShare(double froude, double froude_max) {
  if (!(froude_max > 0.0) || !(froude > froude_max)) return 1.0;
  return std::sqrt(froude_max / froude);
}

double StagedBonus(const Evaluation& e, const FitnessDef& def) {
  if (IsNumericalFailure(e.death)) return 0.0;
  return TargetClassSteps(e.gait, def.target_gait) * StagedReward(e.limit_cycle, def.certified_scale) *
         FroudeShare(e.froude, def.staged_froude_min, def.staged_froude_power);
}

namespace {

/// Eq. 1, the product every fitness but certified_steps is built on.
double Eq1(const Evaluation& e, const FitnessDef& def) {
  const double hip = std::max(e.avg_hip, def.hip_floor);
  const double roll = std::max(e.avg_roll, def.roll_floor);
  return e.distance * (e.steps + def.epsilon) * (1.0 / hip) * std::log1p(1.0 / roll) * std::log1p(e.lifetime);
}

}  // namespace

double StagedFitness(const Evaluation& e, const FitnessDef& def, double bonus) {
  if (IsNumericalFailure(e.death)) return 0.0;
  // The share is 1 when off, and x * 1 is x: every staged fitness without the key is as before.
  const double f = Eq1(e, def) * (1.0 + bonus) * FroudeCeilingShare(e.froude, def.staged_froude_max);
  return std::isfinite(f) ? f : 0.0;
}

double Fitness(const Evaluation& e, const FitnessDef& def) {
  if (IsNumericalFailure(e.death)) return 0.0;
  if (def.function == FitnessFunction::kCertifiedSteps) {
    const double c = CertifiedSteps(e, def.certified_scale, def.target_gait);
    return std::isfinite(c) ? c : 0.0;
  }
  if (def.function == FitnessFunction::kStaged) return StagedFitness(e, def, StagedBonus(e, def));
  double f = Eq1(e, def);
  switch (def.function) {
    case FitnessFunction::kWalking: break;
    case FitnessFunction::kRunning:
      f *= std::log1p(1.0 / std::max(std::abs(e.froude - def.froude_target), def.froude_floor));
      break;
    case FitnessFunction::kCycle: f *= 1.0 + CycleReward(e.limit_cycle, def.cycle_scale); break;
    case FitnessFunction::kCertifiedSteps: break;  // returned above: it is not built on eq. 1
    case FitnessFunction::kStaged: break;  // returned above
  }
  // NOTE: finite for every valid config (the FitnessDef floors, see core/config_fields.hpp); the
  // guard is for a state that diverged without being caught as a numerical failure.
  return std::isfinite(f) ? f : 0.0;
}

nlohmann::json ToJson(const Evaluation& e) {
  return {
      {"steps", e.steps},
      {"distance", e.distance},
      {"lifetime", e.lifetime},
      {"avg_hip", e.avg_hip},
      {"avg_roll", e.avg_roll},
      {"froude", e.froude},
      {"flight_time", e.flight_time},
      {"fitness", e.fitness},
      {"death_reason", std::string(ToString(e.death))},
      {"energy", {{"initial", e.energy.initial}, {"final", e.energy.final}, {"max_rise", e.energy.max_rise}}},
      {"engine_messages", e.engine_messages},
      {"contacts_dropped", e.contacts_dropped},
      {"limit_cycle", ToJson(e.limit_cycle)},
      {"gait", ToJson(e.gait)},
  };
}

}  // namespace pdw

namespace pdw {

std::optional<DeathReason> ParseDeathReason(std::string_view name) {
  for (int i = 0; i <= static_cast<int>(DeathReason::kExploded); ++i) {
    if (ToString(static_cast<DeathReason>(i)) == name) return static_cast<DeathReason>(i);
  }
  return std::nullopt;
}

Evaluation EvaluationFromJson(const nlohmann::json& j) {
  Evaluation e;
  e.steps = j.at("steps").get<int>();
  e.distance = j.at("distance").get<double>();
  e.lifetime = j.at("lifetime").get<double>();
  e.avg_hip = j.at("avg_hip").get<double>();
  e.avg_roll = j.at("avg_roll").get<double>();
  e.froude = j.at("froude").get<double>();
  e.flight_time = j.at("flight_time").get<double>();
  e.fitness = j.at("fitness").get<double>();
  const auto death = ParseDeathReason(j.at("death_reason").get<std::string>());
  if (!death) throw nlohmann::json::other_error::create(501, "unknown death_reason", &j);
  e.death = *death;
  e.energy.initial = j.at("energy").at("initial").get<double>();
  e.energy.final = j.at("energy").at("final").get<double>();
  e.energy.max_rise = j.at("energy").at("max_rise").get<double>();
  e.engine_messages = j.value("engine_messages", 0);
  e.contacts_dropped = j.value("contacts_dropped", 0);
  if (j.contains("limit_cycle")) e.limit_cycle = LimitCycleFromJson(j.at("limit_cycle"));
  if (j.contains("gait")) {
    e.gait = GaitSummaryFromJson(j.at("gait"));
    e.gait.distance = e.distance;
  }
  return e;
}

}  // namespace pdw
