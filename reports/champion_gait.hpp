#pragma once
// The gait of each run's champion on the report page (docs/reports.md, "The champion's gait"): its
// life re-simulated from the run's own files (config.yaml and champion.json, through the one
// evaluation road, so it is the life evolution scored), its class, and its limit cycle found by the
// walker analysis (AnalyzeWalker with robustness off: the fixed point and its Floquet multipliers),
// drawn by the figures of `pdw analyze --out` (reports/analysis_figures.hpp). A slope sweep costs
// tens of seconds, so the report does not run one: it draws the bifurcation diagram that
// `pdw analyze --out RUN_DIR/analysis --sweep ...` left in the run directory, if any.

#include <string>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "reports/analysis_figures.hpp"
#include "reports/run_data.hpp"
#include "sim/simulation.hpp"
#include "sim/snapshot.hpp"

namespace pdw::reports {

/// Where `pdw analyze --out` leaves a sweep inside a run directory, relative to it.
inline constexpr const char* kRunAnalysisDir = "analysis";

/// The champion as a body to simulate, read (and checked) before the report writes anything.
struct ChampionBody {
  std::string title;        ///< the run's name and "champion", for the figures' titles
  Genome genome;            ///< champion.json's genes; missing optional genes from the config
  Config config;            ///< the run's resolved config
  /// RUN_DIR/analysis/bifurcation.csv when a sweep left one with something to draw (its header
  /// and every cell checked), else empty.
  std::string bifurcation_csv;
  /// RUN_DIR/analysis/bifurcation.csv exists and is pdw analyze's (with or without a gait to draw).
  bool swept = false;
  /// What that file holds to draw (nothing when bifurcation_csv is empty).
  BifurcationSeries bifurcation;
};

/// Reads the champion's genome the way `pdw render --run RUN --champion` does. Throws InputError
/// naming the file for genes out of range, or for a bifurcation.csv whose header or rows are not
/// the ones `pdw analyze` writes.
ChampionBody LoadChampionBody(const RunData& run);

/// What the page says of the champion's gait, and the data of its figures.
struct ChampionGait {
  std::string gait_class;   ///< GaitClass name of the re-simulated life ("walk", "run", ...)
  int class_steps = 0;      ///< strides that belong to the class
  bool has_section = false; ///< the life had a touchdown to start the orbit search from
  bool converged = false;   ///< a periodic orbit of the stride map was found
  int period = 0;           ///< its period in strides (when converged)
  double residual = 0;      ///< scaled max norm of the orbit's return error
  double max_abs = 0;       ///< largest |Floquet multiplier| (when converged)
  bool certified = false;   ///< converged and every multiplier inside the unit circle
  std::string verdict;      ///< the walker analysis's one sentence
  /// The same analysis at half world.time_step (AtHalfTheTimeStep), made only when `certified`: an
  /// orbit certified at both steps, with the life there keeping to it, is the body's; one certified
  /// at the run's step only is the step grid's; one certified at both whose half-step life does not
  /// keep to it is not evidence of the gait (docs/analysis.md, "at half the time step").
  bool half_step_analysed = false;
  double time_step = 0;     ///< the run's world.time_step (unit: s)
  bool half_certified = false;       ///< CertifiedAtBothSteps: the orbit, and the life keeping to it (LifeKeepsToTheOrbit)
  bool half_orbit_certified = false; ///< OrbitCertifiedAtBothSteps: the orbit alone
  std::string half_verdict;
  /// Once more at a quarter of the step, the half-step orbit continued there, made only when the
  /// run asked its certificate that step (evolution.certify_quarter_step) and `half_certified`:
  /// most walkers certified at 1 and 0.5 ms in Table I's world are gone at 0.25 ms (docs/search.md).
  bool quarter_step_analysed = false;
  bool quarter_certified = false;       ///< CertifiedAtBothSteps of the half and quarter steps
  bool quarter_orbit_certified = false; ///< OrbitCertifiedAtBothSteps of the half and quarter steps
  std::string quarter_verdict;
  AnalysisFigureData figures;
};

/// Simulates and analyses the champion (robustness off), once more at half the time step when it
/// is certified, and at a quarter when that holds and the run's certificate asks it. Pure: the
/// same body gives the same bits on any thread; thread-safe (each call owns its simulations).
/// Newton's Jacobians on `threads` threads (the result does not depend on them). About 1.3 s for a
/// 30 s walk on one thread, 4 s with the half step, about 9 s with the quarter too (each halving
/// doubles a life's steps).
ChampionGait AnalyzeChampion(const ChampionBody& body, int threads = 1);

/// The life's samples for the figures: the inter-leg angle and rate, energy and spring compression
/// at the launch state and every `every` (>= 1) physics steps after it, and each foot's contact
/// intervals. Not thread-safe (one per simulation).
class LifeRecorder : public SimulationObserver {
 public:
  explicit LifeRecorder(int every = 5) : every_(every) {}
  void OnStart(const Simulation& sim) override;
  void OnStep(const Simulation& sim) override;
  void OnEnd(const Simulation& sim, const Evaluation&) override;

  std::vector<AnalysisFigureData::Sample> phase;
  std::vector<AnalysisFigureData::Contact> contacts;
  std::vector<AnalysisFigureData::Energy> energy;
  std::vector<AnalysisFigureData::Springs> springs;

 private:
  void Record(const StepSnapshot& s, bool sample);
  int every_;
  long long steps_ = 0;
  double start_[2] = {-1, -1};
};

/// Writes the champion's figures into `dir` (which exists and is the report's own: every file of
/// kAnalysisFigureStems there is removed first), copying its bifurcation.csv there when a sweep
/// left one. Run them with RunGnuplot.
std::vector<Figure> WriteChampionGaitFigures(const std::string& dir, const ChampionBody& body,
                                             const ChampionGait& gait);

}  // namespace pdw::reports
