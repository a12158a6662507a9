#include "evo/algorithm_state.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/cmaes_search.hpp"
#include "evo/ga_search.hpp"
#include "evo/map_elites.hpp"
#include "evo/portfolio_search.hpp"
#include "evo/run_directory.hpp"
#include "evo/run_format.hpp"

namespace pdw {
namespace {

using nlohmann::json;

// The last evaluated generation and, under `key`, what the algorithm keeps beyond it: the layout of
// every algorithm's state.
json PopulationAnd(const RunState& state, const char* key) {
  json pop = json::array();
  for (const Individual& ind : state.population) pop.push_back(IndividualToJson(ind));
  return {{"population", pop}, {key, state.search_state}};
}

// ---- the GA: its whole state is the evaluated population of the last generation ----

json GaSave(const RunState& state) {
  json j = PopulationAnd(state, "ga");
  // NOTE: the restart memory (evolution.restart_stall) only when there is one, so a GA run without
  // restarts writes the checkpoint it always has.
  if (state.search_state.is_null()) j.erase("ga");
  return j;
}

void GaLoad(const json& j, const Config& config, const std::string& source, RunState& state) {
  const std::string key = "state.algorithm_state";
  const bool restarts = config.evolution.restart_stall > 0;
  if (!j.is_object() || !j.contains("population") || !j.at("population").is_array() ||
      j.size() != (restarts ? 2u : 1u) || (restarts && !j.contains("ga"))) {
    ThrowInputError(source, 0, key,
                    restarts ? "must be {\"population\": [...], \"ga\": {...}} for the ga with restarts"
                             : "must be {\"population\": [...]} for the ga");
  }
  const json& pop = j.at("population");
  const auto p = static_cast<std::size_t>(config.evolution.population);
  if (pop.size() != p) {
    ThrowInputError(source, 0, key + ".population",
                    std::to_string(pop.size()) + " individuals; the run's population is " + std::to_string(p));
  }
  state.population.clear();
  // Generation g holds ids [g P, (g + 1) P) in order: survivors are given new ids, as offspring are.
  const std::int64_t first = static_cast<std::int64_t>(state.generation) * static_cast<std::int64_t>(p);
  for (std::size_t i = 0; i < p; ++i) {
    const std::string k = key + ".population[" + std::to_string(i) + "]";
    Individual ind = IndividualFromJson(pop[i], config, state.next_id, source, k);
    if (ind.id != first + static_cast<std::int64_t>(i)) {
      ThrowInputError(source, 0, k + ".id",
                      std::to_string(ind.id) + " is not this generation's id " + std::to_string(first + std::int64_t(i)));
    }
    state.population.push_back(std::move(ind));
  }
  if (restarts) {
    // Read through the algorithm itself, as CMA-ES's state is, before the run is touched.
    GaSearch check(config);
    check.LoadState(j.at("ga"), source, key + ".ga");
    state.search_state = j.at("ga");
  }
}

constexpr AlgorithmCodec kGa{"ga", 1, true, GaSave, GaLoad};

// ---- CMA-ES: the last evaluated generation, and the distribution with its restarts ----

json CmaesSave(const RunState& state) { return PopulationAnd(state, "cmaes"); }

// Reads a generation of run-on ids (ids [next_id - n, next_id), in order, as CMA-ES's and the
// portfolio's generations of changing size hold); with `samples`, every one a CMA-ES sample whose
// parent2 is its index.
void ReadRunOnGeneration(const json& pop, const Config& config, const std::string& source, const std::string& key,
                         bool samples, RunState& state) {
  if (pop.empty() || static_cast<std::int64_t>(pop.size()) > state.next_id || pop.size() > 100000) {
    ThrowInputError(source, 0, key, std::to_string(pop.size()) + " individuals; a generation has 2 to 100000");
  }
  const std::int64_t first = state.next_id - static_cast<std::int64_t>(pop.size());
  state.population.clear();
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const std::string k = key + "[" + std::to_string(i) + "]";
    Individual ind = IndividualFromJson(pop[i], config, state.next_id, source, k);
    if (ind.id != first + static_cast<std::int64_t>(i)) {
      ThrowInputError(source, 0, k + ".id",
                      std::to_string(ind.id) + " is not this generation's id " + std::to_string(first + std::int64_t(i)));
    }
    if (samples && (ind.origin != Origin::kSample || ind.parent2 != static_cast<std::int64_t>(i))) {
      ThrowInputError(source, 0, k + ".origin", "a CMA-ES individual is a sample whose parent2 is its index");
    }
    if (!samples && ind.origin == Origin::kSample) {
      ThrowInputError(source, 0, k + ".origin", "a GA individual is initial, survivor or offspring, not a sample");
    }
    state.population.push_back(std::move(ind));
  }
}

void CmaesLoad(const json& j, const Config& config, const std::string& source, RunState& state) {
  const std::string key = "state.algorithm_state";
  if (!j.is_object() || j.size() != 2 || !j.contains("population") || !j.at("population").is_array() ||
      !j.contains("cmaes")) {
    ThrowInputError(source, 0, key, "must be {\"population\": [...], \"cmaes\": {...}} for cmaes");
  }
  // The last generation's ids are the last ones given: [next_id - lambda, next_id), in order.
  ReadRunOnGeneration(j.at("population"), config, source, key + ".population", true, state);
  // Read through the algorithm itself, so that every check it makes on its state is made here,
  // before the run is touched.
  CmaesSearch check(config);
  check.LoadState(j.at("cmaes"), source, key + ".cmaes");
  state.search_state = j.at("cmaes");
}

constexpr AlgorithmCodec kCmaes{"cmaes", 1, false, CmaesSave, CmaesLoad};

// ---- MAP-Elites: the last evaluated batch, and the archive ----

json MapElitesSave(const RunState& state) { return PopulationAnd(state, "map_elites"); }

void MapElitesLoad(const json& j, const Config& config, const std::string& source, RunState& state) {
  const std::string key = "state.algorithm_state";
  if (!j.is_object() || j.size() != 2 || !j.contains("population") || !j.at("population").is_array() ||
      !j.contains("map_elites")) {
    ThrowInputError(source, 0, key, "must be {\"population\": [...], \"map_elites\": {...}} for map_elites");
  }
  const json& pop = j.at("population");
  const auto p = static_cast<std::size_t>(config.evolution.population);
  if (pop.size() != p) {
    ThrowInputError(source, 0, key + ".population",
                    std::to_string(pop.size()) + " individuals; the run's batch is " + std::to_string(p));
  }
  // Batch g holds ids [g P, (g + 1) P) in order, as the GA's generations do.
  const std::int64_t first = static_cast<std::int64_t>(state.generation) * static_cast<std::int64_t>(p);
  state.population.clear();
  for (std::size_t i = 0; i < p; ++i) {
    const std::string k = key + ".population[" + std::to_string(i) + "]";
    Individual ind = IndividualFromJson(pop[i], config, state.next_id, source, k);
    if (ind.id != first + static_cast<std::int64_t>(i)) {
      ThrowInputError(source, 0, k + ".id",
                      std::to_string(ind.id) + " is not this batch's id " + std::to_string(first + std::int64_t(i)));
    }
    state.population.push_back(std::move(ind));
  }
  // Read through the archive itself, so that every check it makes is made here, before the run is touched.
  MapElites::Load(j.at("map_elites"), config, source, state.next_id);
  state.search_state = j.at("map_elites");
}

constexpr AlgorithmCodec kMapElites{"map_elites", 1, true, MapElitesSave, MapElitesLoad};

// ---- the portfolio: the last evaluated generation, and CMA-ES's state or, after the hand-over, the GA's ----

json PortfolioSave(const RunState& state) { return PopulationAnd(state, "portfolio"); }

void PortfolioLoad(const json& j, const Config& config, const std::string& source, RunState& state) {
  const std::string key = "state.algorithm_state";
  if (!j.is_object() || j.size() != 2 || !j.contains("population") || !j.at("population").is_array() ||
      !j.contains("portfolio")) {
    ThrowInputError(source, 0, key, "must be {\"population\": [...], \"portfolio\": {...}} for the portfolio");
  }
  // Read through the algorithm itself first: its state says which part made the last generation.
  PortfolioSearch check(config);
  check.LoadState(j.at("portfolio"), source, key + ".portfolio");
  const std::optional<int> ga_start = check.ga_start();
  if (ga_start && *ga_start > state.generation) {
    ThrowInputError(source, 0, key + ".portfolio.ga_start",
                    std::to_string(*ga_start) + " is after the checkpoint's generation " + std::to_string(state.generation));
  }
  const json& pop = j.at("population");
  const auto p = static_cast<std::size_t>(config.evolution.population);
  if (ga_start && pop.size() != p) {
    ThrowInputError(source, 0, key + ".population",
                    std::to_string(pop.size()) + " individuals; the GA's population is " + std::to_string(p));
  }
  // Where the hand-over happened must fit the ids: the GA began at id h = next_id - (its generations) P,
  // after at least 2 bodies a CMA-ES generation, and (with restarts, which never end CMA-ES) once
  // CMA-ES's share was reached, by less than one CMA-ES generation. Before it, the last generation
  // was asked before the share was reached.
  const std::int64_t share = config.evolution.portfolio_cmaes_bodies;
  const bool restarts = config.evolution.cmaes_restarts != CmaesRestarts::kNone;
  if (ga_start) {
    const std::int64_t h = state.next_id - static_cast<std::int64_t>(state.generation - *ga_start + 1) * std::int64_t(p);
    if (h < 2 * std::int64_t(*ga_start) || (restarts && (h < share || h >= share + 100000))) {
      ThrowInputError(source, 0, key + ".portfolio.ga_start",
                      std::to_string(*ga_start) + " does not fit next_id " + std::to_string(state.next_id) +
                          ": the GA's generations would begin at id " + std::to_string(h));
    }
  } else if (state.next_id - static_cast<std::int64_t>(pop.size()) >= share) {
    ThrowInputError(source, 0, key + ".portfolio",
                    "CMA-ES's state at next_id " + std::to_string(state.next_id) + ", but its share of " +
                        std::to_string(share) + " bodies was reached before this generation: the GA has it");
  }
  // Both parts give ids in order from where the other left off: the last generation's are the last ones given.
  ReadRunOnGeneration(pop, config, source, key + ".population", !ga_start, state);
  state.search_state = j.at("portfolio");
}

constexpr AlgorithmCodec kPortfolio{"portfolio", 1, false, PortfolioSave, PortfolioLoad};

// The algorithms this pdw can resume. NOTE: a new algorithm adds one line here.
constexpr std::array<const AlgorithmCodec*, 4> kAlgorithms = {&kGa, &kCmaes, &kMapElites, &kPortfolio};

}  // namespace

const AlgorithmCodec* FindAlgorithmCodec(std::string_view name) {
  for (const AlgorithmCodec* c : kAlgorithms) {
    if (c->name == name) return c;
  }
  return nullptr;
}

namespace {

// The result's real-valued metrics. JSON has no NaN or infinity (nlohmann writes null), so a
// checkpoint writes a non-finite metric as its text ("nan", "-inf", ...) and reads it back to the
// value it was: a resumed run then writes the same rows as one never interrupted.
struct MetricField {
  const char* pointer;
  double& (*field)(Evaluation&);
};
constexpr std::array<MetricField, 10> kMetrics = {{
    {"/distance", [](Evaluation& e) -> double& { return e.distance; }},
    {"/lifetime", [](Evaluation& e) -> double& { return e.lifetime; }},
    {"/avg_hip", [](Evaluation& e) -> double& { return e.avg_hip; }},
    {"/avg_roll", [](Evaluation& e) -> double& { return e.avg_roll; }},
    {"/froude", [](Evaluation& e) -> double& { return e.froude; }},
    {"/flight_time", [](Evaluation& e) -> double& { return e.flight_time; }},
    {"/fitness", [](Evaluation& e) -> double& { return e.fitness; }},
    {"/energy/initial", [](Evaluation& e) -> double& { return e.energy.initial; }},
    {"/energy/final", [](Evaluation& e) -> double& { return e.energy.final; }},
    {"/energy/max_rise", [](Evaluation& e) -> double& { return e.energy.max_rise; }},
}};

json ResultToJson(Evaluation e) {
  json j = ToJson(e);
  for (const MetricField& m : kMetrics) {
    const double v = m.field(e);
    if (!std::isfinite(v)) j[json::json_pointer(m.pointer)] = FormatNumber(v);
  }
  return j;
}

Evaluation ResultFromJson(json j) {
  std::array<std::optional<double>, kMetrics.size()> non_finite;
  for (std::size_t i = 0; i < kMetrics.size(); ++i) {
    const json::json_pointer p(kMetrics[i].pointer);
    if (!j.contains(p) || !j[p].is_string()) continue;
    const std::string text = j[p].get<std::string>();
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || std::isfinite(v)) throw json::other_error::create(501, "not a non-finite number", &j);
    non_finite[i] = v;
    j[p] = 0.0;
  }
  Evaluation e = EvaluationFromJson(j);
  for (std::size_t i = 0; i < kMetrics.size(); ++i) {
    if (non_finite[i]) kMetrics[i].field(e) = *non_finite[i];
  }
  return e;
}

}  // namespace

json IndividualToJson(const Individual& ind) {
  json genes = json::array();
  for (double v : ind.genome.values) genes.push_back(v);
  return {{"id", ind.id}, {"origin", std::string(ToString(ind.origin))}, {"parent1", ind.parent1},
          {"parent2", ind.parent2}, {"genes", genes}, {"result", ResultToJson(ind.result)}, {"reused", ind.reused}};
}

Individual IndividualFromJson(const json& j, const Config& config, std::int64_t max_id, const std::string& source,
                              const std::string& key) {
  auto fail = [&](const std::string& field, const std::string& what) -> void {
    ThrowInputError(source, 0, key + (field.empty() ? "" : "." + field), what);
  };
  if (!j.is_object() || j.size() != 7) fail("", "must be an individual as pdw writes it (7 keys)");
  for (const char* k : {"id", "origin", "parent1", "parent2", "genes", "result", "reused"}) {
    if (!j.contains(k)) fail(k, "missing");
  }
  auto whole = [&](const char* field, std::int64_t lo) {
    const json& v = j.at(field);
    if (!v.is_number_integer() || v.get<std::int64_t>() < lo || v.get<std::int64_t>() >= max_id) {
      fail(field, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(max_id) + ")");
    }
    return v.get<std::int64_t>();
  };
  Individual ind;
  ind.id = whole("id", 0);
  ind.parent1 = whole("parent1", -1);
  ind.parent2 = whole("parent2", -1);
  const json& origin = j.at("origin");
  bool known = false;
  for (std::size_t i = 0; i < OriginNames().size(); ++i) {
    if (origin.is_string() && origin.get<std::string>() == OriginNames()[i]) {
      ind.origin = static_cast<Origin>(i);
      known = true;
    }
  }
  if (!known) fail("origin", "must be one of: initial, survivor, offspring, sample");
  const json& genes = j.at("genes");
  if (!genes.is_array() || genes.size() != kGeneCount) fail("genes", "must be " + std::to_string(kGeneCount) + " numbers");
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    const GeneBounds& b = config.genes[g];
    const double x = genes[g].is_number() ? genes[g].get<double>() : std::nan("");
    // A gene that does not evolve holds its fixed value, which a config may put outside the range.
    if (!(x >= b.min && x <= b.max) && !(x == b.fixed)) {
      fail("genes[" + std::to_string(g) + "]", std::string(kGenes[g].name) + " must be a number in the run's range " +
                                                   RangeText(b.min, b.max, std::string(kGenes[g].unit)));
    }
    ind.genome.values[g] = x;
  }
  try {
    ind.result = ResultFromJson(j.at("result"));
  } catch (const json::exception&) {
    fail("result", "is not a result as pdw writes it");
  }
  if (ind.result.steps < 0 || !std::isfinite(ind.result.fitness)) fail("result", "steps below 0 or a non-finite fitness");
  if (!j.at("reused").is_boolean()) fail("reused", "must be true or false");
  ind.reused = j.at("reused").get<bool>();
  ind.evaluated = true;
  return ind;
}

}  // namespace pdw
