#include "walker_analysis/walker_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.hpp"
#include "evo/evaluator.hpp"
#include "evo/trial_batch.hpp"
#include "sim/evaluate.hpp"
#include "sim/noise.hpp"
#include "sim/walker_spec.hpp"
#include "walker_analysis/trial_codec.hpp"
#include "walker_analysis/walker_section.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace pdw {

namespace {

using namespace trial_codec;

// Streams of the estimators that share the analysis seed (kBasinStream = 1 is the library's).
constexpr std::uint64_t kBuildStream = 3;
constexpr std::uint64_t kSlopeStream = 4;

void Check(bool ok, const char* field, const std::string& range) {
  if (!ok) throw std::invalid_argument(std::string("analysis option ") + field + " out of range " + range);
}

void Validate(const WalkerAnalysisOptions& o) {
  Check(!o.periods.empty(), "periods", "(at least one)");
  for (int p : o.periods) Check(p >= 1 && p <= 8, "periods", "[1, 8]");
  Check(o.tolerance > 0, "tolerance", "(0, inf)");
  Check(o.relative_step > 0 && o.relative_step < 1, "relative_step", "(0, 1)");
  for (double s : o.fallback_steps) Check(s > 0 && s < 1, "fallback_steps", "(0, 1)");
  Check(o.max_iterations >= 1, "max_iterations", "[1, inf)");
  Check(o.settle_strides >= 0, "settle_strides", "[0, inf)");
  Check(o.threads >= 1, "threads", "[1, inf)");
  Check(o.return_tolerance > 0, "return_tolerance", "(0, inf)");
  Check(o.max_returns >= 1, "max_returns", "[1, inf)");
  Check(o.push_max > 0 && o.push_resolution > 0, "push", "(0, inf)");
  Check(o.push_phase >= 0 && o.push_phase < 1, "push_phase", "[0, 1)");
  Check(o.basin_size > 0 && o.basin_samples >= 1, "basin", "size > 0, samples >= 1");
  Check(o.build_error >= 0 && o.build_error <= 1 && o.build_samples >= 1 && o.build_steps >= 0, "build",
        "error [0, 1], samples >= 1, steps >= 0");
  Check(o.slope_sigma_deg >= 0 && o.slope_samples >= 1 && o.slope_strides >= 1, "slope",
        "sigma >= 0, samples >= 1, strides >= 1");
}

/// The periods to try, in order: the life's own period first when it is periodic, then those the
/// simulated gait comes closest to repeating at (its section return errors, Evaluation::
/// limit_cycle), the rest after them in the given order. NOTE: the life's period first: the compass
/// gait's return errors are 0.0140, 0.0113 and 0.0147 at periods 1, 2, 4 (its life settles slowly,
/// by the same amount at every period), and Newton on the 2-fold map found a "period-2" orbit
/// within the map's noise of the published period-1 gait.
std::vector<int> PeriodOrder(const std::vector<int>& periods, const LimitCycle& life) {
  auto error = [&](int p) {
    const int i = p == 1 ? 0 : p == 2 ? 1 : p == 4 ? 2 : -1;
    const double e = i < 0 ? -1 : life.return_error[i];
    return e < 0 ? std::numeric_limits<double>::infinity() : e;
  };
  std::vector<int> order = periods;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return error(a) < error(b); });
  const auto own = std::find(order.begin(), order.end(), life.period);
  if (life.periodic && own != order.end()) std::rotate(order.begin(), own, own + 1);
  return order;
}

/// Newton from the map's base state over the periods; for each, the larger fallback steps only
/// where the small one came near (a residual below 1e-2: a kink in the way, not a missing orbit).
/// NOTE: a gait far from repeating (the runner: residual 0.14 at best) would otherwise cost every
/// period times every step, 40 s, to say the same thing.
FixedPoint SearchOrbit(const WalkerStrideMap& map, const Eigen::VectorXd& guess, const std::vector<int>& periods,
                       const WalkerAnalysisOptions& o, double* step_used) {
  const StrideMap f = map.AsStrideMap();
  std::vector<double> steps = {o.relative_step};
  steps.insert(steps.end(), o.fallback_steps.begin(), o.fallback_steps.end());
  FixedPoint best;
  best.residual = std::numeric_limits<double>::infinity();
  for (int period : periods) {
    for (double step : steps) {
      NewtonOptions n;
      n.period = period;
      n.tolerance = o.tolerance;
      n.relative_step = step;
      n.max_iterations = o.max_iterations;
      n.threads = o.threads;
      FixedPoint fp = FindFixedPoint(f, guess, n);
      if (fp.converged) {
        *step_used = step;
        return fp;
      }
      if (fp.failure == "map_failed") return fp;  // no stride from the gait itself: nothing to refine
      const bool near = fp.residual < 1e-2;
      if (!(fp.residual >= best.residual)) best = std::move(fp);
      if (!near) break;
    }
  }
  *step_used = 0;
  return best;
}

// The robustness estimates as one batch of independent trials, handed to a backend by index
// (threads here, or MPI ranks: evo/trial_batch.hpp). Every trial is a pure function of the context
// below and its index, and draws only from RandomStream(seed, estimator, kAnalysis, sample), so the
// numbers are the same bits wherever each trial ran.
constexpr const char* kRobustnessTrials = "walker_robustness";
constexpr const char* kSweepTrials = "walker_sweep";

/// What every robustness trial needs: the body, its world, the orbit, and the estimators' options.
struct RobustnessSetup : RobustnessContext {
  std::optional<WalkerStrideMap> map;
  StrideMap f;
  ReturnCriterion back;
  double push_time = 0;  // push_phase of the orbit's first stride (unit: s)
};

/// push_phase as a time after the section: of the orbit's first stride's duration (0 at phase 0,
/// or when the orbit's stride does not return).
double PushTime(const WalkerStrideMap& map, const std::vector<Eigen::VectorXd>& orbit, double phase) {
  if (phase == 0 || orbit.empty()) return 0;
  const std::optional<double> t = map.StrideTime(orbit[0]);
  return t ? phase * *t : 0;
}

/// Reads a context and rebuilds the stride map from the body's life (the same map, bit for bit, as
/// the one the orbit was found on: the same binary simulates the same life).
std::shared_ptr<RobustnessSetup> DecodeRobustness(const std::string& context) {
  auto s = std::make_shared<RobustnessSetup>();
  static_cast<RobustnessContext&>(*s) = DecodeRobustnessContext(context);
  const WalkerAnalysisOptions& o = s->options;
  s->map = WalkerStrideMap::FromLife(SpecFor(s->genome, s->config), s->config.simulation, o.base);
  if (!s->map) throw std::invalid_argument("robustness trials: the body's life has no base touchdown");
  s->f = s->map->AsStrideMap();
  s->back.max_returns = o.max_returns;
  s->back.tolerance = o.return_tolerance;
  s->push_time = PushTime(*s->map, s->orbit, o.push_phase);
  return s;
}

/// The trials' index ranges: 2 pushes (down the slope, across it), then the basin, build-error and
/// slope-noise samples. NOTE: the pushes first: a bisection is the longest trial, and a backend
/// hands out low indices first, so they do not hold up the end of the batch.
struct TrialLayout {
  int basin, build, slope, count;
  explicit TrialLayout(const WalkerAnalysisOptions& o)
      : basin(2), build(basin + o.basin_samples), slope(build + o.build_samples), count(slope + o.slope_samples) {}
};

/// Trial `index` of the layout: a push's bisection (as PushOutcome) or one sample ("1": passed, "0").
std::string RobustnessTrial(const RobustnessSetup& s, int index) {
  const WalkerAnalysisOptions& o = s.options;
  const TrialLayout at(o);
  const WalkerStrideMap& map = *s.map;
  if (index < at.basin) {
    // A push of the whole body changes every part's velocity alike: the root's velocity coordinates.
    // A planar body's section has no sideways velocity: its lateral trial is empty (not measured).
    const WalkerSection& section = map.section();
    const Eigen::VectorXd direction = section.PushDirection(index == 0 ? WalkerSection::kLegVx : WalkerSection::kLegVy);
    if (direction.size() == 0) return std::string();
    if (o.push_phase == 0) {
      // NOTE: at the section the push is a change of the section state (the bits of every earlier
      // pdw); a push later in the stride goes through the simulation (StrideWithPush).
      return PushOutcome(LargestPassingSize(
          [&](double size) {
            return ReturnsToOrbit(s.f, s.orbit, Eigen::VectorXd(s.orbit.front() + size * direction), s.back);
          },
          o.push_max, o.push_resolution));
    }
    const WalkerSpec& spec = map.spec();
    const Eigen::Vector3d along = index == 0 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const double speed = std::sqrt(spec.gravity * spec.LegLength());
    return PushOutcome(LargestPassingSize(
        [&](double size) {
          const auto next = map.StrideWithPush(s.orbit.front(), s.push_time, size * speed * along);
          return next && ReturnsToOrbit(s.f, s.orbit, *next, s.back);
        },
        o.push_max, o.push_resolution));
  }
  auto sample = [&](int first, std::uint64_t stream) {
    return RandomStream(o.seed, stream, Purpose::kAnalysis, static_cast<std::uint64_t>(index - first));
  };
  bool passed = false;
  if (index < at.build) {
    RandomStream rng = sample(at.basin, kBasinStream);
    passed = BasinTrial(s.f, s.orbit, o.basin_size, s.back, rng);
  } else if (index < at.slope) {
    // The draw of evaluation.noise's build errors (sim/noise.hpp): what evolution hardens a body
    // against is what this measures.
    RandomStream rng = sample(at.build, kBuildStream);
    const Genome g = WithBuildErrors(s.genome, s.config, o.build_error, rng);
    passed = Evaluate(g, s.config).steps >= o.build_steps;
  } else {
    RandomStream rng = sample(at.slope, kSlopeStream);
    Eigen::VectorXd x = s.orbit[0];
    passed = true;
    for (int k = 0; passed && k < o.slope_strides; ++k) {
      const auto next = map.StrideOnSlope(x, VariedSlope(map.spec().slope, o.slope_sigma_deg, rng));
      if (next) x = *next;
      else passed = false;
    }
  }
  return passed ? "1" : "0";
}

WalkerRobustness MeasureRobustness(const WalkerStrideMap& map, const Genome& genome, const Config& config,
                                   const FixedPoint& fp, const WalkerAnalysisOptions& o) {
  RegisterWalkerAnalysisTrials();
  TrialBatch batch;
  batch.kind = kRobustnessTrials;
  batch.context = EncodeRobustnessContext({genome, config, o, fp.orbit});
  const TrialLayout at(o);
  batch.count = at.count;
  std::vector<std::string> out(static_cast<std::size_t>(batch.count));
  // NOTE: no stop: an analysis is not resumable, and a signal ends it before it writes a file.
  const std::atomic<bool> never{false};
  ThreadBackend threads(o.threads);
  EvaluationBackend& backend = o.backend ? *o.backend : threads;
  if (!backend.RunTrials(batch, out, never)) throw std::runtime_error("the robustness trials were stopped by a peer");

  WalkerRobustness r;
  r.push_forward = ReadPush(out[0]);
  r.push_phase = o.push_phase;
  r.push_time = PushTime(map, fp.orbit, o.push_phase);
  // NOTE: a planar body has no sideways velocity to push; its lateral push is not measured (null).
  if (!out[1].empty()) r.push_lateral = ReadPush(out[1]);
  const WalkerSpec& spec = map.spec();
  const double unit = std::sqrt(spec.gravity * spec.LegLength()) * spec.TotalMass();
  r.impulse_forward = r.push_forward.largest * unit;
  if (r.push_lateral) r.impulse_lateral = r.push_lateral->largest * unit;
  auto fraction = [&](int first, int count) {
    std::vector<bool> passed;
    for (int i = first; i < first + count; ++i) passed.push_back(out[static_cast<std::size_t>(i)] == "1");
    return FractionOf(passed);
  };
  r.basin = fraction(at.basin, o.basin_samples);
  r.build_errors = fraction(at.build, o.build_samples);
  r.slope_noise = fraction(at.slope, o.slope_samples);
  return r;
}

// The slope sweep's two halves (down and up from the body's own slope) as two trials: each is a
// continuation, in which every slope starts from the one before, so a half cannot be split; the two
// halves share nothing, so they run side by side (docs/cluster.md, "Other work").

/// What both halves need: the body, its world, the continuation's options and the two halves' slopes.
struct SweepSetup : SweepContext {
  std::optional<WalkerStrideMap> map;
};

std::shared_ptr<SweepSetup> DecodeSweep(const std::string& context) {
  auto s = std::make_shared<SweepSetup>();
  static_cast<SweepContext&>(*s) = DecodeSweepContext(context);
  s->map = WalkerStrideMap::FromLife(SpecFor(s->genome, s->config), s->config.simulation, s->base);
  if (!s->map) throw std::invalid_argument("sweep: the body's life has no base touchdown");
  return s;
}

/// Half `index` (0: down, 1: up) of the sweep, continued from s.guess; as EncodeContinuation.
std::string SweepTrial(const SweepSetup& s, int index) {
  const std::vector<double>& half = s.halves[index];
  if (half.empty()) return EncodeContinuation({});
  const WalkerStrideMap& map = *s.map;
  StrideMapFamily family = [&map](double slope) { return map.OnSlope(slope).AsStrideMap(); };
  if (s.gene != Gene::kCount) {
    // NOTE: from the genome with the config's fixed genes applied, as the map's own body was made
    // (SpecFor), so that the swept gene is the one value that differs, fixed by the config or not.
    family = [&map, &s, own = ApplyFixedGenes(s.genome, s.config)](double value) {
      Genome body = own;
      body[s.gene] = value;
      return map.WithBody(MakeWalkerSpec(body, s.config)).AsStrideMap();
    };
  }
  return EncodeContinuation(Continue(family, half, s.guess, s.options));
}

std::string Verdict(const WalkerAnalysis& a) {
  const std::string gait(ToString(a.evaluation.gait.gait));
  char buf[256];
  if (!a.has_section) {
    std::snprintf(buf, sizeof buf, "%s: foot A never touched down twice, so there is no stride to analyse", gait.c_str());
    return buf;
  }
  const FixedPoint& fp = a.fixed_point;
  if (!fp.converged) {
    std::snprintf(buf, sizeof buf, "%s: no periodic orbit found near the simulated gait (Newton: %s, residual %.3g)",
                  gait.c_str(), fp.failure.c_str(), fp.residual);
    return buf;
  }
  std::snprintf(buf, sizeof buf, "%s: a period-%d limit cycle, %s (max |multiplier| %.4g)", gait.c_str(), fp.period,
                a.floquet.stable ? "stable" : "unstable", a.floquet.max_abs);
  return buf;
}

}  // namespace

void RegisterWalkerAnalysisTrials() {
  static std::once_flag once;
  std::call_once(once, [] {
    RegisterTrialKind(kRobustnessTrials, [](const std::string& context) -> TrialFunction {
      std::shared_ptr<const RobustnessSetup> setup = DecodeRobustness(context);
      return [setup](int index) { return RobustnessTrial(*setup, index); };
    });
    RegisterTrialKind(kSweepTrials, [](const std::string& context) -> TrialFunction {
      std::shared_ptr<const SweepSetup> setup = DecodeSweep(context);
      return [setup](int index) { return SweepTrial(*setup, index); };
    });
  });
}

WalkerAnalysis AnalyzeWalker(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options) {
  Validate(options);
  WalkerAnalysis a;
  a.evaluation = Evaluate(genome, config);
  const auto map = WalkerStrideMap::FromLife(SpecFor(genome, config), config.simulation, options.base);
  if (map) {
    a.has_section = true;
    a.coordinates = map->section().Names();
    a.stride_variable = map->section().IndexOf(WalkerSection::kInterLegAngle);
    a.touchdowns = static_cast<int>(map->crossings().size());
    for (const SectionCrossing& c : map->crossings()) a.crossings.push_back(c.state);
    const std::vector<int> periods = PeriodOrder(options.periods, a.evaluation.limit_cycle);
    if (options.guess && options.guess->size() != map->base_state().size()) {
      throw std::invalid_argument("WalkerAnalysisOptions.guess has " + std::to_string(options.guess->size()) +
                                  " coordinates; valid: the section's " + std::to_string(map->base_state().size()));
    }
    const Eigen::VectorXd& start = options.guess ? *options.guess : map->base_state();
    a.fixed_point = SearchOrbit(*map, start, periods, options, &a.relative_step);
    if (a.fixed_point.converged) a.floquet = FloquetMultipliers(a.fixed_point.jacobian);
    // An unstable orbit found from a life cut short may be the wrong one: a 4-6 s life of the
    // reference walker ends in its transient, and Newton from there finds an unstable orbit
    // (max |multiplier| 1.2746) beside the stable one its 30-s life settles onto (0.8227). The map
    // walks on where the life stopped: settle_strides more strides, and Newton again from there;
    // the stable orbit is kept if that finds one.
    if (a.fixed_point.converged && !a.floquet.stable && options.settle_strides > 0) {
      std::optional<Eigen::VectorXd> x = map->base_state();
      for (int k = 0; x && k < options.settle_strides; ++k) x = (*map)(*x);
      if (x) {
        double step = 0;
        FixedPoint settled = SearchOrbit(*map, *x, periods, options, &step);
        if (settled.converged) {
          Floquet f = FloquetMultipliers(settled.jacobian);
          if (f.stable) {
            settled.map_evaluations += a.fixed_point.map_evaluations + options.settle_strides;
            a.fixed_point = std::move(settled);
            a.floquet = std::move(f);
            a.relative_step = step;
            a.settled_strides = options.settle_strides;
          }
        }
      }
    }
    if (a.fixed_point.converged) {
      for (const Stride& s : map->StridesFrom(a.fixed_point.state, a.fixed_point.period)) {
        a.orbit_strides.push_back(KindOf(s, GaitCriteria{}));
      }
      if (options.robustness) a.robustness = MeasureRobustness(*map, genome, config, a.fixed_point, options);
    }
  }
  a.verdict = Verdict(a);
  return a;
}

bool IsCertified(const WalkerAnalysis& a) { return a.fixed_point.converged && a.floquet.stable; }

nlohmann::json ToJson(const WalkerAnalysis& a) {
  nlohmann::json j;
  j["verdict"] = a.verdict;
  const nlohmann::json evaluation = ToJson(a.evaluation);
  j["gait"] = evaluation["gait"];
  j["evaluation"] = evaluation;
  j["touchdowns"] = a.touchdowns;
  j["coordinates"] = a.coordinates;
  j["certified"] = IsCertified(a);
  if (a.has_section) {
    j["fixed_point"] = ToJson(a.fixed_point);
    j["fixed_point"]["relative_step"] = a.relative_step;
    j["fixed_point"]["map_evaluations"] = a.fixed_point.map_evaluations;
    j["fixed_point"]["settled_strides"] = a.settled_strides;
  } else {
    j["fixed_point"] = nullptr;
  }
  j["floquet"] = a.fixed_point.converged ? ToJson(a.floquet) : nlohmann::json(nullptr);
  nlohmann::json strides = nlohmann::json::array();
  for (StrideKind k : a.orbit_strides) strides.push_back(StrideKindName(k));
  j["orbit_strides"] = a.fixed_point.converged ? strides : nlohmann::json(nullptr);
  if (a.robustness) {
    const WalkerRobustness& r = *a.robustness;
    nlohmann::json rj;
    rj["push_phase"] = r.push_phase;
    rj["push_time"] = r.push_time;
    rj["push_forward"] = ToJson(r.push_forward);
    rj["push_forward"]["impulse"] = r.impulse_forward;
    if (r.push_lateral) {
      rj["push_lateral"] = ToJson(*r.push_lateral);
      rj["push_lateral"]["impulse"] = r.impulse_lateral;
    } else {
      rj["push_lateral"] = nullptr;
    }
    rj["basin"] = ToJson(r.basin);
    rj["build_errors"] = ToJson(r.build_errors);
    rj["slope_noise"] = ToJson(r.slope_noise);
    j["robustness"] = rj;
  } else {
    j["robustness"] = nullptr;
  }
  return j;
}

Config AtHalfTheTimeStep(Config config) {
  config.world.time_step /= 2;
  return config;
}

WalkerAnalysis AnalyzeAtHalfTheStep(const Genome& genome, const Config& config, const WalkerAnalysis& at_step,
                                    WalkerAnalysisOptions options) {
  options.robustness = false;
  const Config half_step = AtHalfTheTimeStep(config);
  if (!at_step.fixed_point.converged) return AnalyzeWalker(genome, half_step, options);
  options.periods = {at_step.fixed_point.period};
  options.guess = at_step.fixed_point.state;
  options.settle_strides = 0;
  WalkerAnalysis continued = AnalyzeWalker(genome, half_step, options);
  // NOTE: from a guess a step's error away, Newton may converge only with a larger difference
  // step (the reference walker: 1e-3), whose Jacobian misreads the multipliers (0.674 against
  // 0.7474). Started again on the orbit it found, it converges at once with the smallest step,
  // and the multipliers are that step's.
  if (continued.fixed_point.converged && continued.relative_step != options.relative_step) {
    options.guess = continued.fixed_point.state;
    WalkerAnalysis polished = AnalyzeWalker(genome, half_step, options);
    if (polished.fixed_point.converged && polished.relative_step == options.relative_step) return polished;
  }
  return continued;
}

WalkerAnalysis AnalyzeAtAQuarterOfTheStep(const Genome& genome, const Config& config, const WalkerAnalysis& half,
                                          WalkerAnalysisOptions options) {
  return AnalyzeAtHalfTheStep(genome, AtHalfTheTimeStep(config), half, std::move(options));
}

bool CertifiedAtBothSteps(const WalkerAnalysis& at_step, const WalkerAnalysis& half) {
  return OrbitCertifiedAtBothSteps(at_step, half) && LifeKeepsToTheOrbit(half);
}

bool OrbitCertifiedAtBothSteps(const WalkerAnalysis& at_step, const WalkerAnalysis& half) {
  return IsCertified(at_step) && IsCertified(half) && half.fixed_point.period == at_step.fixed_point.period;
}

bool LifeKeepsToTheOrbit(const WalkerAnalysis& a) {
  const LimitCycle& life = a.evaluation.limit_cycle;
  return a.fixed_point.converged && life.periodic && life.period > 0 && a.fixed_point.period % life.period == 0;
}

namespace {

/// SweepSlope and SweepGene: `gene` Gene::kCount sweeps the slope (rad).
Continuation Sweep(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options,
                   const WalkerAnalysis& analysis, Gene gene, const std::vector<double>& values, int transients,
                   int returns) {
  Validate(options);
  const auto map = WalkerStrideMap::FromLife(SpecFor(genome, config), config.simulation, options.base);
  if (!map) return {};
  ContinuationOptions c_options;
  c_options.newton.tolerance = options.tolerance;
  c_options.newton.relative_step = options.relative_step;
  c_options.newton.max_iterations = options.max_iterations;
  c_options.transients = transients;
  c_options.returns = returns;
  c_options.stride_variable = map->section().IndexOf(WalkerSection::kInterLegAngle);  // the step's size
  c_options.period_tolerance = 1e-5;
  // NOTE: the branch is the analysis's orbit, at its period: started at period 1 from the life's
  // touchdown, the sweep of a planar period-2 gait (max |multiplier| 0.443) found no orbit at any
  // slope, its own included. The step too: an orbit found only with a fallback step is not found
  // again with the first. Without an orbit: the first period asked, from the touchdown.
  Eigen::VectorXd guess = map->base_state();
  c_options.newton.period = options.periods.front();
  if (const FixedPoint& orbit = analysis.fixed_point; orbit.converged) {
    if (orbit.state.size() != guess.size()) {
      throw std::invalid_argument("the sweep: the analysis is not of this genome and config");
    }
    guess = orbit.state;
    c_options.newton.period = orbit.period;
    if (analysis.relative_step > 0) c_options.newton.relative_step = analysis.relative_step;
  }
  // NOTE: continued outwards from the body's own value, where the guess (its orbit) is a
  // gait: up from there, and down from there, then put back in the order given. Started at one end
  // of the range, the first Newton would start a whole range away from any orbit.
  const double own = gene == Gene::kCount ? map->spec().slope : ApplyFixedGenes(genome, config)[gene];
  std::vector<double> up, down;
  for (double p : values) (p >= own ? up : down).push_back(p);
  std::sort(up.begin(), up.end());
  std::sort(down.begin(), down.end(), std::greater<double>());
  RegisterWalkerAnalysisTrials();
  TrialBatch batch;
  batch.kind = kSweepTrials;
  batch.context = EncodeSweepContext({genome, config, options.base, c_options, gene, {down, up}, guess});
  batch.count = 2;
  std::vector<std::string> out(2);
  const std::atomic<bool> never{false};
  ThreadBackend threads(options.threads);
  EvaluationBackend& backend = options.backend ? *options.backend : threads;
  if (!backend.RunTrials(batch, out, never)) throw std::runtime_error("the sweep was stopped by a peer");
  Continuation all;
  for (const std::string& half : out) {
    Continuation c = DecodeContinuation(half);
    for (auto& p : c.points) all.points.push_back(std::move(p));
    for (auto& b : c.bifurcations) all.bifurcations.push_back(std::move(b));
  }
  std::stable_sort(all.points.begin(), all.points.end(),
                   [](const ContinuationPoint& a, const ContinuationPoint& b) { return a.parameter < b.parameter; });
  return all;
}

}  // namespace

Continuation SweepSlope(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options,
                        const WalkerAnalysis& analysis, const std::vector<double>& slopes_rad, int transients,
                        int returns) {
  return Sweep(genome, config, options, analysis, Gene::kCount, slopes_rad, transients, returns);
}

std::string_view StrideKindName(StrideKind kind) {
  switch (kind) {
    case StrideKind::kOneFoot: return "one_foot";
    case StrideKind::kTwice: return "twice";
    case StrideKind::kTogether: return "together";
    case StrideKind::kWalking: return "walking";
    case StrideKind::kRunning: return "running";
    case StrideKind::kMixed: return "mixed";
  }
  return "mixed";
}

namespace {
constexpr Gene kSweepableGenes[] = {Gene::m_h,   Gene::m_l1,  Gene::m_l2,       Gene::m_foot,
                                    Gene::k_leg, Gene::c_leg, Gene::kappa_hip, Gene::C_hip};
}  // namespace

bool IsSweepableGene(Gene gene) {
  return std::find(std::begin(kSweepableGenes), std::end(kSweepableGenes), gene) != std::end(kSweepableGenes);
}

std::string SweepableGeneNames() {
  std::string names;
  for (Gene g : kSweepableGenes) names += (names.empty() ? "" : ", ") + std::string(Info(g).name);
  return names;
}

Continuation SweepGene(const Genome& genome, const Config& config, const WalkerAnalysisOptions& options,
                       const WalkerAnalysis& analysis, Gene gene, const std::vector<double>& values, int transients,
                       int returns) {
  if (!IsSweepableGene(gene)) {
    throw std::invalid_argument("SweepGene: " + std::string(Info(gene).name) + " changes the body's shape; valid: " +
                                SweepableGeneNames());
  }
  return Sweep(genome, config, options, analysis, gene, values, transients, returns);
}

}  // namespace pdw
