#pragma once
// Periodic orbits of a stride map by Newton's method: a fixed point of the k-fold map F^k (k = 1, 2,
// 4 for period 1, 2 and 4 gaits), the Jacobian by central finite differences, damped by a
// backtracking line search on the residual. Methods and tolerances: docs/analysis.md.

#include <string>
#include <vector>

#include "analysis/stride_map.hpp"

namespace pdw {

/// How the fixed point is searched. Defaults suit a smooth map computed to machine precision; a
/// simulated walker's map is noisier (contact, a finite time step), so its caller sets `tolerance`
/// and `relative_step` from the noise it observes (docs/analysis.md).
struct NewtonOptions {
  int period = 1;              ///< k >= 1: solve F^k(x) = x (1, 2, 4 for the gaits the issue names)
  double tolerance = 1e-10;    ///< converged when the residual (scaled max norm of F^k(x) - x) <= this, > 0
  int max_iterations = 30;     ///< Newton steps, >= 1
  int max_halvings = 12;       ///< line-search halvings of a step before giving up, >= 0
  /// Finite-difference step per coordinate: h_i = relative_step * max(|x_i|, scale_i).
  /// NOTE: cbrt(DBL_EPSILON) = 6.06e-6 balances the O(h^2) truncation of central differences
  /// against the O(eps/h) rounding; with a map of relative noise eta use about cbrt(eta).
  double relative_step = 6.0554544523933395e-06;
  /// Singular values of (DF^k - I) below this fraction of the largest are treated as zero, so a
  /// neutral direction (a multiplier at 1 from a symmetry) makes the step minimal-norm rather
  /// than infinite. In (0, 1).
  double rank_tolerance = 1e-8;
  SectionScale scale;          ///< units of the residual and of the steps (empty: all ones)
  /// Threads for the 2n returns of each Jacobian, >= 1 (the map must then be safe to call from
  /// several threads at once). The result does not depend on it.
  int threads = 1;
};

/// Why a search stopped without converging ("" when it converged).
/// "map_failed": no return from the guess; "jacobian_failed": no return on either side of some
/// coordinate; "line_search_failed": no damped step reduced the residual; "max_iterations".
using NewtonFailure = std::string;

/// The result of a search. JSON (analysis_json.hpp): `fixed_point` {converged, period, state,
/// residual, iterations}.
struct FixedPoint {
  bool converged = false;
  int period = 0;              ///< the orbit's least period (a divisor of the requested k), or k if not converged
  Eigen::VectorXd state;       ///< the last iterate: the fixed point if converged (section coordinates)
  double residual = 0;         ///< scaled max norm of F^period(state) - state; +inf if the map failed there
  int iterations = 0;          ///< Newton steps taken
  int map_evaluations = 0;     ///< returns of F computed (a stride each: the cost)
  NewtonFailure failure;       ///< "" when converged
  /// DF^period at `state` by central differences (one-sided where one side fails), computed
  /// after convergence; empty when not converged. Its eigenvalues are the Floquet multipliers.
  Eigen::MatrixXd jacobian;
  /// The orbit's states, F^j(state) for j = 0 .. period - 1, when converged.
  std::vector<Eigen::VectorXd> orbit;
};

/// The Jacobian of F^k at x by central differences, given f0 = F^k(x) (used where one side
/// fails). nullopt when both sides of some coordinate fail. Adds the returns computed to
/// `*map_evaluations` if given.
std::optional<Eigen::MatrixXd> FiniteDifferenceJacobian(const StrideMap& map, const Eigen::VectorXd& x,
                                                        const Eigen::VectorXd& f0, int k,
                                                        const NewtonOptions& options,
                                                        int* map_evaluations = nullptr);

/// Newton's method for F^k(x) = x, k = options.period, from `guess`. On convergence the least
/// period d of the orbit is found (the smallest divisor of k with a residual within tolerance) and
/// the Jacobian is that of F^d: a period-1 gait found on the 2-fold map is reported as period 1.
/// Throws std::invalid_argument on options out of range.
FixedPoint FindFixedPoint(const StrideMap& map, const Eigen::VectorXd& guess, const NewtonOptions& options);

/// Checks `options` field by field; throws std::invalid_argument naming the field, value and range.
void Validate(const NewtonOptions& options, Eigen::Index dimension);

}  // namespace pdw
