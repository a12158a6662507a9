#include "refine/launch_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include <nlopt.hpp>

#include "evo/trial_batch.hpp"
#include "sim/evaluate.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace pdw {

namespace {

constexpr std::array<Gene, 5> kLaunchGenes = {Gene::r_ini, Gene::p_ini, Gene::theta_ini, Gene::v_ini, Gene::omega_ini};

/// The touchdowns of foot A in the life of `genome`, cut at `horizon` (unit: s).
std::vector<SectionCrossing> Crossings(const Genome& genome, const Config& config, double horizon) {
  SimulationDef def = config.simulation;
  def.max_time = horizon;
  const auto map = WalkerStrideMap::FromLife(SpecFor(genome, config), def, 0);
  return map ? map->crossings() : std::vector<SectionCrossing>{};
}

double ReturnError(const std::vector<SectionCrossing>& c) {
  double sum = 0;
  for (int k = 0; k < kRefineReturns; ++k) {
    // NOTE: a missing return costs 1: more than any return of a body that steps (a return of the
    // reference walker's transient is ~0.05), so fewer returns never beat more.
    sum += k + 1 < static_cast<int>(c.size()) ? (c[k + 1].state - c[k].state).norm() : 1.0;
  }
  return sum / kRefineReturns;
}

}  // namespace

double LaunchReturnError(const Genome& genome, const Config& config, double horizon) {
  return ReturnError(Crossings(genome, config, horizon));
}

RefineOutcome RefineLaunch(const Genome& genome, const Config& config) {
  RefineOutcome out;
  out.genome = genome;
  std::vector<Gene> genes;
  for (Gene g : kLaunchGenes) {
    const GeneBounds& s = config.genes[static_cast<std::size_t>(g)];
    if (s.evolve && s.max > s.min) genes.push_back(g);
  }
  // The horizon from the body's own life: room for the returns judged, not the whole life.
  const std::vector<SectionCrossing> life = Crossings(genome, config, config.simulation.max_time);
  out.simulations = 1;
  if (life.size() < 2) return out;
  const double stride = life[1].time - life[0].time;
  const double horizon = std::min(config.simulation.max_time, life[0].time + 2.0 * kRefineReturns * stride);
  out.error_before = out.error_after = LaunchReturnError(genome, config, horizon);
  ++out.simulations;
  // NOTE: BOBYQA needs at least two variables; one launch gene is left as it is.
  if (genes.size() < 2) return out;

  // The optimiser works in the genes' normalised space ([0, 1] each), so one step size fits all.
  const int n = static_cast<int>(genes.size());
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) {
    const GeneBounds& s = config.genes[static_cast<std::size_t>(genes[i])];
    x[i] = std::clamp((genome[genes[i]] - s.min) / (s.max - s.min), 0.0, 1.0);
  }
  auto genome_at = [&](const std::vector<double>& u) {
    Genome g = genome;
    for (int i = 0; i < n; ++i) {
      const GeneBounds& s = config.genes[static_cast<std::size_t>(genes[i])];
      g[genes[i]] = std::clamp(s.min + (s.max - s.min) * u[i], s.min, s.max);
    }
    return g;
  };
  struct Best {
    double error;
    Genome genome;
  } best{out.error_before, genome};
  int simulations = 0;
  auto objective = [&](const std::vector<double>& u) {
    const Genome g = genome_at(u);
    const double e = LaunchReturnError(g, config, horizon);
    ++simulations;
    // NOTE: strictly lower only: the first of equal errors is kept, whatever order NLopt tries.
    if (e < best.error) best = {e, g};
    return e;
  };
  using Objective = decltype(objective);
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  // A twentieth of each range: the launch of a body that steps is near one that walks, not anywhere.
  opt.set_initial_step(std::vector<double>(n, 0.05));
  opt.set_maxeval(config.evolution.refine_evaluations);
  opt.set_xtol_abs(1e-6);
  opt.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* data) { return (*static_cast<Objective*>(data))(u); },
      &objective);
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // NOTE: NLopt throws on round-off and similar ends; what it found so far is in `best`.
  }
  out.genome = best.genome;
  out.error_after = best.error;
  out.simulations += simulations;
  return out;
}

void RegisterLaunchRefinement() {
  static std::once_flag once;
  std::call_once(once, [] {
    RegisterTrialKind(kRefineLaunchTrials, [](const std::string& context) -> TrialFunction {
      auto setup = std::make_shared<std::pair<Config, std::vector<Genome>>>();
      DecodeRefineContext(context, setup->first, setup->second);
      return [setup](int index) {
        return EncodeRefineOutcome(RefineLaunch(setup->second.at(static_cast<std::size_t>(index)), setup->first));
      };
    });
  });
}

}  // namespace pdw
