#include "evo/portfolio_search.hpp"

#include "core/input_error.hpp"

namespace pdw {

void ValidateForPortfolio(const Config& config) {
  ValidateForGa(config);
  ValidateForCmaes(config);
}

Population PortfolioSearch::Ask(const Population& last, int generation, std::int64_t& next_id) {
  if (!ga_start_ && (next_id >= config_.evolution.portfolio_cmaes_bodies || cmaes_.Finished())) ga_start_ = generation;
  if (!ga_start_) return cmaes_.Ask(last, generation, next_id);
  // NOTE: the GA's own generation numbers: its generation 0 (a uniform draw, which ignores `last`,
  // CMA-ES's last generation) and its streams are those of the GA's run of this seed.
  return ga_.Ask(last, generation - *ga_start_, next_id);
}

void PortfolioSearch::Tell(const Population& evaluated, int generation) {
  if (!ga_start_) {
    cmaes_.Tell(evaluated, generation);
  } else {
    ga_.Tell(evaluated, generation - *ga_start_);
  }
}

nlohmann::json PortfolioSearch::SaveState() const {
  if (!ga_start_) return {{"cmaes", cmaes_.SaveState()}};
  return {{"ga_start", *ga_start_}, {"ga", ga_.SaveState()}};
}

void PortfolioSearch::LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) {
  if (state.is_object() && state.size() == 1 && state.contains("cmaes")) {
    cmaes_.LoadState(state.at("cmaes"), source, key + ".cmaes");
    ga_start_.reset();
    return;
  }
  if (!state.is_object() || state.size() != 2 || !state.contains("ga_start") || !state.contains("ga") ||
      !state.at("ga_start").is_number_integer() || state.at("ga_start").get<std::int64_t>() < 1 ||
      state.at("ga_start").get<std::int64_t>() >= config_.evolution.generations) {
    ThrowInputError(source, 0, key,
                    "must be {\"cmaes\": {...}} before the GA takes over or {\"ga_start\": G, \"ga\": ...} after, "
                    "G in [1, " + std::to_string(config_.evolution.generations - 1) + "]");
  }
  ga_.LoadState(state.at("ga"), source, key + ".ga");
  ga_start_ = state.at("ga_start").get<int>();
}

}  // namespace pdw
