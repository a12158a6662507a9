// orbit_stabilizer: how stable can a body's orbit be made by its genes alone? An experiment program
// (docs/search.md, "A running orbit, found by Newton (session 16)"), not a timing benchmark.
//
//   orbit_stabilizer --config C.yaml --genome G.json [--base K] [--evaluations N] [--step S] [--shape]
//
// Finds the body's period-1 orbit by Newton from its life's touchdown K of foot A (default 0), then
// lets NLopt's Nelder-Mead minimise the orbit's largest |multiplier| over the body's masses, springs
// and dampers (IsSweepableGene), each in the config's range, normalised to [0, 1], started at the
// body's genes with a first step of S (default 0.05) of each range. At every point the orbit is
// Newton's from the last orbit found, on the same section (WalkerStrideMap::WithBody). With
// --shape the lengths, the foot (r_foot, l_l1, l_l2, hip_len, h_foot, foot_x) and the slope vary
// too; a shape is another section, so each point's map is made from that body's own life and Newton
// starts at its touchdown K. A point without an orbit scores 100 + its residual. Prints each better
// point as it is found, then the best genes; 2 on bad usage or input (one line).
//
// NOTE: Nelder-Mead, not BOBYQA: the largest |multiplier| is not smooth where two multipliers
// cross, and BOBYQA's quadratic model stalled there (body 938: 2.62 against Nelder-Mead's 2.48).

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <nlopt.hpp>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "core/config.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "sim/evaluate.hpp"
#include "sim/walker_spec.hpp"
#include "walker_analysis/walker_analysis.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace {

using namespace pdw;

constexpr Gene kShapeGenes[] = {Gene::r_foot, Gene::l_l1, Gene::l_l2, Gene::hip_len, Gene::h_foot, Gene::foot_x, Gene::slope};

int Run(int argc, char** argv) {
  std::string config_path, genome_path;
  int base = 0, evaluations = 300;
  double step = 0.05;
  bool shape = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool value = i + 1 < argc;
    if (a == "--config" && value) {
      config_path = argv[++i];
    } else if (a == "--genome" && value) {
      genome_path = argv[++i];
    } else if (a == "--base" && value) {
      base = std::atoi(argv[++i]);
    } else if (a == "--evaluations" && value) {
      evaluations = std::atoi(argv[++i]);
    } else if (a == "--step" && value) {
      step = std::atof(argv[++i]);
    } else if (a == "--shape") {
      shape = true;
    } else {
      ThrowInputError("", 0, a, "usage: orbit_stabilizer --config C --genome G [--base K] [--evaluations N] [--step S] [--shape]");
    }
  }
  if (config_path.empty() || genome_path.empty()) ThrowInputError("", 0, "--config", "--config and --genome are required");
  if (evaluations < 1) ThrowInputError("", 0, "--evaluations", "must be >= 1");
  if (!(step > 0 && step <= 1)) ThrowInputError("", 0, "--step", "must be in (0, 1]");

  const Config config = LoadConfig(config_path);
  const Genome own = ApplyFixedGenes(LoadGenome(genome_path, config), config);
  std::vector<Gene> genes;
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    if (IsSweepableGene(static_cast<Gene>(g))) genes.push_back(static_cast<Gene>(g));
  }
  if (shape) genes.insert(genes.end(), std::begin(kShapeGenes), std::end(kShapeGenes));
  const std::size_t n = genes.size();

  const auto map = WalkerStrideMap::FromLife(SpecFor(own, config), config.simulation, base);
  if (!map) ThrowInputError(genome_path, 0, "--base", "the body's life has no such touchdown of foot A");
  // NOTE: the analysis's residual tolerance, but NewtonOptions' own difference step (cbrt of the
  // machine epsilon), not the analysis's 1e-6 with fallbacks: one step at every point, so that the
  // objective does not jump where a fallback would be taken. Hence its 5.3081 for body 938 against
  // pdw analyze's 5.3078.
  NewtonOptions newton;
  newton.tolerance = WalkerAnalysisOptions{}.tolerance;
  const FixedPoint start = FindFixedPoint(map->AsStrideMap(), map->base_state(), newton);
  if (!start.converged) {
    std::printf("no orbit from touchdown %d: %s, residual %.3g\n", base, start.failure.c_str(), start.residual);
    return 1;
  }
  double best = FloquetMultipliers(start.jacobian).max_abs;
  std::printf("the body's own orbit: max |multiplier| %.4f\n", best);

  std::vector<double> lo(n), hi(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {
    const GeneBounds& b = config.genes[Index(genes[i])];
    lo[i] = b.min;
    hi[i] = b.max;
    u[i] = hi[i] > lo[i] ? (own[genes[i]] - lo[i]) / (hi[i] - lo[i]) : 0.0;
  }
  Eigen::VectorXd last = start.state;
  std::vector<double> best_u = u;
  int count = 0;
  auto objective = [&](const std::vector<double>& x) {
    Genome g = own;
    for (std::size_t i = 0; i < n; ++i) g[genes[i]] = lo[i] + x[i] * (hi[i] - lo[i]);
    ++count;
    FixedPoint fp;
    if (shape) {
      const auto m = WalkerStrideMap::FromLife(MakeWalkerSpec(g, config), config.simulation, base);
      if (!m) return 1e4;
      fp = FindFixedPoint(m->AsStrideMap(), m->base_state(), newton);
    } else {
      fp = FindFixedPoint(map->WithBody(MakeWalkerSpec(g, config)).AsStrideMap(), last, newton);
    }
    if (!fp.converged) return 100.0 + std::min(fp.residual, 1e3);
    const double rho = FloquetMultipliers(fp.jacobian).max_abs;
    if (!shape) last = fp.state;
    if (rho < best) {
      best = rho;
      best_u = x;
      std::printf("evaluation %d: max |multiplier| %.4f\n", count, rho);
      std::fflush(stdout);
    }
    return rho;
  };
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_initial_step(step);
  opt.set_maxeval(evaluations);
  opt.set_min_objective(
      [](const std::vector<double>& x, std::vector<double>&, void* f) { return (*static_cast<decltype(objective)*>(f))(x); },
      &objective);
  double value = 0;
  try {
    opt.optimize(u, value);
  } catch (const std::exception& e) {
    std::printf("nlopt stopped: %s\n", e.what());
  }
  std::printf("best max |multiplier| %.4f after %d evaluations%s\n", best, count, best < 1 ? ": stable" : "");
  for (std::size_t i = 0; i < n; ++i) {
    std::printf("  %s %.10g\n", std::string(Info(genes[i]).name).c_str(), lo[i] + best_u[i] * (hi[i] - lo[i]));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const pdw::InputError& e) {
    std::fprintf(stderr, "orbit_stabilizer: %s\n", e.what());
    return 2;
  }
}
