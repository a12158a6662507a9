#pragma once
// The figures of `pdw analyze --out DIR` (docs/analysis.md): the phase portrait of the inter-leg
// angle against its rate (the paper's Fig. 2), the return map of the stride variable, the Floquet
// multipliers on the unit circle, the gait diagram of foot contacts over time, energy against time,
// the leg springs' compression, and, after a sweep, the bifurcation diagram. Each as STEM.csv,
// STEM.gp, STEM.png and STEM.svg, as the report's. `pdw report` draws the same figures for each
// champion (reports/champion_gait.hpp), so each is written once, here.

#include <array>
#include <complex>
#include <limits>
#include <string>
#include <vector>

#include "reports/figures.hpp"

namespace pdw::reports {

/// Which series of a slope sweep's bifurcation.csv have points. NOTE: each series is drawn only when
/// it has one: gnuplot fails ("all points y2 value undefined") on a series without a valid point,
/// as in a sweep whose attractor was recorded but whose branch never converged.
struct BifurcationSeries {
  bool returns = false;  ///< some recorded return (the attractor's dots)
  bool branch = false;   ///< some multipliers of the branch (the max |multiplier| line: max_abs's cells)
  bool Any() const { return returns || branch; }
};

struct AnalysisFigureData {
  std::string title;                                ///< the body's name, shown in every title
  std::vector<std::complex<double>> multipliers;    ///< empty when no orbit was found
  std::vector<double> returns;                      ///< the inter-leg angle at each touchdown of foot A (rad)
  double fixed_value = std::numeric_limits<double>::quiet_NaN();  ///< the orbit's value of it
  struct Sample {
    double time, angle, rate;                       ///< (s, rad, rad s^-1)
  };
  std::vector<Sample> phase;                        ///< the life, sampled
  struct Contact {
    int foot;                                       ///< 0 left, 1 right
    double start, end;                              ///< (s)
  };
  std::vector<Contact> contacts;                    ///< every interval a foot touched the incline
  struct Energy {
    double time, kinetic, potential, elastic;       ///< (s, J, J, J); potential is zero at the slope's origin
  };
  std::vector<Energy> energy;                       ///< the life, sampled; empty: no energy figure
  struct Springs {
    double time, left, right;                       ///< (s, m, m): each leg spring's compression, positive shorter
  };
  std::vector<Springs> springs;                     ///< the life, sampled; empty: no spring figure
  /// What dir's bifurcation.csv (pdw analyze --sweep) holds to draw; nothing: no diagram.
  BifurcationSeries bifurcation;
};

/// Every stem WriteAnalysisFigures may write (each as .csv, .gp, .png, .svg), for callers that must
/// know in advance which files they will replace.
inline constexpr std::array<const char*, 7> kAnalysisFigureStems = {
    "phase_portrait", "return_map", "multipliers", "gait_diagram", "energy", "leg_springs", "bifurcation"};

/// Writes the figures' data and scripts into `dir` (which exists). Run them with RunGnuplot.
std::vector<Figure> WriteAnalysisFigures(const std::string& dir, const AnalysisFigureData& d);

}  // namespace pdw::reports
