#include "evo/ga_search.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "core/input_error.hpp"
#include "evo/evolution.hpp"

namespace pdw {

using nlohmann::json;

void UpdateGaRestart(GaRestartState& s, const Population& evaluated, int generation, int stall, int stall_timer,
                     TargetGait target) {
  double best = -HUGE_VAL;
  bool timer = false, cycle = false;
  for (const Individual& ind : evaluated) {
    best = std::max(best, ind.result.fitness);
    timer = timer || ind.result.death == DeathReason::kTimeout;
    cycle = cycle || RepeatsWithCertifiableSteps(ind.result, target);
  }
  if (generation == s.line_start) {
    s.best = best;
    s.best_generation = generation;
    s.reached_timer = timer;
    s.reached_cycle = cycle;
  } else {
    // NOTE: a relative rise, not any rise: a converged line's best creeps up by mutation noise
    // (eq. 1 is continuous in distance and posture) for ever without taking another step.
    if (best > s.best + kGaRestartMinGain * std::abs(s.best)) s.best_generation = generation;
    s.best = std::max(s.best, best);
    s.reached_timer = s.reached_timer || timer;
    s.reached_cycle = s.reached_cycle || cycle;
  }
  // NOTE: a line with a body alive at the timer has found a walker (or a runner): the fitness then
  // climbs by stability and posture, slowly, and a restart would throw the walker's line away;
  // only stall_timer > 0 restarts it, after a longer stall than a line that falls, and only if no
  // body of it is on a cycle: such a line is what the certificate needs, however slowly it rises.
  const int stalled = generation - s.best_generation;
  s.restart_next = stall > 0 && (s.reached_timer ? stall_timer > 0 && !s.reached_cycle && stalled >= stall_timer
                                                 : stalled >= stall);
}

namespace {

// Island k's slots of a population of P bodies in K islands.
Population Island(const Population& pop, int k, int islands) {
  const std::size_t size = pop.size() / static_cast<std::size_t>(islands);
  const auto first = pop.begin() + static_cast<std::ptrdiff_t>(size * static_cast<std::size_t>(k));
  return Population(first, first + static_cast<std::ptrdiff_t>(size));
}

// NOTE: reached_cycle only with restart_stall_timer (`cycle`), the one rule that reads it, so the
// checkpoint of every other GA run with restarts is as before.
json RestartToJson(const GaRestartState& s, bool cycle) {
  // NOTE: the best fitness as its 17 significant digits in JSON (nlohmann round-trips doubles),
  // so a resumed run decides its restarts on the same bits.
  json j = {{"line_start", s.line_start},       {"restarts", s.restarts},
            {"best", s.best},                   {"best_generation", s.best_generation},
            {"reached_timer", s.reached_timer}, {"restart_next", s.restart_next}};
  if (cycle) j["reached_cycle"] = s.reached_cycle;
  return j;
}

GaRestartState RestartFromJson(const json& state, const std::string& source, const std::string& key, bool cycle) {
  const std::string what = std::string("must be the ga's restart state {line_start, restarts, best, best_generation, "
                                        "reached_timer, restart_next") + (cycle ? ", reached_cycle}" : "}");
  if (!state.is_object() || state.size() != (cycle ? 7u : 6u)) ThrowInputError(source, 0, key, what);
  GaRestartState s;
  try {
    if (cycle) s.reached_cycle = state.at("reached_cycle").get<bool>();
    s.line_start = state.at("line_start").get<int>();
    s.restarts = state.at("restarts").get<int>();
    s.best = state.at("best").get<double>();
    s.best_generation = state.at("best_generation").get<int>();
    s.reached_timer = state.at("reached_timer").get<bool>();
    s.restart_next = state.at("restart_next").get<bool>();
  } catch (const json::exception&) {
    ThrowInputError(source, 0, key, what);
  }
  if (s.line_start < 0 || s.restarts < 0 || s.restarts > s.line_start || s.best_generation < s.line_start ||
      !std::isfinite(s.best)) {
    ThrowInputError(source, 0, key, "the ga's restart state is not one a run could reach");
  }
  return s;
}

}  // namespace

Population GaSearch::Ask(const Population& last, int generation, std::int64_t& next_id) {
  // Island by island, in slot order, so ids stay generation g's [g P, (g + 1) P) in slot order.
  // NOTE: with one island these are exactly the calls the run loop made before the seam existed
  // (FreshPopulation of generation 0 is InitialPopulation, island 0 draws the streams of a run
  // without islands), so a GA run's files are byte for byte those of earlier pdw
  // (tests/evo/search_ga_test.cpp holds a run made before it).
  const int islands = config_.evolution.islands;
  Population next;
  next.reserve(static_cast<std::size_t>(config_.evolution.population));
  for (int k = 0; k < islands; ++k) {
    GaRestartState& line = lines_[static_cast<std::size_t>(k)];
    Population part;
    if (generation == 0) {
      part = FreshPopulation(config_, 0, next_id, k);
    } else if (line.restart_next) {
      line.line_start = generation;
      ++line.restarts;
      line.restart_next = false;
      part = FreshPopulation(config_, generation, next_id, k);
    } else {
      part = NextGeneration(Island(last, k, islands), config_, generation, next_id, k);
    }
    next.insert(next.end(), std::make_move_iterator(part.begin()), std::make_move_iterator(part.end()));
  }
  return next;
}

void GaSearch::Tell(const Population& evaluated, int generation) {
  const int stall = config_.evolution.restart_stall;
  if (stall == 0) return;
  const int islands = config_.evolution.islands;
  for (int k = 0; k < islands; ++k) {
    UpdateGaRestart(lines_[static_cast<std::size_t>(k)], Island(evaluated, k, islands), generation, stall,
                    config_.evolution.restart_stall_timer, config_.fitness.target_gait);
  }
}

nlohmann::json GaSearch::SaveState() const {
  if (config_.evolution.restart_stall == 0) return nullptr;
  const bool cycle = config_.evolution.restart_stall_timer > 0;
  if (config_.evolution.islands == 1) return RestartToJson(lines_.front(), cycle);
  json all = json::array();
  for (const GaRestartState& s : lines_) all.push_back(RestartToJson(s, cycle));
  return all;
}

void GaSearch::LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) {
  if (config_.evolution.restart_stall == 0) {
    if (!state.is_null()) ThrowInputError(source, 0, key, "the ga without restarts keeps no state beyond its population");
    return;
  }
  const auto islands = static_cast<std::size_t>(config_.evolution.islands);
  const bool cycle = config_.evolution.restart_stall_timer > 0;
  if (islands == 1) {
    lines_.front() = RestartFromJson(state, source, key, cycle);
    return;
  }
  if (!state.is_array() || state.size() != islands) {
    ThrowInputError(source, 0, key,
                    "must be a list of " + std::to_string(islands) + " restart states, one per island (evolution.islands)");
  }
  std::vector<GaRestartState> lines;
  for (std::size_t k = 0; k < islands; ++k) {
    lines.push_back(RestartFromJson(state[k], source, key + "[" + std::to_string(k) + "]", cycle));
  }
  lines_ = std::move(lines);
}

}  // namespace pdw
