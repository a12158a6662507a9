#pragma once
// The search comparison's page (issue 10, `make -f Makefile.experiments search-compare`): what
// bench/search_compare measured of each run, gathered per algorithm and setting: the median and the
// spread over seeds of the best certified steps against evaluations, one line per group, and the
// success rates in a table, as one offline page (index.html, the figure as PNG and SVG with its CSV
// and gnuplot script).

#include <cstdint>
#include <string>
#include <vector>

#include "reports/figures.hpp"

namespace pdw::reports {

/// One run as search_compare judged it on its first `budget` bodies.
struct SearchRunResult {
  std::string run;                     ///< the run directory as given
  std::string group;                   ///< bench/search_compare's: "cmaes_free (cmaes, slope evolved)"
  std::int64_t evaluations = 0;        ///< bodies judged (at most the budget)
  double best_certified_steps = 0;
  std::int64_t first_walker = -1;      ///< id of the first certified walker, -1 when none
  std::int64_t first_runner = -1;      ///< id of the first certified runner, -1 when none
  double wall_time = 0;                ///< unit: s, on the machine that ran it
  /// (evaluations, best certified steps so far) in increasing evaluations.
  std::vector<std::pair<std::int64_t, double>> trace;
};

/// The runs of one group at one evaluation count.
struct SearchTracePoint {
  std::int64_t evaluations = 0;
  double median = 0, lowest = 0, highest = 0;  ///< over the group's runs
};

struct SearchGroup {
  std::string name;                    ///< "ALGORITHM, SETTING"
  std::vector<const SearchRunResult*> runs;
  /// At every evaluation count of the first run's trace up to the shortest run's last: a run that
  /// stopped early is never compared on bodies it did not evaluate.
  std::vector<SearchTracePoint> trace;
  int walkers = 0, runners = 0;        ///< runs that found a certified walker, a certified runner
};

/// Groups `runs` by their group name, in the order each name first appears.
std::vector<SearchGroup> GroupSearchRuns(const std::vector<SearchRunResult>& runs);

/// Writes into `dir` (which must exist) search_certified.{csv,gp,png,svg} and index.html: the
/// figure and a table per group (runs, certified walkers and runners found, best certified steps'
/// median and range, wall time's median). Run names reach the page and the script only escaped.
/// Throws std::runtime_error when gnuplot fails (reports/figures.hpp, RunGnuplot).
void WriteSearchComparisonPage(const std::string& dir, const std::vector<SearchRunResult>& runs, std::int64_t budget);

}  // namespace pdw::reports
