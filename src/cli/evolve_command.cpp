// pdw evolve: the paper's genetic algorithm, CMA-ES, MAP-Elites or the portfolio (docs/search.md), on every core, resumable; under mpirun or srun, on
// every rank of the job (rank 0 searches and writes the run, the others evaluate).

#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <limits>

#include "cli/commands.hpp"
#include "cli/evaluation_backend.hpp"
#include "cli/numeric_option.hpp"
#include "cli/path_checks.hpp"
#include "core/config.hpp"
#include "core/input_error.hpp"
#include "evo/evaluator.hpp"
#include "evo/evolution.hpp"
#include "refine/champion_certification.hpp"

namespace pdw::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnInterrupt(int) { g_stop.store(true); }

struct EvolveArgs {
  std::string config, out;
  int workers = 0;  // 0: the default (all cores, shared among the ranks on a node)
  std::uint64_t seed = 0;
  int max_evaluations = 0;
  bool seed_given = false, budget_given = false, resume = false;
};

void PrintProgress(const GenerationReport& r, bool terminal) {
  const double rate = r.wall_time > 0 ? r.counts.evaluated / r.wall_time : 0.0;
  const int done = r.generation + 1;
  const double part = RunPartDone(r, done, r.bodies);
  const double left = SecondsLeft(r);
  if (terminal) {
    const int width = 30;
    const int filled = static_cast<int>(width * part);
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] gen %d/%d  %.0f evals/s  %.0fs left  best %.4g  steps %d   ", bar.c_str(), done,
                 r.generations, rate, left, r.champion_fitness, r.best_steps);
    if (part >= 1.0) std::fprintf(stderr, "\n");
  } else {
    // Generations are numbered from 0; the count in brackets is how many are done.
    std::fprintf(stderr,
                 "generation %d (%d/%d done): evaluated %d, reused %d, %.1f evals/s, best %.6g, champion %.6g, "
                 "steps %d, %.0fs left\n",
                 r.generation, done, r.generations, r.counts.evaluated, r.counts.reused, rate, r.best_fitness,
                 r.champion_fitness, r.best_steps, left);
    if (r.counts.refined > 0) {
      std::fprintf(stderr, "generation %d: refined %d launches, %d better, %d simulations\n", r.generation,
                   r.counts.refined, r.counts.refine_improved, r.counts.refine_simulations);
    }
  }
  std::fflush(stderr);
}

/// The search itself (rank 0, or the only process): reads the config, runs, reports. Bad input
/// throws InputError before the banner, so a refusal is one line.
int RunEvolution(const EvolveArgs& args, EvaluationBackend& backend) {
  CheckInputFile(args.config, "--config");
  Config config = LoadConfig(args.config);
  if (args.seed_given) config.evolution.seed = args.seed;
  // NOTE: as --seed, the override is part of the run's config.yaml, so --resume needs the same one.
  if (args.budget_given) config.evolution.max_evaluations = args.max_evaluations;
  EvolveOptions o;
  o.out_dir = args.out;
  o.resume = args.resume;
  const bool terminal = ::isatty(STDERR_FILENO);
  EvolveHooks hooks;
  hooks.on_generation = [terminal](const GenerationReport& g) { PrintProgress(g, terminal); };
  hooks.on_start = [&] {
    // The GA's generation size is P; CMA-ES's is its lambda, which its restarts change.
    const EvolutionDef& e = config.evolution;
    std::string size = std::string(ToString(e.algorithm));
    if (e.algorithm == SearchAlgorithm::kGa) size = "P=" + std::to_string(e.population);
    if (e.algorithm == SearchAlgorithm::kPortfolio) {
      size += " (cmaes for " + std::to_string(e.portfolio_cmaes_bodies) + " bodies, then ga P=" +
              std::to_string(e.population) + ")";
    }
    std::fprintf(stderr, "pdw evolve: %s -> %s, %s, G=%d, seed %llu, %s%s\n", args.config.c_str(),
                 o.out_dir.c_str(), size.c_str(), config.evolution.generations,
                 static_cast<unsigned long long>(config.evolution.seed), backend.Describe().c_str(),
                 o.resume ? ", resuming" : "");
  };
  if (config.evolution.certify_top > 0) {
    // evolution.certify_top: the gait analysis of each candidate, here, while the workers wait: its
    // Jacobians' strides on this process's threads (a few hundred strides each; docs/search.md,
    // "The certified champion").
    hooks.certify = [&config, threads = backend.LocalThreads()](const Individual& ind) {
      std::vector<std::string> log;
      const bool certified = CertifyChampion(ind.genome, config, &log, threads);
      for (const std::string& line : log) {
        std::fprintf(stderr, "pdw evolve: certifying body %lld (fitness %.6g): %s\n", static_cast<long long>(ind.id),
                     ind.result.fitness, line.c_str());
      }
      return certified;
    };
  }
  const EvolveOutcome r = Evolve(config, o, backend, g_stop, hooks);
  if (r.already_finished) {
    std::fprintf(stderr, "pdw evolve: the run is already complete (%s)\n", r.stop_reason.c_str());
    return 0;
  }
  if (r.interrupted) {
    std::fprintf(stderr, "\npdw evolve: interrupted; continue with --resume\n");
    return 130;
  }
  std::fprintf(stderr, "pdw evolve: done (%s); champion fitness %.6g, %d steps\n", r.stop_reason.c_str(),
               r.state.champion ? r.state.champion->result.fitness : 0.0,
               r.state.champion ? r.state.champion->result.steps : 0);
  if (const std::string w = backend.WorkReport(); !w.empty()) std::fprintf(stderr, "pdw evolve: %s\n", w.c_str());
  return 0;
}

int RunCommand(const EvolveArgs& args) {
  std::signal(SIGINT, OnInterrupt);
  std::signal(SIGTERM, OnInterrupt);
  return RunWithEvaluationBackend(args.workers, g_stop,
                                  [&](EvaluationBackend& backend) { return RunEvolution(args, backend); });
}

}  // namespace

void AddEvolveCommand(CLI::App& app, Action& action) {
  auto opt = std::make_shared<EvolveArgs>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve bodies with the paper's genetic algorithm, CMA-ES, MAP-Elites or the portfolio of CMA-ES then the GA (evolution.algorithm)");
  cmd->add_option("--config", opt->config, "Config file (YAML), e.g. configs/quick.yaml")->required();
  cmd->add_option("--out", opt->out, "Run directory to write (docs/run_directory.md)")->required();
  AddNumericOption(cmd, "--workers", opt->workers,
                   "Simulation threads (per rank under mpirun/srun; default: all cores, shared by the ranks on a node)",
                   1, 4096);
  auto* seed = AddNumericOption(cmd, "--seed", opt->seed, "Run seed (overrides evolution.seed)", std::uint64_t{0},
                                std::numeric_limits<std::uint64_t>::max());
  auto* budget = AddNumericOption(cmd, "--max-evaluations", opt->max_evaluations,
                                  "Evaluation budget: stop once this many bodies were judged (overrides "
                                  "evolution.max_evaluations; 0: none)",
                                  0, 1000000000);
  cmd->add_flag("--resume", opt->resume, "Continue the run in --out from its last checkpoint");
  cmd->callback([opt, seed, budget, &action] {
    opt->seed_given = seed->count() > 0;
    opt->budget_given = budget->count() > 0;
    action = [opt] { return RunCommand(*opt); };
  });
}

}  // namespace pdw::cli
