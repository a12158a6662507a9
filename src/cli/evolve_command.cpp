// pdw evolve: the paper's genetic algorithm, on every core, resumable.

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <thread>

#include "cli/commands.hpp"
#include "cli/path_checks.hpp"
#include "core/config.hpp"
#include "core/input_error.hpp"
#include "evo/evolution.hpp"

namespace pdw::cli {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnInterrupt(int) { g_stop.store(true); }

void PrintProgress(const GenerationReport& r, bool terminal) {
  const double rate = r.wall_time > 0 ? r.counts.evaluated / r.wall_time : 0.0;
  const int done = r.generation + 1;
  const double per_gen = done > 0 ? r.elapsed / done : 0.0;
  const double left = per_gen * (r.generations - done);
  if (terminal) {
    const int width = 30;
    const int filled = r.generations > 0 ? width * done / r.generations : width;
    std::string bar(filled, '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] gen %d/%d  %.0f evals/s  %.0fs left  best %.4g  steps %d   ", bar.c_str(), done,
                 r.generations, rate, left, r.champion_fitness, r.best_steps);
    if (done == r.generations) std::fprintf(stderr, "\n");
  } else {
    // Generations are numbered from 0; the count in brackets is how many are done.
    std::fprintf(stderr,
                 "generation %d (%d/%d done): evaluated %d, reused %d, %.1f evals/s, best %.6g, champion %.6g, "
                 "steps %d, %.0fs left\n",
                 r.generation, done, r.generations, r.counts.evaluated, r.counts.reused, rate, r.best_fitness,
                 r.champion_fitness, r.best_steps, left);
  }
  std::fflush(stderr);
}

}  // namespace

void AddEvolveCommand(CLI::App& app, Action& action) {
  struct Options {
    std::string config, out;
    int workers = 0;
    std::uint64_t seed = 0;
    bool seed_given = false, resume = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("evolve", "Evolve bodies with the paper's genetic algorithm");
  cmd->add_option("--config", opt->config, "Config file (YAML), e.g. configs/quick.yaml")->required();
  cmd->add_option("--out", opt->out, "Run directory to write (docs/run_directory.md)")->required();
  cmd->add_option("--workers", opt->workers, "Simulation threads (default: all cores)")->check(CLI::Range(1, 4096));
  auto* seed = cmd->add_option("--seed", opt->seed, "Run seed (overrides evolution.seed)");
  cmd->add_flag("--resume", opt->resume, "Continue the run in --out from its last checkpoint");
  cmd->callback([opt, seed, &action] {
    opt->seed_given = seed->count() > 0;
    action = [opt] {
      CheckInputFile(opt->config, "--config");
      Config config = LoadConfig(opt->config);
      if (opt->seed_given) config.evolution.seed = opt->seed;
      EvolveOptions o;
      o.out_dir = opt->out;
      o.resume = opt->resume;
      o.workers = opt->workers > 0 ? opt->workers : std::max(1u, std::thread::hardware_concurrency());
      std::signal(SIGINT, OnInterrupt);
      std::signal(SIGTERM, OnInterrupt);
      const bool terminal = ::isatty(STDERR_FILENO);
      std::fprintf(stderr, "pdw evolve: %s -> %s, P=%d, G=%d, seed %llu, %d workers%s\n", opt->config.c_str(),
                   o.out_dir.c_str(), config.evolution.population, config.evolution.generations,
                   static_cast<unsigned long long>(config.evolution.seed), o.workers, o.resume ? ", resuming" : "");
      const EvolveOutcome r = Evolve(config, o, g_stop, [terminal](const GenerationReport& g) { PrintProgress(g, terminal); });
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
      return 0;
    };
  });
}

}  // namespace pdw::cli
