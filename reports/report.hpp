#pragma once
// pdw report: one index.html for one or more run directories, with every figure as PNG and SVG, the
// CSV and gnuplot script behind it, the champion's genome and metrics, and its video and filmstrip.
// The page uses relative links only and inline CSS, so it works opened straight from disk.

#include <string>
#include <vector>

namespace pdw::reports {

struct ReportOptions {
  /// The pdw executable whose `render` subcommand makes the champion's video and filmstrip; empty
  /// (or one without `render`) leaves them out and the page says "video not available".
  std::string pdw_binary;
  bool render = true;       ///< false: never call the renderer (copies from the run directory still happen)
  int density_bins = 50;    ///< Fig. 7's fitness bins over [0, 100] percent (range [2, 1000])
  /// Each champion's gait figures (reports/champion_gait.hpp): its life re-simulated and its limit
  /// cycle searched (and again at half the time step when certified there, and at a quarter when
  /// the run asked its certificate that step), a few seconds a run, on up to hardware_concurrency()
  /// threads.
  bool gait = true;
};

/// What was written, for the command's summary line and for tests.
struct ReportResult {
  std::string index_html;              ///< OUT/index.html
  std::vector<std::string> run_folders;///< OUT/<label> for each run, in the order given
  int figures = 0;                     ///< figures drawn (each as PNG and SVG)
  int videos = 0;                      ///< champions with a video on the page
};

/// Builds the report of `run_dirs` into `out_dir` (created if needed). Reads only the run files;
/// throws InputError for a missing or corrupt run file, or for an `out_dir` that holds files of
/// someone else's (it must be new, empty, or marked `.pdw-report` by an earlier report) or holds one
/// of the runs, all before anything is written; throws std::runtime_error when gnuplot fails.
ReportResult BuildReport(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                         const ReportOptions& options);

}  // namespace pdw::reports
