#include "reports/search_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "reports/escape.hpp"
#include "reports/gnuplot_script.hpp"

namespace pdw::reports {
namespace {

// The median of `v` (the mean of the middle two for an even count); `v` is reordered.
double Median(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// A figure on the page: three significant digits (the CSV files keep Num's ten).
std::string Short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// The best certified steps a run had reached after `evaluations` bodies (its trace is a staircase).
double ValueAt(const SearchRunResult& r, std::int64_t evaluations) {
  double v = 0;
  for (const auto& [e, best] : r.trace) {
    if (e > evaluations) break;
    v = best;
  }
  return v;
}

}  // namespace

std::vector<SearchGroup> GroupSearchRuns(const std::vector<SearchRunResult>& runs) {
  std::vector<SearchGroup> groups;
  std::map<std::string, std::size_t> index;
  for (const SearchRunResult& r : runs) {
    const auto [it, added] = index.emplace(r.group, groups.size());
    if (added) groups.push_back(SearchGroup{r.group, {}, {}, 0, 0});
    SearchGroup& g = groups[it->second];
    g.runs.push_back(&r);
    g.walkers += r.first_walker >= 0;
    g.runners += r.first_runner >= 0;
  }
  for (SearchGroup& g : groups) {
    // NOTE: only as far as every run of the group went: a run interrupted at a fifth of the budget
    // would otherwise hold the median down (or up) on bodies it never evaluated.
    std::int64_t reach = std::numeric_limits<std::int64_t>::max();
    for (const SearchRunResult* r : g.runs) reach = std::min(reach, r->trace.empty() ? 0 : r->trace.back().first);
    for (const auto& [evaluations, best] : g.runs.front()->trace) {
      if (evaluations > reach) break;
      std::vector<double> values;
      for (const SearchRunResult* r : g.runs) values.push_back(ValueAt(*r, evaluations));
      const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
      g.trace.push_back({evaluations, 0, *lo, *hi});
      g.trace.back().median = Median(values);
    }
  }
  return groups;
}

void WriteSearchComparisonPage(const std::string& dir, const std::vector<SearchRunResult>& runs, std::int64_t budget) {
  const std::vector<SearchGroup> groups = GroupSearchRuns(runs);
  Figure f{"search_certified", "Best certified steps against evaluations",
           "For each algorithm and setting, the median over its seeds (line) and the lowest to highest "
           "(band) of the best certified steps any body had reached (class steps discounted by the return "
           "error, sim/evaluation.hpp) against the bodies evaluated, up to the shortest run of the group.",
           {}};
  std::ostringstream gp;
  gp << Prologue(f.stem, f.title) << "set title " << Quoted(f.title) << "\n"
     << "set xlabel 'evaluations (bodies)'\nset ylabel 'best certified steps so far'\n"
     << "set key inside left top box\nset autoscale xfix\nset style fill transparent solid 0.2 noborder\nplot ";
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const SearchGroup& g = groups[i];
    const std::string file = f.stem + "_" + std::to_string(i + 1) + ".csv";
    std::ostringstream csv;
    csv << "evaluations,median,lowest,highest,runs\n";
    for (const SearchTracePoint& p : g.trace) {
      csv << p.evaluations << ',' << Num(p.median) << ',' << Num(p.lowest) << ',' << Num(p.highest) << ','
          << g.runs.size() << '\n';
    }
    Write(dir, file, csv.str());
    f.data_files.push_back(file);
    const std::string colour = std::to_string(i + 1);
    gp << (i ? ", \\\n     " : "") << Quoted(file) << " using 1:3:4 with filledcurves lc " << colour << " notitle, \\\n     "
       << Quoted(file) << " using 1:2 with steps lw 2 lc " << colour << " title "
       << Quoted(g.name + " (" + std::to_string(g.runs.size()) + " runs)");
  }
  gp << "\n" << Epilogue(f.stem);
  Write(dir, f.stem + ".gp", gp.str());
  RunGnuplot(dir, {f});

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pdw search comparison</title>\n"
    << "<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto}table{border-collapse:collapse}"
    << "td,th{border:1px solid #ccc;padding:3px 8px}td.num{text-align:right}img{max-width:100%}</style></head><body>\n"
    << "<h1>Search comparison</h1>\n<p>Each run judged on its first " << budget
    << " bodies by <code>bench/search_compare</code>: a certified walker (runner) is a body of class walk (run) "
       "with at least 20 class steps whose period-1 or period-2 fixed point <code>pdw analyze</code> finds, every "
       "multiplier inside the unit circle (docs/benchmarks.md, \"Search comparison\").</p>\n"
    << "<table><tr><th>algorithm, setting</th><th>runs</th><th>certified walker</th><th>certified runner</th>"
       "<th>best certified steps: median (lowest to highest)</th><th>wall time, median</th></tr>\n";
  for (const SearchGroup& g : groups) {
    std::vector<double> best, wall;
    for (const SearchRunResult* r : g.runs) {
      best.push_back(r->best_certified_steps);
      wall.push_back(r->wall_time);
    }
    const auto [lo, hi] = std::minmax_element(best.begin(), best.end());
    const double low = *lo, high = *hi;
    const std::size_t n = g.runs.size();
    h << "<tr><td>" << HtmlText(g.name) << "</td><td class=\"num\">" << n << "</td><td class=\"num\">" << g.walkers
      << " of " << n << "</td><td class=\"num\">" << g.runners << " of " << n << "</td><td class=\"num\">"
      << Short(Median(best)) << " (" << Short(low) << " to " << Short(high) << ")</td><td class=\"num\">"
      << Short(Median(wall)) << " s</td></tr>\n";
  }
  h << "</table>\n<h2>" << HtmlText(f.title) << "</h2>\n<p>" << HtmlText(f.caption) << "</p>\n"
    << "<p><img src=\"" << f.stem << ".png\" alt=\"" << HtmlText(f.title) << "\"></p>\n<p>Files: <a href=\"" << f.stem
    << ".svg\">SVG</a>, <a href=\"" << f.stem << ".gp\">gnuplot script</a>";
  for (const std::string& file : f.data_files) h << ", <a href=\"" << file << "\">" << file << "</a>";
  h << ".</p>\n<h2>Runs</h2>\n<table><tr><th>run</th><th>algorithm, setting</th><th>bodies</th><th>best certified steps</th>"
       "<th>first certified walker</th><th>first certified runner</th><th>wall time</th></tr>\n";
  auto id = [](std::int64_t v) { return v < 0 ? std::string("none") : std::to_string(v); };
  for (const SearchRunResult& r : runs) {
    h << "<tr><td>" << HtmlText(r.run) << "</td><td>" << HtmlText(r.group) << "</td><td class=\"num\">" << r.evaluations
      << "</td><td class=\"num\">" << Short(r.best_certified_steps) << "</td><td class=\"num\">" << id(r.first_walker)
      << "</td><td class=\"num\">" << id(r.first_runner) << "</td><td class=\"num\">" << Short(r.wall_time)
      << " s</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  Write(dir, "index.html", h.str());
}

}  // namespace pdw::reports
