#include "evo/ga_search.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"

namespace pdw {

void UpdateGaRestart(GaRestartState& s, const Population& evaluated, int generation, int stall) {
  double best = -HUGE_VAL;
  bool timer = false;
  for (const Individual& ind : evaluated) {
    best = std::max(best, ind.result.fitness);
    timer = timer || ind.result.death == DeathReason::kTimeout;
  }
  if (generation == s.line_start) {
    s.best = best;
    s.best_generation = generation;
    s.reached_timer = timer;
  } else {
    // NOTE: a relative rise, not any rise: a converged line's best creeps up by mutation noise
    // (eq. 1 is continuous in distance and posture) for ever without taking another step.
    if (best > s.best + kGaRestartMinGain * std::abs(s.best)) s.best_generation = generation;
    s.best = std::max(s.best, best);
    s.reached_timer = s.reached_timer || timer;
  }
  // NOTE: a line with a body alive at the timer has found a walker (or a runner): the fitness then
  // climbs by stability and posture, slowly, and a restart would throw the walker's line away.
  s.restart_next = stall > 0 && !s.reached_timer && generation - s.best_generation >= stall;
}

Population GaSearch::Ask(const Population& last, int generation, std::int64_t& next_id) {
  if (generation > 0 && restart_.restart_next) {
    restart_.line_start = generation;
    ++restart_.restarts;
    restart_.restart_next = false;
    return FreshPopulation(config_, generation, next_id);
  }
  // NOTE: exactly the calls the run loop made before the seam existed, so a GA run's files are
  // byte for byte those of earlier pdw (tests/evo/search_ga_test.cpp holds a run made before it).
  return generation == 0 ? InitialPopulation(config_, next_id) : NextGeneration(last, config_, generation, next_id);
}

void GaSearch::Tell(const Population& evaluated, int generation) {
  if (config_.evolution.restart_stall > 0) UpdateGaRestart(restart_, evaluated, generation, config_.evolution.restart_stall);
}

nlohmann::json GaSearch::SaveState() const {
  if (config_.evolution.restart_stall == 0) return nullptr;
  // NOTE: the best fitness as its 17 significant digits in JSON (nlohmann round-trips doubles),
  // so a resumed run decides its restarts on the same bits.
  return {{"line_start", restart_.line_start},   {"restarts", restart_.restarts},
          {"best", restart_.best},               {"best_generation", restart_.best_generation},
          {"reached_timer", restart_.reached_timer}, {"restart_next", restart_.restart_next}};
}

void GaSearch::LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) {
  if (config_.evolution.restart_stall == 0) {
    if (!state.is_null()) ThrowInputError(source, 0, key, "the ga without restarts keeps no state beyond its population");
    return;
  }
  const char* what = "must be the ga's restart state {line_start, restarts, best, best_generation, reached_timer, restart_next}";
  if (!state.is_object() || state.size() != 6) ThrowInputError(source, 0, key, what);
  GaRestartState s;
  try {
    s.line_start = state.at("line_start").get<int>();
    s.restarts = state.at("restarts").get<int>();
    s.best = state.at("best").get<double>();
    s.best_generation = state.at("best_generation").get<int>();
    s.reached_timer = state.at("reached_timer").get<bool>();
    s.restart_next = state.at("restart_next").get<bool>();
  } catch (const nlohmann::json::exception&) {
    ThrowInputError(source, 0, key, what);
  }
  if (s.line_start < 0 || s.restarts < 0 || s.restarts > s.line_start || s.best_generation < s.line_start ||
      !std::isfinite(s.best)) {
    ThrowInputError(source, 0, key, "the ga's restart state is not one a run could reach");
  }
  restart_ = s;
}

}  // namespace pdw
