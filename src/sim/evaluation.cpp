#include "sim/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace pdw {

std::string_view ToString(DeathReason r) {
  switch (r) {
    case DeathReason::kTimeout: return "timeout";
    case DeathReason::kTorsoContact: return "hip_touched";
    case DeathReason::kUpperLegContact: return "upper_leg_touched";
    case DeathReason::kArmContact: return "arm_touched";
    case DeathReason::kLegAboveTorso: return "leg_above_torso";
    case DeathReason::kStalled: return "stalled";
    case DeathReason::kNonFinite: return "non_finite";
    case DeathReason::kExploded: return "exploded";
  }
  return "unknown";
}

double Fitness(const Evaluation& e, const FitnessDef& def) {
  if (IsNumericalFailure(e.death)) return 0.0;
  const double hip = std::max(e.avg_hip, def.hip_floor);
  const double roll = std::max(e.avg_roll, def.roll_floor);
  double f = e.distance * (e.steps + def.epsilon) * (1.0 / hip) * std::log1p(1.0 / roll) *
             std::log1p(e.lifetime);
  if (def.function == "running") {
    f *= std::log1p(1.0 / std::max(std::abs(e.froude - def.froude_target), def.froude_floor));
  }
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
  };
}

}  // namespace pdw
