// pdw analyze: what a body does, and whether its gait is a limit cycle (issue 9; docs/analysis.md).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "analysis/analysis_json.hpp"
#include "analysis/bifurcation_csv.hpp"
#include "cli/body_source.hpp"
#include "cli/commands.hpp"
#include "cli/evaluation_backend.hpp"
#include "cli/numeric_option.hpp"
#include "cli/path_checks.hpp"
#include "core/genes.hpp"
#include "core/input_error.hpp"
#include "reports/analysis_figures.hpp"
#include "sim/evaluate.hpp"
#include "util/atomic_file.hpp"
#include "walker_analysis/walker_analysis.hpp"

namespace pdw::cli {

namespace {

namespace fs = std::filesystem;

struct AnalyzeOptions {
  BodySourceOptions source;
  bool json = false, no_robustness = false, half_step = false, quarter_step = false;
  std::string out, sweep;
  // NOTE: whether --out and --sweep were given, not whether their text is empty: `--out ""` and
  // `--sweep ""` are refused (an empty path, a sweep without slopes), not taken as left out.
  bool out_given = false, sweep_given = false;
  std::uint64_t seed = 1;
  int workers = 1, samples = 0;
  int base = -2;  // WalkerAnalysisOptions::base's default
  double tolerance = 0, step = 0;  // 0: the library's defaults
  double push_phase = 0;
};

/// What "--sweep NAME=A:B:N" asks for: N values of the slope (NAME slope, A and B in degrees) or of
/// a gene IsSweepableGene allows (in its Table I unit, within its physical limits).
struct SweepRequest {
  Gene gene = Gene::kCount;    ///< Gene::kCount: the slope
  std::vector<double> values;  ///< the slope's in rad, a gene's in its Table I unit
};

/// What the analyses at the config's step, at half of it and (when made) at a quarter say of the
/// orbit together: the "orbit:" line of the text and the JSON's "orbit".
std::string OrbitAcrossSteps(const WalkerAnalysis& a, const WalkerAnalysis& half, const WalkerAnalysis* quarter) {
  if (!IsCertified(a)) return "none at the config's step";
  if (!CertifiedAtBothSteps(a, half)) {
    return OrbitCertifiedAtBothSteps(a, half)
               ? "certified at the config's step only (at half the step the life does not keep to the orbit)"
               : "certified at the config's step only (an orbit of the step grid)";
  }
  if (!quarter) return "certified at both steps";
  if (CertifiedAtBothSteps(half, *quarter)) return "certified at all three steps";
  return OrbitCertifiedAtBothSteps(half, *quarter)
             ? "certified at the config's step and at half of it only (at a quarter of the step the life does not "
               "keep to the orbit)"
             : "certified at the config's step and at half of it only (an orbit of the finer step grid)";
}

SweepRequest ParseSweep(const std::string& text) {
  const std::size_t eq = text.find('=');
  const std::string name = text.substr(0, eq == std::string::npos ? 0 : eq);
  SweepRequest r;
  double lo = 0, hi = 45;
  std::string usage = "expected slope=A:B:N (degrees 0 <= A < B <= 45, N in [2, 200]), got '" + text + "'";
  if (name != "slope") {
    const std::optional<Gene> gene = FindGene(name);
    if (!gene || !IsSweepableGene(*gene)) {
      ThrowInputError("", 0, "--sweep",
                      "expected slope=A:B:N or GENE=A:B:N, GENE one of " + SweepableGeneNames() + ", got '" + text + "'");
    }
    r.gene = *gene;
    const GeneInfo& info = Info(*gene);
    lo = info.limit_lo;
    hi = info.limit_hi;
    std::ostringstream u;
    u.precision(10);
    u << "expected " << name << "=A:B:N (" << info.unit << ", " << lo << " <= A < B <= " << hi
      << ", N in [2, 200]), got '" << text << "'";
    usage = u.str();
  }
  std::vector<std::string> parts;
  std::stringstream ss(text.substr(eq + 1));
  for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
  if (parts.size() != 3) ThrowInputError("", 0, "--sweep", usage);
  const bool bad = !CheckNumber(parts[0], lo, hi).empty() || !CheckNumber(parts[1], lo, hi).empty() ||
                   !CheckNumber(parts[2], 2, 200).empty();
  if (bad) ThrowInputError("", 0, "--sweep", usage);
  const double a = std::stod(parts[0]), b = std::stod(parts[1]);
  if (!(a < b)) ThrowInputError("", 0, "--sweep", usage);
  const int n = std::stoi(parts[2]);
  for (int i = 0; i < n; ++i) {
    const double v = a + (b - a) * i / (n - 1);
    r.values.push_back(r.gene == Gene::kCount ? v * std::numbers::pi / 180.0 : v);
  }
  return r;
}

std::string Multipliers(const Floquet& f, std::size_t most) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < f.multipliers.size() && i < most; ++i) {
    const auto m = f.multipliers[i];
    if (m.imag() == 0) std::snprintf(buf, sizeof buf, "%s%.4g", i ? ", " : "", m.real());
    else std::snprintf(buf, sizeof buf, "%s%.4g%+.4gi", i ? ", " : "", m.real(), m.imag());
    s += buf;
  }
  return s;
}

void PrintText(const BodySource& body, const WalkerAnalysis& a) {
  const Evaluation& e = a.evaluation;
  std::printf("pdw analyze: %s\n", body.label.c_str());
  std::printf("gait: %s (%d steps in its class, %d Fig. 6 steps; died: %s at %.3f s)\n",
              std::string(ToString(e.gait.gait)).c_str(), e.gait.class_steps, e.steps,
              std::string(ToString(e.death)).c_str(), e.lifetime);
  if (!a.has_section) {
    std::printf("verdict: %s\n", a.verdict.c_str());
    return;
  }
  const FixedPoint& fp = a.fixed_point;
  std::printf("fixed point: %s, period %d, residual %.3g, %d Newton steps, %d strides simulated\n",
              fp.converged ? "converged" : ("not found (" + fp.failure + ")").c_str(), fp.period, fp.residual,
              fp.iterations, fp.map_evaluations);
  if (fp.converged) {
    std::printf("floquet: max |multiplier| %.4g, %s; largest: %s\n", a.floquet.max_abs,
                a.floquet.stable ? "stable" : "unstable", Multipliers(a.floquet, 5).c_str());
    std::string strides;
    for (StrideKind k : a.orbit_strides) strides += (strides.empty() ? "" : ", ") + std::string(StrideKindName(k));
    std::printf("orbit's strides (foot A's, by the gait classifier): %s\n", strides.empty() ? "none completed" : strides.c_str());
  }
  if (a.robustness) {
    const WalkerRobustness& r = *a.robustness;
    char across[64] = "none (planar)";
    if (r.push_lateral) {
      std::snprintf(across, sizeof across, "%.3g N s%s", r.impulse_lateral, r.push_lateral->saturated ? " (at least)" : "");
    }
    if (r.push_phase > 0) std::printf("pushes at %.3g of the stride (%.4g s after the section)\n", r.push_phase, r.push_time);
    std::printf("robustness: push down the slope %.3g N s%s, across %s; basin %.2f +- %.2f; "
                "build errors %.2f; slope noise %.2f\n",
                r.impulse_forward, r.push_forward.saturated ? " (at least)" : "", across, r.basin.fraction,
                r.basin.standard_error, r.build_errors.fraction, r.slope_noise.fraction);
  }
  std::printf("verdict: %s\n", a.verdict.c_str());
}

/// What the figures need of the life: the inter-leg angle and rate, sampled, and each foot's contacts.
class LifeRecorder : public SimulationObserver {
 public:
  void OnStep(const Simulation& sim) override {
    const StepSnapshot& s = sim.snapshot();
    if (steps_++ % 5 == 0) phase.push_back({s.time, s.inter_leg_angle, s.inter_leg_rate});
    for (int f = 0; f < 2; ++f) {
      if (s.feet[f].in_contact && start_[f] < 0) start_[f] = s.time;
      if (!s.feet[f].in_contact && start_[f] >= 0) {
        contacts.push_back({f, start_[f], s.time});
        start_[f] = -1;
      }
    }
  }
  void OnEnd(const Simulation& sim, const Evaluation&) override {
    for (int f = 0; f < 2; ++f) {
      if (start_[f] >= 0) contacts.push_back({f, start_[f], sim.time()});
    }
  }
  std::vector<reports::AnalysisFigureData::Sample> phase;
  std::vector<reports::AnalysisFigureData::Contact> contacts;

 private:
  long long steps_ = 0;
  double start_[2] = {-1, -1};
};

/// Every file --out may write: it writes only new ones.
std::vector<std::string> OutputFiles() {
  std::vector<std::string> files = {"analysis.json", "bifurcation.csv", "gnuplot.log"};
  for (const char* stem : {"phase_portrait", "return_map", "multipliers", "gait_diagram", "bifurcation"}) {
    for (const char* ext : {".csv", ".gp", ".png", ".svg"}) files.push_back(std::string(stem) + ext);
  }
  return files;
}

void WriteFigures(const std::string& dir, const BodySource& body, const WalkerAnalysis& a,
                  reports::BifurcationSeries bifurcation) {
  reports::AnalysisFigureData d;
  d.title = body.label;
  d.multipliers = a.floquet.multipliers;
  for (const Eigen::VectorXd& x : a.crossings) d.returns.push_back(x(a.stride_variable));
  if (a.fixed_point.converged) d.fixed_value = a.fixed_point.state(a.stride_variable);
  LifeRecorder life;
  Evaluate(body.genome, body.config, &life);
  d.phase = std::move(life.phase);
  d.contacts = std::move(life.contacts);
  d.bifurcation = bifurcation;
  reports::RunGnuplot(dir, reports::WriteAnalysisFigures(dir, d));
}

/// The analysis itself (rank 0, or the only process): reads the body, analyses it on `backend`,
/// writes. Bad input throws InputError before any work.
int Analyze(const AnalyzeOptions& o, EvaluationBackend& backend) {
  const BodySource body = LoadBodySource(o.source, "analyze");
  SweepRequest sweep;
  if (o.sweep_given) {
    sweep = ParseSweep(o.sweep);
    if (!o.out_given) ThrowInputError("", 0, "--sweep", "needs --out DIR for bifurcation.csv");
  }
  if (o.out_given) {
    CheckOutputDirectory(o.out, "--out", body.inputs);
    for (const std::string& name : OutputFiles()) {
      const fs::path p = fs::path(o.out) / name;
      if (fs::exists(p)) ThrowInputError(p.string(), 0, "--out", "exists: pdw analyze writes only new files");
    }
  }
  // NOTE: 1 is the next section, the same moment as 0 one stride later: refused, not wrapped.
  if (!(o.push_phase < 1)) ThrowInputError("", 0, "--push-phase", "1 is out of range [0, 1) (a fraction of the stride)");
  WalkerAnalysisOptions options;
  options.push_phase = o.push_phase;
  options.base = o.base;
  options.seed = o.seed;
  options.threads = o.workers;
  options.backend = &backend;
  options.robustness = !o.no_robustness;
  if (o.samples > 0) options.basin_samples = options.build_samples = options.slope_samples = o.samples;
  if (o.tolerance > 0) options.tolerance = o.tolerance;
  if (o.step > 0) {
    options.relative_step = o.step;
    options.fallback_steps = {};
  }
  const WalkerAnalysis a = AnalyzeWalker(body.genome, body.config, options);
  nlohmann::json j = ToJson(a);
  std::optional<WalkerAnalysis> half, quarter;
  if (o.half_step || o.quarter_step) {
    // NOTE: a planar period-2 orbit certified at 1 ms is gone at 0.5 ms, while the reference
    // walker's multiplier converges with the step (docs/analysis.md, docs/search.md).
    half = AnalyzeAtHalfTheStep(body.genome, body.config, a, options);
    j["half_step"] = ToJson(*half);
    j["half_step"]["time_step"] = AtHalfTheTimeStep(body.config).world.time_step;
  }
  if (o.quarter_step) {
    // One halving further, continuing the orbit found at half the step (evolution.certify_quarter_step):
    // most walkers certified at 1 and 0.5 ms in Table I's world are gone at 0.25 ms (docs/search.md).
    quarter = AnalyzeAtAQuarterOfTheStep(body.genome, body.config, *half, options);
    j["quarter_step"] = ToJson(*quarter);
    j["quarter_step"]["time_step"] = AtHalfTheTimeStep(AtHalfTheTimeStep(body.config)).world.time_step;
  }
  if (half) j["orbit"] = OrbitAcrossSteps(a, *half, quarter ? &*quarter : nullptr);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    PrintText(body, a);
    if (half) {
      std::printf("at half the time step (%.4g s): %s\n", j["half_step"]["time_step"].get<double>(),
                  half->verdict.c_str());
      if (quarter) {
        std::printf("at a quarter of the time step (%.4g s): %s\n", j["quarter_step"]["time_step"].get<double>(),
                    quarter->verdict.c_str());
      }
      std::printf("orbit: %s\n", j["orbit"].get<std::string>().c_str());
    }
  }
  if (o.out_given) {
    fs::create_directories(o.out);
    WriteFileAtomically((fs::path(o.out) / "analysis.json").string(), j.dump(2) + "\n");
    reports::BifurcationSeries bifurcation;
    if (!sweep.values.empty()) {
      // NOTE: 80 transients: the reference walker's dominant multiplier 0.82 leaves 1e-7 of a disturbance.
      const Continuation c =
          sweep.gene == Gene::kCount ? SweepSlope(body.genome, body.config, options, a, sweep.values, 80, 16)
                                     : SweepGene(body.genome, body.config, options, a, sweep.gene, sweep.values, 80, 16);
      WriteFileAtomically((fs::path(o.out) / "bifurcation.csv").string(), BifurcationCsv(c));
      // A body with no gait at any slope leaves a header-only table: nothing for gnuplot to draw.
      for (const ContinuationPoint& p : c.points) {
        bifurcation.branch = bifurcation.branch || !p.floquet.multipliers.empty();  // max_abs's cells
        bifurcation.returns = bifurcation.returns || !p.returns.empty();
      }
      if (!bifurcation.Any()) {
        std::fprintf(stderr, "pdw analyze: no gait at any value of the sweep; no bifurcation diagram drawn\n");
      }
    }
    WriteFigures(o.out, body, a, bifurcation);
  }
  if (const std::string w = backend.WorkReport(); !w.empty()) std::fprintf(stderr, "pdw analyze: %s\n", w.c_str());
  return 0;
}

int Run(const AnalyzeOptions& o) {
  // Every rank: under mpirun the other ranks run the robustness trials rank 0 hands out.
  RegisterWalkerAnalysisTrials();
  // NOTE: no stop flag: an analysis is not resumable, and a signal ends it before it writes a file.
  static const std::atomic<bool> never{false};
  return RunWithEvaluationBackend(o.workers, never, [&](EvaluationBackend& backend) { return Analyze(o, backend); });
}

}  // namespace

void AddAnalyzeCommand(CLI::App& app, Action& action) {
  auto opt = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "What a body's gait is: its class, its limit cycle (fixed point, Floquet multipliers), its robustness");
  cmd->add_option("--genome", opt->source.genome, "A genome file (with --config)");
  cmd->add_option("--config", opt->source.config, "The config to simulate --genome in");
  cmd->add_option("--run", opt->source.run, "A run directory: its champion (default) or --generation G");
  cmd->add_flag("--champion", opt->source.champion, "With --run: the run's champion");
  AddNumericOption(cmd, "--generation", opt->source.generation, "With --run: the fittest of generation G", 0, 999999);
  cmd->add_flag("--json", opt->json, "Print the analysis as one JSON object");
  cmd->add_option("--out", opt->out, "Write analysis.json (and bifurcation.csv with --sweep) into this directory");
  cmd->add_option("--sweep", opt->sweep,
                  "Continue the gait over N values of the slope (slope=A:B:N, degrees) or of a mass, spring or damper "
                  "gene (e.g. kappa_hip=A:B:N, its unit); needs --out");
  AddNumericOption(cmd, "--seed", opt->seed, "Seed of the robustness estimates", std::uint64_t{0}, UINT64_MAX)
      ->capture_default_str();
  AddNumericOption(cmd, "--workers", opt->workers, "Threads for the robustness estimates (per rank under mpirun/srun)", 1, 256)->capture_default_str();
  AddNumericOption(cmd, "--samples", opt->samples, "Samples per robustness estimate (default: 32 basin, 16 others)", 1,
                   100000);
  AddNumericOption(cmd, "--tolerance", opt->tolerance,
                   "Newton's residual for a fixed point (default 1e-9; the validation models need 1e-4)", 1e-12, 1e-2);
  AddNumericOption(cmd, "--step", opt->step,
                   "Relative finite-difference step of the Jacobian, no fallbacks (default 1e-6, then 1e-4, 1e-3)",
                   1e-8, 0.1);
  AddNumericOption(cmd, "--push-phase", opt->push_phase,
                   "When the robustness pushes act: a fraction [0, 1) of the stride after foot A's touchdown", 0.0, 1.0)
      ->capture_default_str();
  AddNumericOption(cmd, "--base", opt->base,
                   "Which touchdown of foot A starts Newton: 0-based, negative from the last (-2: the most settled "
                   "with a stride after it; 0 or 1 for a gait that falls within a few strides)",
                   -100000, 100000)
      ->capture_default_str();
  cmd->add_flag("--no-robustness", opt->no_robustness, "Skip the robustness estimates (the costly part)");
  cmd->add_flag("--half-step", opt->half_step,
                "Analyse the body again at half the world's time step (no robustness): a gait of the body, "
                "not of the step grid, is certified at both");
  cmd->add_flag("--quarter-step", opt->quarter_step,
                "As --half-step (which it implies), and again at a quarter of the step, the orbit at half the step "
                "continued there: what evolution.certify_quarter_step asks of the orbits");
  cmd->callback([opt, cmd, &action] {
    opt->out_given = cmd->count("--out") > 0;
    opt->sweep_given = cmd->count("--sweep") > 0;
    action = [opt] { return Run(*opt); };
  });
}

}  // namespace pdw::cli
