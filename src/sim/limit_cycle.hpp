#pragma once
// Limit-cycle analysis (the paper's future work E): a Poincaré section at each touchdown of foot A.
// A gait on a period-1 limit cycle returns to the same state at every section crossing; a period-2
// gait (a limp, or the first period doubling) every second crossing, and so on. Pure logic: the
// simulation records the crossings, this code judges them.

#include <array>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/snapshot.hpp"

namespace pdw {

/// The walker's state at one crossing, each component made dimensionless (see Simulation):
/// hip height / l, forward speed / sqrt(g l), angle between the legs (rad), its rate / sqrt(g/l),
/// torso roll (rad), roll rate / sqrt(g/l).
using SectionState = std::array<double, 6>;

struct LimitCycle {
  int crossings = 0;          ///< touchdowns of foot A recorded
  int period = 0;             ///< 1, 2 or 4: the shortest whose return error is within tolerance, else the best; 0 if too few crossings
  std::array<double, 3> return_error{};  ///< mean |s(k+p) - s(k)| over the later half, for p = 1, 2, 4 (-1: too few crossings)
  bool periodic = false;      ///< return_error of `period` within the tolerance
};

/// The section state of the body in `s`, made dimensionless with the leg length `l` (unit: m) and
/// `gravity` (unit: m s^-2).
SectionState SectionOf(const StepSnapshot& s, double l, double gravity);

/// The return error of the cycle's own period; -1 when there is no period (too few crossings).
double PeriodError(const LimitCycle& c);

/// Judges the crossings. `tolerance` is the largest mean return distance (dimensionless) that counts
/// as being on the cycle. The first half of the crossings is the transient and is left out.
LimitCycle AnalyzeLimitCycle(const std::vector<SectionState>& crossings, double tolerance);

nlohmann::json ToJson(const LimitCycle& c);
LimitCycle LimitCycleFromJson(const nlohmann::json& j);

}  // namespace pdw
