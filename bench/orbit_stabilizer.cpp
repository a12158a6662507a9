// orbit_stabilizer: how stable can a body's orbit be made by its genes alone? An experiment program
// (docs/search.md, "A running orbit, found by Newton (session 16)"), not a timing benchmark.
//
//   orbit_stabilizer --config C.yaml --genome G.json [--base K] [--evaluations N] [--step S] [--shape]
//                    [--optimizer nelder-mead|cmaes] [--objective max|unstable] [--threads T]
//
// Finds the body's period-1 orbit by Newton from its life's touchdown K of foot A (default 0), then
// minimises an objective of the orbit's multipliers over the body's masses, springs and dampers
// (IsSweepableGene), each in the config's range, normalised to [0, 1], started at the body's genes
// with a first step of S (default 0.05) of each range. With --shape the lengths, the foot (r_foot,
// l_l1, l_l2, hip_len, h_foot, foot_x) and the slope vary too; a shape is another section, so each
// point's map is made from that body's own life and Newton starts at its touchdown K. Without it,
// every point's orbit is Newton's on the body's section (WalkerStrideMap::WithBody), from the last
// orbit found (Nelder-Mead) or from the orbit of the best point of the previous generations
// (CMA-ES, whose samples of a generation are then independent and run on T threads: the same
// result for any T). A point without an orbit scores 100 + its residual. Prints each better point
// as it is found, then the best one's multipliers, how many points had no orbit, and its genes; 2
// on bad usage or input (one line).
//
// The objectives: `max`, the largest |multiplier|; `unstable`, the sum of log |multiplier| over the
// multipliers outside the unit circle (how fast the orbit's unstable directions grow together),
// and log of the largest once none is outside, so that it goes on below 0 continuously. `max` sees
// one direction at a time, and on body 938 (5.31, 3.19, -1.40) it ends where three multipliers meet
// (2.48, Nelder-Mead); `unstable` traded one against the others there (the sum from 3.17 to 2.53,
// the largest from 5.31 to 8.39). docs/search.md has both.
// The optimisers: NLopt's Nelder-Mead (local, sequential) or pdw's CMA-ES (evo/cmaes.hpp, IPOP
// restarts; the coordinates are offsets from the body's genes, mapped into [0, 1] by BoundTransform).
//
// NOTE: Nelder-Mead, not BOBYQA: the largest |multiplier| is not smooth where two multipliers
// cross, and BOBYQA's quadratic model stalled there (body 938: 2.62 against Nelder-Mead's 2.48).

#include <algorithm>
#include <cmath>
#include <complex>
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
#include "evo/cmaes.hpp"
#include "sim/evaluate.hpp"
#include "sim/walker_spec.hpp"
#include "util/parallel_indices.hpp"
#include "walker_analysis/walker_analysis.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace {

using namespace pdw;

constexpr Gene kShapeGenes[] = {Gene::r_foot, Gene::l_l1, Gene::l_l2, Gene::hip_len, Gene::h_foot, Gene::foot_x, Gene::slope};

// One point's verdict: its cost, and its orbit and multipliers when Newton found one.
struct Point {
  double cost = 0;
  bool converged = false;
  Eigen::VectorXd state;
  Floquet floquet;
};

// The multipliers that matter, largest first: "5.308, 3.191, -1.404, -0.117" (complex as a+bi).
std::string Describe(const std::vector<std::complex<double>>& multipliers) {
  std::string out;
  char buf[64];
  for (const std::complex<double>& m : multipliers) {
    if (std::abs(m) < 0.01) break;
    if (std::abs(m.imag()) < 1e-12) {
      std::snprintf(buf, sizeof buf, "%s%.4g", out.empty() ? "" : ", ", m.real());
    } else {
      std::snprintf(buf, sizeof buf, "%s%.4g%+.4gi", out.empty() ? "" : ", ", m.real(), m.imag());
    }
    out += buf;
  }
  return out;
}

// The objective of an orbit's multipliers (the header comment: `max` or `unstable`).
double Cost(const Floquet& floquet, bool unstable_sum) {
  if (!unstable_sum) return floquet.max_abs;
  if (floquet.max_abs <= 1) return std::log(floquet.max_abs);
  double sum = 0;
  for (const std::complex<double>& m : floquet.multipliers) {
    if (std::abs(m) > 1) sum += std::log(std::abs(m));
  }
  return sum;
}

// A point without an orbit: only its cost.
Point NoOrbit(double cost) {
  Point p;
  p.cost = cost;
  return p;
}

// The point of a converged orbit. Multipliers that cannot be computed (a non-finite Jacobian) are no
// verdict: the point scores as one without an orbit, never as a stable one.
Point OrbitPoint(const FixedPoint& fp, bool unstable_sum) {
  Point p;
  p.floquet = FloquetMultipliers(fp.jacobian);
  if (!std::isfinite(p.floquet.max_abs)) return NoOrbit(100);
  p.converged = true;
  p.state = fp.state;
  p.cost = Cost(p.floquet, unstable_sum);
  return p;
}

int Run(int argc, char** argv) {
  std::string config_path, genome_path, optimizer = "nelder-mead", objective_name = "max";
  int base = 0, evaluations = 300, threads = 1;
  double step = 0.05;
  bool shape = false;
  const std::string usage =
      "usage: orbit_stabilizer --config C --genome G [--base K] [--evaluations N] [--step S] [--shape] "
      "[--optimizer nelder-mead|cmaes] [--objective max|unstable] [--threads T]";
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
    } else if (a == "--optimizer" && value) {
      optimizer = argv[++i];
    } else if (a == "--objective" && value) {
      objective_name = argv[++i];
    } else if (a == "--threads" && value) {
      threads = std::atoi(argv[++i]);
    } else {
      ThrowInputError("", 0, a, usage);
    }
  }
  if (config_path.empty() || genome_path.empty()) ThrowInputError("", 0, "--config", "--config and --genome are required");
  if (evaluations < 1) ThrowInputError("", 0, "--evaluations", "must be >= 1");
  if (!(step > 0 && step <= 1)) ThrowInputError("", 0, "--step", "must be in (0, 1]");
  if (optimizer != "nelder-mead" && optimizer != "cmaes") ThrowInputError("", 0, "--optimizer", "nelder-mead or cmaes");
  if (objective_name != "max" && objective_name != "unstable") ThrowInputError("", 0, "--objective", "max or unstable");
  if (threads < 1 || threads > 256) ThrowInputError("", 0, "--threads", "1 to 256");
  const bool unstable_sum = objective_name == "unstable";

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
  Point best = OrbitPoint(start, unstable_sum);
  // NOTE: the search needs the body's own orbit and multipliers: its state warm-starts CMA-ES.
  if (!best.converged) {
    std::printf("no multipliers for the orbit from touchdown %d: its Jacobian is not finite\n", base);
    return 1;
  }
  std::printf("the body's own orbit: max |multiplier| %.4f, objective %s %.4f (multipliers %s)\n",
              best.floquet.max_abs, objective_name.c_str(), best.cost, Describe(best.floquet.multipliers).c_str());

  std::vector<double> lo(n), hi(n), u(n);
  for (std::size_t i = 0; i < n; ++i) {
    const GeneBounds& b = config.genes[Index(genes[i])];
    lo[i] = b.min;
    hi[i] = b.max;
    u[i] = hi[i] > lo[i] ? (own[genes[i]] - lo[i]) / (hi[i] - lo[i]) : 0.0;
  }
  // The orbit at the point x (normalised genes), Newton from `warm` on the body's section, or from
  // its own life's touchdown for another shape.
  auto evaluate = [&](const std::vector<double>& x, const Eigen::VectorXd& warm) {
    Genome g = own;
    for (std::size_t i = 0; i < n; ++i) g[genes[i]] = lo[i] + x[i] * (hi[i] - lo[i]);
    FixedPoint fp;
    if (shape) {
      const auto m = WalkerStrideMap::FromLife(MakeWalkerSpec(g, config), config.simulation, base);
      if (!m) return NoOrbit(1e4);
      fp = FindFixedPoint(m->AsStrideMap(), m->base_state(), newton);
    } else {
      fp = FindFixedPoint(map->WithBody(MakeWalkerSpec(g, config)).AsStrideMap(), warm, newton);
    }
    if (!fp.converged) return NoOrbit(100.0 + std::min(fp.residual, 1e3));
    return OrbitPoint(fp, unstable_sum);
  };
  std::vector<double> best_u = u;
  int count = 0, lost = 0;
  auto record = [&](const std::vector<double>& x, const Point& p, int at) {
    if (!p.converged) ++lost;
    if (!p.converged || p.cost >= best.cost) return;
    best = p;
    best_u = x;
    std::printf("evaluation %d: max |multiplier| %.4f, objective %.4f\n", at, p.floquet.max_abs, p.cost);
    std::fflush(stdout);
  };

  if (optimizer == "nelder-mead") {
    Eigen::VectorXd last = start.state;
    auto objective = [&](const std::vector<double>& x) {
      const Point p = evaluate(x, last);
      ++count;
      if (p.converged && !shape) last = p.state;
      record(x, p, count);
      return p.cost;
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
  } else {
    // CMA-ES on offsets y from the body's genes: x = BoundTransform(u + y), so the search starts at
    // the body (exactly, for genes inside [0.05, 0.95] of their range) with step S.
    CmaesSettings s;
    s.dimension = static_cast<int>(n);
    s.sigma0 = step;
    s.restarts = CmaesRestarts::kIpop;
    s.init_lo = s.init_hi = 0.0;
    Cmaes cmaes(s, /*seed=*/1);
    for (std::uint64_t generation = 0; count < evaluations && !cmaes.finished(); ++generation) {
      const Eigen::MatrixXd& y = cmaes.Ask(generation);
      const int lambda = static_cast<int>(y.cols());
      std::vector<std::vector<double>> xs(static_cast<std::size_t>(lambda), std::vector<double>(n));
      for (int k = 0; k < lambda; ++k) {
        for (std::size_t i = 0; i < n; ++i) xs[k][i] = BoundTransform(u[i] + y(static_cast<Eigen::Index>(i), k));
      }
      std::vector<Point> points(static_cast<std::size_t>(lambda));
      const Eigen::VectorXd warm = best.state;  // one warm start for the whole generation
      ForEachIndex(lambda, threads, [&](int k) { points[static_cast<std::size_t>(k)] = evaluate(xs[k], warm); });
      std::vector<double> costs(static_cast<std::size_t>(lambda));
      for (int k = 0; k < lambda; ++k) {
        costs[static_cast<std::size_t>(k)] = points[static_cast<std::size_t>(k)].cost;
        record(xs[k], points[static_cast<std::size_t>(k)], count + k + 1);
      }
      count += lambda;
      cmaes.Tell(costs, generation);
    }
  }
  std::printf("best max |multiplier| %.4f after %d evaluations%s (objective %s %.4f; multipliers %s; "
              "%d points without an orbit)\n",
              best.floquet.max_abs, count, best.floquet.max_abs < 1 ? ": stable" : "", objective_name.c_str(),
              best.cost, Describe(best.floquet.multipliers).c_str(), lost);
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
