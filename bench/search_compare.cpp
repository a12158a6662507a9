// search_compare: what a batch of finished `pdw evolve` runs found within one evaluation budget
// (docs/benchmarks.md, "## Search comparison"; `make -f Makefile.experiments search-compare`).
//
//   search_compare --budget N --trace TRACE.csv [--page DIR] [--half-step] [--quarter-step] [--gait walk|run] [--workers W] RUN_DIR...   > runs.csv
//
// For each run it reads config.yaml, individuals.csv and generations.csv, looks only at the bodies
// with id < N (so every algorithm is judged on the same first N bodies, whatever its generation
// size) and writes one row to stdout:
//
//   run, algorithm, seed, evaluations, best_certified_steps, first_walker, walker_steps,
//   walker_period, walker_max_multiplier, first_runner, runner_steps, runner_period,
//   runner_max_multiplier, analysed, wall_time
//
// best_certified_steps is the highest `certified_steps` fitness (sim/evaluation.hpp, CertifiedSteps:
// class steps / (1 + return error / fitness.certified_scale)) among those bodies, whatever fitness
// the run evolved with. first_walker is the first id that is a *certified walker*: gait class walk,
// at least 20 class steps, and the runs' own certifying analysis (refine/champion_certification.hpp,
// CertifyingAnalysis: `pdw analyze` without robustness, Newton on periods 1 and 2 only) finds a
// converged period-1 or period-2 fixed point with every multiplier inside the unit circle;
// first_runner the same with class run. -1 when none. NOTE: before session 19 the judge used
// AnalyzeWalker's periods 1, 2 and 4, whose period-4 tries were most of its time and could take a
// period-4 orbit for a candidate's verdict where the run's certificate looks at 1 and 2 alone.
// Only bodies that pass the cheap screen (class, class steps, a limit-cycle period of 1 or 2 within
// simulation.limit_cycle_tolerance in the evaluation, and not a reused result) are analysed
// (`analysed` counts them). With --half-step a first walker or runner must also be certified at half
// each run's world.time_step, the same orbit continued there and the life keeping to it, as
// evolution.certify_half_step certifies in a run (CertifiedAtHalfTheStepToo): an orbit certified at
// one step only can be the step grid's (docs/analysis.md). With --quarter-step, one halving further
// as evolution.certify_quarter_step certifies (CertifiedAtAQuarterOfTheStepToo): at a quarter of the
// step as well, the orbit at half the step continued there (it implies --half-step). With --gait walk (run) only walkers (runners) are
// analysed, and the other gait's columns stay -1: a runner search's runs hold hundreds of screened
// walkers, each an analysis of seconds. wall_time is the sum of generations.csv's wall_time over
// the generations that hold those ids (unit: s; on the machine that ran them).
//
// --workers W (default 1) analyses W screened candidates of a gait at once, on W threads, in id
// order; the first certified of them is the gait's answer, exactly as one at a time would find it,
// and `analysed` counts what one at a time would have analysed (up to and including that one), so
// the output is the same bytes for any W.
//
// TRACE.csv gets, per run, the best certified steps so far after every budget/64 bodies:
//   run, evaluations, best_certified_steps
// (a run that stopped on its first certified gait, evolution.stop_certified, carried on flat to the
// budget).
//
// With --page, DIR (new) gets the comparison's page (reports/search_summary.hpp): per group (a run's
// folder name without its seed, GroupOf, with its algorithm and the incline or "slope evolved"), the
// median and spread over seeds of the best certified steps against evaluations, and the success
// rates.
//
// Exit 0; 2 on bad usage or an unreadable run (one line on stderr naming the file).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "evo/evolution.hpp"
#include "evo/run_format.hpp"
#include "refine/champion_certification.hpp"
#include "reports/search_summary.hpp"
#include "sim/evaluation.hpp"
#include "sim/gait.hpp"
#include "util/parallel_indices.hpp"
#include "walker_analysis/walker_analysis.hpp"

namespace {

using namespace pdw;

// A run's group on the page: its folder's name without the seed at its end ("map_elites_free_3",
// "quick_s4": "map_elites_free", "quick"), so that the seeds of one batch line are one group and
// settings that share an algorithm and a slope rule (the free setting and the walker's world with
// the slope free) stay apart. A name with no seed at its end is a group of its own.
std::string GroupOf(const std::string& dir) {
  std::string name = std::filesystem::path(dir).lexically_normal().filename().string();
  if (name.empty()) name = std::filesystem::path(dir).lexically_normal().parent_path().filename().string();
  std::size_t end = name.size();
  while (end > 0 && name[end - 1] >= '0' && name[end - 1] <= '9') --end;
  if (end == name.size() || end == 0) return name;
  std::size_t cut = end;
  if (cut > 0 && name[cut - 1] == 's') --cut;
  if (cut > 0 && name[cut - 1] == '_') return name.substr(0, cut - 1);
  return name;
}

// Whether the run in `dir` finished on its first certified gait (its checkpoint's stop reason).
// A checkpoint that cannot be read says no: the run is then judged as far as it went.
bool StoppedCertified(const std::string& dir) {
  std::ifstream in(dir + "/" + kCheckpointFile);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("state") || !j["state"].is_object()) return false;
  const nlohmann::json& state = j["state"];
  const auto finished = state.find("finished");
  const auto reason = state.find("stop_reason");
  return finished != state.end() && finished->is_boolean() && finished->get<bool>() && reason != state.end() &&
         reason->is_string() && reason->get<std::string>() == "certified";
}

struct Row {
  std::int64_t id = 0;
  int generation = 0;
  Genome genome;
  GaitClass gait = GaitClass::kFall;
  int class_steps = 0;
  int period = 0;
  double error = -1;
  bool reused = false;
};

struct Found {
  std::int64_t id = -1;
  int steps = 0, period = 0;
  double max_multiplier = 0;
};

/// One candidate's verdict.
struct Verdict {
  bool certified = false;
  int steps = 0, period = 0;
  double max_multiplier = 0;
};

/// The first certified of `candidates` (rows' indices, in id order) for `target`, analysed
/// `workers` at a time; adds to `analysed` the candidates one at a time would have analysed.
Found FirstCertified(const std::vector<Row>& rows, const std::vector<std::size_t>& candidates, TargetGait target,
                     const Config& config, int halvings, int workers, int& analysed) {
  // The run's own certificate for this gait (refine/champion_certification.hpp), at one step, at
  // two (certify_half_step) or at three (certify_quarter_step).
  const auto judge = [&](std::size_t c) {
    const Genome& genome = rows[c].genome;
    const WalkerAnalysis a = CertifyingAnalysis(genome, config);
    WalkerAnalysis half;
    const bool certified = IsCertifiedChampion(a, target) &&
                           (halvings < 1 || CertifiedAtHalfTheStepToo(genome, config, a, target, nullptr, 1, &half)) &&
                           (halvings < 2 || CertifiedAtAQuarterOfTheStepToo(genome, config, half, target));
    return Verdict{certified, a.evaluation.gait.class_steps, a.fixed_point.period, a.floquet.max_abs};
  };
  std::vector<Verdict> verdicts(static_cast<std::size_t>(workers));
  for (std::size_t first = 0; first < candidates.size(); first += static_cast<std::size_t>(workers)) {
    const std::size_t n = std::min(static_cast<std::size_t>(workers), candidates.size() - first);
    ForEachIndex(static_cast<int>(n), workers, [&](int k) { verdicts[static_cast<std::size_t>(k)] = judge(candidates[first + static_cast<std::size_t>(k)]); });
    for (std::size_t k = 0; k < n; ++k) {
      ++analysed;
      const Verdict& v = verdicts[k];
      if (v.certified) return {rows[candidates[first + k]].id, v.steps, v.period, v.max_multiplier};
    }
  }
  return {};
}

/// The `certified_steps` fitness of a row, through the one definition (sim/evaluation.cpp).
double CertifiedStepsOf(const Row& r, double scale) {
  Evaluation e;
  e.gait.class_steps = r.class_steps;
  e.limit_cycle.period = r.period;
  const int index = r.period == 1 ? 0 : r.period == 2 ? 1 : r.period == 4 ? 2 : -1;
  if (index >= 0) e.limit_cycle.return_error[static_cast<std::size_t>(index)] = r.error;
  return CertifiedSteps(e, scale, TargetGait::kAny);
}

std::string Csv(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int Run(int argc, char** argv) {
  std::int64_t budget = 0;
  std::string trace_path, page_dir;
  int halvings = 0;  // 1 with --half-step, 2 with --quarter-step
  bool judge_walkers = true, judge_runners = true;
  int workers = 1;
  std::vector<std::string> runs;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--budget" && i + 1 < argc) {
      budget = std::atoll(argv[++i]);
    } else if (a == "--trace" && i + 1 < argc) {
      trace_path = argv[++i];
    } else if (a == "--page" && i + 1 < argc) {
      page_dir = argv[++i];
    } else if (a == "--half-step") {
      halvings = std::max(halvings, 1);
    } else if (a == "--quarter-step") {
      halvings = 2;
    } else if (a == "--gait" && i + 1 < argc) {
      const std::string gait = argv[++i];
      if (gait != "walk" && gait != "run") {
        std::fprintf(stderr, "search_compare: --gait %s: valid: walk, run\n", gait.c_str());
        return 2;
      }
      judge_walkers = gait == "walk";
      judge_runners = gait == "run";
    } else if (a == "--workers" && i + 1 < argc) {
      const std::string w = argv[++i];
      char* end = nullptr;
      const long n = std::strtol(w.c_str(), &end, 10);
      if (w.empty() || *end != '\0' || n < 1 || n > 1024) {
        std::fprintf(stderr, "search_compare: --workers %s: valid: an integer from 1 to 1024\n", w.c_str());
        return 2;
      }
      workers = static_cast<int>(n);
    } else {
      runs.push_back(a);
    }
  }
  if (budget <= 0 || trace_path.empty() || runs.empty()) {
    std::fprintf(stderr, "usage: search_compare --budget N (>= 1) --trace TRACE.csv [--page DIR] [--half-step] [--quarter-step] [--gait walk|run] [--workers W] RUN_DIR...\n");
    return 2;
  }
  // NOTE: never overwrite a file this program did not create (the trace is new or refused).
  if (std::filesystem::exists(trace_path)) {
    std::fprintf(stderr, "search_compare: %s exists; give a new file\n", trace_path.c_str());
    return 2;
  }
  if (!page_dir.empty() && std::filesystem::exists(page_dir)) {
    std::fprintf(stderr, "search_compare: %s exists; give a new folder\n", page_dir.c_str());
    return 2;
  }
  std::vector<reports::SearchRunResult> results;
  std::ofstream trace(trace_path);
  trace << "run,evaluations,best_certified_steps\n";
  std::printf(
      "run,algorithm,seed,evaluations,best_certified_steps,first_walker,walker_steps,walker_period,"
      "walker_max_multiplier,first_runner,runner_steps,runner_period,runner_max_multiplier,analysed,wall_time\n");

  const auto& icols = IndividualColumns();
  const std::size_t c_gen = ColumnIndex(icols, "generation"), c_id = ColumnIndex(icols, "id"),
                    c_class = ColumnIndex(icols, "gait_class"), c_steps = ColumnIndex(icols, "class_steps"),
                    c_period = ColumnIndex(icols, "limit_cycle_period"),
                    c_error = ColumnIndex(icols, "limit_cycle_error"), c_reused = ColumnIndex(icols, "reused"), c_gene0 = ColumnIndex(icols, kGenes[0].name);
  const auto& gcols = GenerationColumns();
  const std::size_t g_gen = ColumnIndex(gcols, "generation"), g_wall = ColumnIndex(gcols, "wall_time");

  for (const std::string& dir : runs) {
    const Config config = LoadConfig(dir + "/" + kConfigFile);
    std::vector<Row> rows;
    int last_generation = -1;
    ReadRunCsv(dir + "/" + kIndividualsFile, icols, [&](const CsvRecord& rec) {
      Row r;
      r.id = static_cast<std::int64_t>(rec.values[c_id]);
      if (r.id >= budget) return;
      r.generation = static_cast<int>(rec.values[c_gen]);
      for (std::size_t g = 0; g < kGeneCount; ++g) r.genome.values[g] = rec.values[c_gene0 + g];
      r.gait = static_cast<GaitClass>(static_cast<int>(rec.values[c_class]));
      r.class_steps = static_cast<int>(rec.values[c_steps]);
      r.period = static_cast<int>(rec.values[c_period]);
      r.error = rec.values[c_error];
      r.reused = rec.values[c_reused] != 0;
      last_generation = std::max(last_generation, r.generation);
      rows.push_back(r);
    });
    double wall = 0;
    ReadRunCsv(dir + "/" + kGenerationsFile, gcols, [&](const CsvRecord& rec) {
      if (static_cast<int>(rec.values[g_gen]) <= last_generation) wall += rec.values[g_wall];
    });

    const double scale = config.fitness.certified_scale;
    const std::int64_t every = std::max<std::int64_t>(1, budget / 64);
    double best = 0;
    std::vector<std::size_t> walker_candidates, runner_candidates;
    reports::SearchRunResult result;
    const GeneBounds& slope = config.genes[Index(Gene::slope)];
    result.run = dir;
    result.group = GroupOf(dir) + " (" + std::string(ToString(config.evolution.algorithm)) + ", " +
                   (slope.evolve ? std::string("slope evolved") : Csv(config.world.slope_deg) + " deg") + ")";
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      best = std::max(best, CertifiedStepsOf(r, scale));
      if ((static_cast<std::int64_t>(i) + 1) % every == 0 || i + 1 == rows.size()) {
        trace << dir << "," << i + 1 << "," << Csv(best) << "\n";
        result.trace.emplace_back(static_cast<std::int64_t>(i) + 1, best);
      }
      std::vector<std::size_t>* candidates = r.gait == GaitClass::kWalk && judge_walkers  ? &walker_candidates
                                             : r.gait == GaitClass::kRun && judge_runners ? &runner_candidates
                                                                                          : nullptr;
      // NOTE: the screen. A reused row's genome was judged at an earlier id (a GA survivor, a
      // duplicate), so it cannot be the first; and a gait whose own return error in the evolution
      // exceeds simulation.limit_cycle_tolerance is not on a cycle Newton could converge to. Each
      // analysis costs tens of strides, and a GA run holds thousands of copies of its walker.
      if (!candidates || r.reused || r.class_steps < kCertifiedMinClassSteps || (r.period != 1 && r.period != 2) ||
          !(r.error <= config.simulation.limit_cycle_tolerance)) {
        continue;
      }
      candidates->push_back(i);
    }
    int analysed = 0;
    const Found walker = FirstCertified(rows, walker_candidates, TargetGait::kWalk, config, halvings, workers, analysed);
    const Found runner = FirstCertified(rows, runner_candidates, TargetGait::kRun, config, halvings, workers, analysed);
    // NOTE: a run that ended on its first certified gait (evolution.stop_certified) stopped because
    // it had what the budget was for; its best so far could only have grown. Its trace goes on flat
    // to the budget (a lower bound), so that the page's line of its group is not cut at the earliest
    // such stop. An interrupted or otherwise shorter run is not extended: it is compared only on the
    // bodies it evaluated.
    if (StoppedCertified(dir)) {
      for (std::int64_t k = (static_cast<std::int64_t>(rows.size()) / every + 1) * every; k <= budget; k += every) {
        trace << dir << "," << k << "," << Csv(best) << "\n";
        result.trace.emplace_back(k, best);
      }
    }
    std::printf("%s,%s,%llu,%zu,%s,%lld,%d,%d,%s,%lld,%d,%d,%s,%d,%s\n", dir.c_str(),
                std::string(ToString(config.evolution.algorithm)).c_str(),
                static_cast<unsigned long long>(config.evolution.seed), rows.size(), Csv(best).c_str(),
                static_cast<long long>(walker.id), walker.steps, walker.period, Csv(walker.max_multiplier).c_str(),
                static_cast<long long>(runner.id), runner.steps, runner.period, Csv(runner.max_multiplier).c_str(),
                analysed, Csv(wall).c_str());
    std::fflush(stdout);
    result.evaluations = static_cast<std::int64_t>(rows.size());
    result.best_certified_steps = best;
    result.first_walker = walker.id;
    result.first_runner = runner.id;
    result.wall_time = wall;
    results.push_back(std::move(result));
  }
  if (!page_dir.empty()) {
    std::filesystem::create_directories(page_dir);
    reports::WriteSearchComparisonPage(page_dir, results, budget);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const pdw::InputError& e) {
    std::fprintf(stderr, "search_compare: %s\n", e.what());
    return 2;
  }
}
