#pragma once
// JSON of the analysis results, with the keys `pdw analyze --json` prints (issue 9): `fixed_point`,
// `floquet`, `robustness` entries and the sweep. Non-finite numbers (a residual of +inf where the
// map failed) are written as null, as nlohmann::json does.

#include <nlohmann/json_fwd.hpp>

#include "analysis/continuation.hpp"
#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/robustness.hpp"

namespace pdw {

/// {converged, period, state, residual, iterations} (+ failure when not converged).
nlohmann::json ToJson(const FixedPoint& f);
/// {multipliers: [[re, im], ...], max_abs, stable, neutral: [{name, declared, measured, invariance_error}]}.
nlohmann::json ToJson(const Floquet& f);
/// {largest, smallest_failing, saturated, trials}.
nlohmann::json ToJson(const BisectionResult& b);
/// {fraction, standard_error, passed, samples}.
nlohmann::json ToJson(const FractionEstimate& f);
/// {points: [{parameter, fixed_point, floquet, attractor_period, fell, returns, attractor_orbit,
/// attractor_floquet}], bifurcations:
/// [{kind, from, to, estimate}]}.
nlohmann::json ToJson(const Continuation& c);

}  // namespace pdw
