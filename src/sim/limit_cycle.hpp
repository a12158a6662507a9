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
  /// Per-stride contraction of the returns to the cycle (ContractionOf), measured only when a fitness
  /// needs it (Simulation::Result); -1: not measured or too few crossings. Written to JSON only when
  /// measured, so the files of every other fitness are as before (unit: 1, >= 0).
  double contraction = -1.0;
};

/// The per-stride contraction of the crossings onto their cycle of period `period` (1, 2 or 4): with
/// d_k = |s(k + p) - s(k)| over the later half, exp of the least-squares slope of ln d_k against k.
/// On a stable cycle the returns shrink geometrically and this estimates max |multiplier|^(1/p) of
/// the p-stride map (below 1); on an unstable one, or a body drifting off, they grow (above 1).
/// Differences below `floor` (rounding: the body is on its cycle) end the fit. -1 when fewer than
/// four differences are left to fit (too few crossings, or a period of 0).
double ContractionOf(const std::vector<SectionState>& crossings, int period, double floor = 1e-9);

/// The section state of the body in `s`, made dimensionless with the leg length `l` (unit: m) and
/// `gravity` (unit: m s^-2).
SectionState SectionOf(const StepSnapshot& s, double l, double gravity);

/// The return error of the cycle's own period; -1 when there is no period (too few crossings).
double PeriodError(const LimitCycle& c);

/// The life keeps to a cycle a certificate accepts: it repeats at period 1 or 2 within the
/// tolerance it was judged with (LimitCycle::periodic). The stop_certified candidates' screen, and
/// the certify hook's first judgement of the life at half the time step
/// (refine/champion_certification.cpp; the certificate itself asks LifeKeepsToTheOrbit).
inline bool RepeatsAtPeriodOneOrTwo(const LimitCycle& c) { return c.periodic && (c.period == 1 || c.period == 2); }

/// Judges the crossings. `tolerance` is the largest mean return distance (dimensionless) that counts
/// as being on the cycle. The first half of the crossings is the transient and is left out.
LimitCycle AnalyzeLimitCycle(const std::vector<SectionState>& crossings, double tolerance);

nlohmann::json ToJson(const LimitCycle& c);
LimitCycle LimitCycleFromJson(const nlohmann::json& j);

}  // namespace pdw
