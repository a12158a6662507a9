#include "reports/champion_gait.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "analysis/bifurcation_csv.hpp"
#include "core/input_error.hpp"
#include "evo/run_directory.hpp"
#include "evo/run_format.hpp"
#include "sim/evaluate.hpp"
#include "walker_analysis/walker_analysis.hpp"

namespace pdw::reports {

namespace fs = std::filesystem;

namespace {

/// The cell as a number (the whole cell, as from_chars reads it: "inf" and "nan" included), or
/// nullopt.
std::optional<double> CellNumber(std::string_view cell) {
  double v = 0;
  const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return v;
}

/// Checks a bifurcation.csv that pdw analyze wrote: its header is the one column table's, every row
/// has as many cells, and each cell is what its column holds (docs/analysis.md). Its cells reach
/// gnuplot only as data, so this is not about safety: a forged cell (text, inf, a period of -3)
/// made gnuplot fail after the report had written its other figures, exit 1 with gnuplot's words.
/// Returns what the file holds to draw: multipliers of the branch, recorded returns (a sweep that
/// found no gait at any slope has neither, and pdw analyze draws no diagram of it).
BifurcationSeries CheckBifurcationCsv(const std::string& path) {
  std::string header;
  for (const BifurcationColumn& c : kBifurcationColumns) header += (header.empty() ? "" : ",") + std::string(c.name);
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || line != header) {
    ThrowInputError(path, 1, "header", "is not the header pdw analyze writes (" + header + ")");
  }
  const long columns = static_cast<long>(std::size(kBifurcationColumns));
  BifurcationSeries drawable;
  for (int n = 2; std::getline(in, line); ++n) {
    const long cells = 1 + static_cast<long>(std::count(line.begin(), line.end(), ','));
    if (cells != columns) {
      ThrowInputError(path, n, "row", std::to_string(cells) + " cells, expected " + std::to_string(columns));
    }
    std::vector<std::string> cell;
    std::stringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cell.push_back(c);
    cell.resize(static_cast<std::size_t>(columns));  // a trailing empty cell
    // NOTE: by position, in kBifurcationColumns' order (the header was just checked to be it).
    auto refuse = [&](std::size_t i, const std::string& allowed) {
      ThrowInputError(path, n, std::string(kBifurcationColumns[i].name), "'" + cell[i] + "' is not " + allowed);
    };
    auto flag = [&](std::size_t i, bool may_be_empty) {
      if ((may_be_empty && cell[i].empty()) || cell[i] == "0" || cell[i] == "1") return;
      refuse(i, may_be_empty ? "0, 1 or empty" : "0 or 1");
    };
    auto whole = [&](std::size_t i, double lo, double hi, const std::string& allowed) {
      const std::optional<double> v = CellNumber(cell[i]);
      if (!v || !(*v >= lo && *v <= hi) || *v != std::floor(*v)) refuse(i, allowed);  // nan fails the range
    };
    auto finite = [&](std::size_t i, bool may_be_empty, double lo) {
      if (may_be_empty && cell[i].empty()) return;
      const std::optional<double> v = CellNumber(cell[i]);
      if (!v || !std::isfinite(*v) || *v < lo) {
        const std::string range = lo == 0 ? "a finite number >= 0" : "a finite number";
        refuse(i, may_be_empty ? range + " or empty" : range);
      }
    };
    finite(0, false, -std::numeric_limits<double>::infinity());  // parameter
    flag(1, false);                                              // converged
    whole(2, 1, 1000, "a whole number in [1, 1000]");            // period
    if (const std::optional<double> r = CellNumber(cell[3]); !r || !(*r >= 0)) {
      refuse(3, "a number >= 0 (inf where the map failed)");     // residual
    }
    finite(4, true, 0);                                          // max_abs
    flag(5, true);                                               // stable
    auto together = [&](std::size_t a, std::size_t b) {
      if (cell[a].empty() == cell[b].empty()) return;
      const std::string name_a(kBifurcationColumns[a].name), name_b(kBifurcationColumns[b].name);
      ThrowInputError(path, n, name_b,
                      (cell[b].empty() ? "empty beside " + name_a + " '" + cell[a] + "'"
                                       : "'" + cell[b] + "' beside an empty " + name_a) +
                          " (both are given, or neither)");
    };
    together(4, 5);
    if (cell[6] != "0" && cell[6] != "1" && cell[6] != "2" && cell[6] != "4") refuse(6, "0, 1, 2 or 4");
    flag(7, false);                                              // fell
    if (!cell[8].empty()) whole(8, 0, 1e9, "a whole number in [0, 1000000000] or empty");  // return_index
    finite(9, true, -std::numeric_limits<double>::infinity());  // stride_variable
    together(8, 9);
    drawable.branch = drawable.branch || !cell[4].empty();  // the line plots max_abs
    drawable.returns = drawable.returns || !cell[8].empty();
  }
  return drawable;
}

}  // namespace

ChampionBody LoadChampionBody(const RunData& run) {
  ChampionBody b;
  b.title = run.name + " champion";
  b.config = run.config;
  const std::string champion = (fs::path(run.dir) / kChampionFile).string();
  b.genome = GenomeFromJson(ChampionGenesJson(ReadChampion(champion)), b.config, champion);
  const fs::path sweep = fs::path(run.dir) / kRunAnalysisDir / "bifurcation.csv";
  // NOTE: a sweep with nothing to draw (no gait at any slope) is pdw analyze's own output, not an
  // error: the report, like pdw analyze, draws no diagram of it (gnuplot failed on its empty plot).
  if (fs::is_regular_file(sweep)) {
    b.swept = true;
    b.bifurcation = CheckBifurcationCsv(sweep.string());
    if (b.bifurcation.Any()) b.bifurcation_csv = sweep.string();
  }
  return b;
}

void LifeRecorder::OnStart(const Simulation& sim) { Record(sim.snapshot(), true); }

void LifeRecorder::OnStep(const Simulation& sim) { Record(sim.snapshot(), ++steps_ % every_ == 0); }

void LifeRecorder::Record(const StepSnapshot& s, bool sample) {
  if (sample) {
    phase.push_back({s.time, s.inter_leg_angle, s.inter_leg_rate});
    energy.push_back({s.time, s.energy.kinetic, s.energy.potential, s.energy.elastic});
    springs.push_back({s.time, -s.feet[0].leg_extension, -s.feet[1].leg_extension});
  }
  for (int f = 0; f < 2; ++f) {
    if (s.feet[f].in_contact && start_[f] < 0) start_[f] = s.time;
    if (!s.feet[f].in_contact && start_[f] >= 0) {
      contacts.push_back({f, start_[f], s.time});
      start_[f] = -1;
    }
  }
}

void LifeRecorder::OnEnd(const Simulation& sim, const Evaluation&) {
  for (int f = 0; f < 2; ++f) {
    if (start_[f] >= 0) contacts.push_back({f, start_[f], sim.time()});
  }
}

ChampionGait AnalyzeChampion(const ChampionBody& body, int threads) {
  WalkerAnalysisOptions options;
  options.robustness = false;
  options.threads = threads;
  const WalkerAnalysis a = AnalyzeWalker(body.genome, body.config, options);
  ChampionGait g;
  g.gait_class = std::string(ToString(a.evaluation.gait.gait));
  g.class_steps = a.evaluation.gait.class_steps;
  g.has_section = a.has_section;
  g.converged = a.fixed_point.converged;
  g.period = a.fixed_point.period;
  g.residual = a.fixed_point.residual;
  g.max_abs = a.floquet.max_abs;
  g.certified = IsCertified(a);
  g.verdict = a.verdict;
  g.time_step = body.config.world.time_step;
  if (g.certified) {
    const WalkerAnalysis half = AnalyzeAtHalfTheStep(body.genome, body.config, a, options);
    g.half_step_analysed = true;
    g.half_certified = CertifiedAtBothSteps(a, half);
    g.half_orbit_certified = OrbitCertifiedAtBothSteps(a, half);
    g.half_verdict = half.verdict;
    if (g.half_certified && body.config.evolution.certify_quarter_step) {
      const WalkerAnalysis quarter = AnalyzeAtAQuarterOfTheStep(body.genome, body.config, half, options);
      g.quarter_step_analysed = true;
      g.quarter_certified = CertifiedAtBothSteps(half, quarter);
      g.quarter_orbit_certified = OrbitCertifiedAtBothSteps(half, quarter);
      g.quarter_verdict = quarter.verdict;
    }
  }

  AnalysisFigureData& d = g.figures;
  d.title = body.title;
  d.multipliers = a.floquet.multipliers;
  // The inter-leg angle, wherever the body's section keeps it, as pdw analyze plots it.
  const int k = a.stride_variable;
  if (k >= 0) {
    for (const Eigen::VectorXd& x : a.crossings) d.returns.push_back(x(k));
    if (a.fixed_point.converged) d.fixed_value = a.fixed_point.state(k);
  }
  // The life once more with the recorder: AnalyzeWalker takes no observer, and the same genome and
  // config give the same life bit for bit.
  LifeRecorder life;
  Evaluate(body.genome, body.config, &life);
  d.phase = std::move(life.phase);
  d.contacts = std::move(life.contacts);
  d.energy = std::move(life.energy);
  d.springs = std::move(life.springs);
  d.bifurcation = body.bifurcation;
  return g;
}

std::vector<Figure> WriteChampionGaitFigures(const std::string& dir, const ChampionBody& body,
                                             const ChampionGait& gait) {
  // The folder is the report's own (gait/ of a marked report folder): an earlier report's figure
  // that this one does not draw (a sweep since removed, an orbit no longer found) must not remain.
  for (const char* stem : kAnalysisFigureStems) {
    for (const char* ext : {".csv", ".gp", ".png", ".svg"}) fs::remove(fs::path(dir) / (std::string(stem) + ext));
  }
  if (!body.bifurcation_csv.empty()) {
    fs::copy_file(body.bifurcation_csv, fs::path(dir) / "bifurcation.csv", fs::copy_options::overwrite_existing);
  }
  return WriteAnalysisFigures(dir, gait.figures);
}

}  // namespace pdw::reports
