#include "evo/evolution.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>

#include "evo/evaluator.hpp"
#include "evo/population.hpp"
#include "evo/search_algorithm.hpp"
#include "util/atomic_file.hpp"

namespace pdw {

double RunPartDone(const GenerationReport& r, int generations_done, std::int64_t bodies) {
  double part = r.generations > 0 ? static_cast<double>(generations_done) / r.generations : 0.0;
  if (r.max_bodies > 0) part = std::max(part, static_cast<double>(bodies) / static_cast<double>(r.max_bodies));
  return std::min(1.0, part);
}

double SecondsLeft(const GenerationReport& r) {
  const double part = RunPartDone(r, r.generation + 1, r.bodies);
  const double here = part - RunPartDone(r, r.first_generation, r.first_bodies);
  return here > 0 ? r.elapsed * (1.0 - part) / here : 0.0;
}

EvolveOutcome Evolve(const Config& config, const EvolveOptions& options, EvaluationBackend& backend,
                     const std::atomic<bool>& stop, const EvolveHooks& hooks) {
  ValidateForSearch(config);  // before the run directory is touched
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  EvolveOutcome out;
  RunState& state = out.state;
  const bool has_checkpoint = std::filesystem::exists(options.out_dir + "/checkpoint.json");
  RunDirectory run = options.resume && has_checkpoint ? RunDirectory::Resume(options.out_dir, config, state)
                                                      : RunDirectory::Create(options.out_dir, config);
  if (state.finished) {
    out.already_finished = true;
    out.stop_reason = state.stop_reason;
    return out;
  }
  // The algorithm, at its start or where the checkpoint left it (RunDirectory::Resume has already
  // read its state through the same code, so a damaged one was refused before anything changed).
  const std::unique_ptr<Search> search = MakeSearch(config);
  state.algorithm = std::string(search->name());
  if (state.generation >= 0) search->LoadState(state.search_state, options.out_dir + "/checkpoint.json", "state.algorithm_state");
  if (hooks.on_start) hooks.on_start();
  const EvolutionDef& e = config.evolution;
  std::vector<Genome> refused;  // bodies stop_certified's analysis refused in this process
  const int first_generation = state.generation + 1;
  const std::int64_t first_bodies = state.next_id;
  while (true) {
    const int g = state.generation + 1;
    const auto gen_start = Clock::now();
    Population pop = search->Ask(state.population, g, state.next_id);
    EvaluationCounts counts;
    if (!EvaluatePopulation(pop, state.population, config, backend, stop, counts)) {
      out.interrupted = true;
      out.stop_reason = "interrupted";
      return out;
    }
    search->Tell(pop, g);
    state.search_state = search->SaveState();
    if (e.certify_hall > 0) UpdateHall(state.hall, pop, g, e.certify_hall, config.fitness.target_gait);
    // The champion: highest fitness ever; the earliest wins a tie.
    for (const Individual& ind : pop) {
      if (!state.champion || ind.result.fitness > state.champion->result.fitness) {
        state.champion = ind;
        state.champion_generation = g;
      }
    }
    const Individual* best = &pop[0];
    int most_steps = 0;
    for (const Individual& ind : pop) {
      if (ind.result.fitness > best->result.fitness) best = &ind;
      most_steps = std::max(most_steps, ind.result.steps);
    }
    state.generation = g;
    state.population = std::move(pop);
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    if (g + 1 >= e.generations) state.stop_reason = "generations";
    else if (e.target_fitness > 0 && state.champion->result.fitness >= e.target_fitness) state.stop_reason = "target_fitness";
    else if (e.target_steps > 0 && most_steps >= e.target_steps) state.stop_reason = "target_steps";
    // NOTE: next_id counts every body any algorithm has asked for (ids are given in order from 0),
    // so the budget means the same for the GA, CMA-ES and MAP-Elites, and a resumed run reads it
    // back from its checkpoint.
    else if (e.max_evaluations > 0 && state.next_id >= e.max_evaluations) state.stop_reason = "max_evaluations";
    else if (search->Finished()) state.stop_reason = "converged";
    // evolution.stop_certified: at most one analysis a generation, of its new body closest to a
    // cycle, and only in a generation that no other rule ends: a run that ends anyway certifies
    // certify_top's candidates below, exactly as without the option.
    // NOTE: before the generation is written, as the final certification is, so a kill while
    // certifying redoes the generation and the analysis to the same bits.
    bool certified_now = false;
    if (state.stop_reason.empty() && e.stop_certified && hooks.certify) {
      const Individual* c = StopCandidate(state.population, config.fitness.target_gait);
      // NOTE: a genome refused before (bred again, so not reused) is refused again without a
      // second analysis: the same candidate and the same outcome, so a resumed run, which has
      // forgotten the list, decides the same.
      if (c && std::find(refused.begin(), refused.end(), c->genome) == refused.end()) {
        if (hooks.certify(*c)) {
          state.champion = *c;
          state.champion_generation = g;
          state.stop_reason = "certified";
          certified_now = true;
        } else {
          refused.push_back(c->genome);
        }
      }
    }
    state.finished = !state.stop_reason.empty();
    // NOTE: a run stopped on a certified gait has its certified champion; every other stop
    // certifies certify_top's candidates.
    if (state.finished && !certified_now && e.certify_top > 0 && hooks.certify) {
      // NOTE: before the last generation is written, so the final checkpoint and champion.json
      // hold the certified champion, and a kill while certifying redoes the generation and the
      // certification to the same bits.
      for (const Individual* c : CertificationCandidates(state, e.certify_top, config.fitness.target_gait)) {
        // NOTE: a body stop_certified refused is refused again (the analysis is a pure function of
        // the genome and the config), so it is not analysed twice; after a resume the list is
        // empty and the analysis is repeated, to the same answer.
        if (std::find(refused.begin(), refused.end(), c->genome) != refused.end()) continue;
        if (!hooks.certify(*c)) continue;
        if (c->id != state.champion->id) {
          // A hall member keeps the generation it was born in (the checkpoint's champion_generation
          // is checked against individuals.csv on resume); any other candidate is of generation g.
          int born = g;
          for (const HallEntry& h : state.hall) {
            if (&h.individual == c) born = h.generation;
          }
          state.champion = *c;
          state.champion_generation = born;
        }
        break;
      }
    }
    GenerationSummary summary{g, counts, std::chrono::duration<double>(Clock::now() - gen_start).count(),
                              search->Figures()};
    run.WriteGeneration(state.population, summary, state);
    for (const RunFile& f : search->Files()) WriteFileAtomically(options.out_dir + "/" + f.name, f.text);
    if (hooks.on_generation) {
      hooks.on_generation({g, e.generations, counts, summary.wall_time, elapsed, best->result.fitness, most_steps,
                           state.champion->result.fitness, state.next_id, e.max_evaluations, first_generation,
                           first_bodies});
    }
    if (state.finished) {
      out.stop_reason = state.stop_reason;
      return out;
    }
    // NOTE: a wall-clock stop leaves the run unfinished on purpose: --resume continues it.
    if (e.wall_time_limit > 0 && elapsed >= e.wall_time_limit) {
      out.stop_reason = "wall_time_limit";
      return out;
    }
    if (stop.load()) {
      out.interrupted = true;
      out.stop_reason = "interrupted";
      return out;
    }
  }
}

const Individual* StopCandidate(const Population& generation, TargetGait target) {
  const Individual* best = nullptr;
  double best_error = 0.0;
  for (const Individual& ind : generation) {
    const LimitCycle& lc = ind.result.limit_cycle;
    if (ind.reused || !RepeatsWithCertifiableSteps(ind.result, target)) continue;
    const double error = lc.return_error[static_cast<std::size_t>(lc.period - 1)];
    if (!best || error < best_error || (error == best_error && ind.id < best->id)) {
      best = &ind;
      best_error = error;
    }
  }
  return best;
}

double HallError(const Evaluation& result) {
  double error = std::numeric_limits<double>::infinity();
  for (int i : {0, 1}) {
    const double e = result.limit_cycle.return_error[static_cast<std::size_t>(i)];
    if (e >= 0) error = std::min(error, e);
  }
  return error;
}

void UpdateHall(std::vector<HallEntry>& hall, const Population& generation, int g, int size, TargetGait target) {
  for (const Individual& ind : generation) {
    if (!HasCertifiableSteps(ind.result.gait, target)) continue;
    // NOTE: a survivor or a duplicate of a kept genome is the same body with the same life (the
    // evaluation is a pure function of the genome); the first one kept, the earliest, stays.
    bool seen = false;
    for (const HallEntry& h : hall) seen = seen || h.individual.genome == ind.genome;
    if (!seen) hall.push_back({ind, g});
  }
  std::stable_sort(hall.begin(), hall.end(), [](const HallEntry& a, const HallEntry& b) {
    const double ea = HallError(a.individual.result), eb = HallError(b.individual.result);
    if (ea != eb) return ea < eb;
    return a.individual.id < b.individual.id;
  });
  if (static_cast<int>(hall.size()) > size) hall.resize(static_cast<std::size_t>(size));
}

std::vector<const Individual*> CertificationCandidates(const RunState& state, int top, TargetGait target) {
  std::vector<const Individual*> ranked;
  if (state.champion) ranked.push_back(&*state.champion);
  for (const HallEntry& h : state.hall) ranked.push_back(&h.individual);
  std::vector<const Individual*> pop;
  for (const Individual& ind : state.population) pop.push_back(&ind);
  std::stable_sort(pop.begin(), pop.end(),
                   [](const Individual* a, const Individual* b) { return a->result.fitness > b->result.fitness; });
  ranked.insert(ranked.end(), pop.begin(), pop.end());
  std::vector<const Individual*> out;
  for (const Individual* c : ranked) {
    if (static_cast<int>(out.size()) >= top) break;
    if (!HasCertifiableSteps(c->result.gait, target)) continue;
    bool seen = false;
    for (const Individual* o : out) seen = seen || o->genome == c->genome;
    if (!seen) out.push_back(c);
  }
  return out;
}

EvolveOutcome Evolve(const Config& config, const EvolveOptions& options, const std::atomic<bool>& stop,
                     const std::function<void(const GenerationReport&)>& on_generation) {
  ThreadBackend threads(options.workers);
  return Evolve(config, options, threads, stop, {{}, on_generation, {}});
}

}  // namespace pdw
