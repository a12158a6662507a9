#pragma once
// The bifurcation diagram's data as CSV: one row per recorded return of the attractor at each
// parameter value, beside the branch's fixed point there, so that a plot of `stride_variable`
// against `parameter` is the classic diagram (one dot per period-1 value, two past a flip, a smear in
// chaos) and `max_abs` against `parameter` shows where the branch loses stability. Columns are one
// table (kBifurcationColumns), so the header, the rows and the docs cannot drift apart.

#include <string>
#include <string_view>

#include "analysis/continuation.hpp"

namespace pdw {

/// One column of bifurcation.csv: its header and what it holds (docs/analysis.md lists them).
struct BifurcationColumn {
  std::string_view name;
  std::string_view meaning;
  /// The cell of point `p`'s return number `r` (r = -1: the point recorded no returns).
  std::string (*cell)(const ContinuationPoint& p, int r);
};

/// The columns, in file order: parameter, converged, period, residual, max_abs, stable,
/// attractor_period, fell, return_index, stride_variable.
extern const BifurcationColumn kBifurcationColumns[10];

/// The whole file: a header line, then for each point one row per recorded return (or one row with
/// empty return cells if it recorded none). Numbers as %.17g (they read back to the same bits),
/// booleans as 0/1, a missing value (no multipliers, no return) as an empty cell.
std::string BifurcationCsv(const Continuation& c);

}  // namespace pdw
