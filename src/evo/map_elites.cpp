#include "evo/map_elites.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/algorithm_state.hpp"
#include "evo/operators.hpp"
#include "evo/run_format.hpp"
#include "sim/gait.hpp"

namespace pdw {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxCells = 1'000'000;

std::vector<ArchiveAxis> AxesOf(const MapElitesDef& m) {
  return {{m.descriptor_x, m.x_min, m.x_max, m.x_bins}, {m.descriptor_y, m.y_min, m.y_max, m.y_bins}};
}

json AxisToJson(const ArchiveAxis& a) {
  return {{"descriptor", std::string(DescriptorName(a.descriptor))}, {"min", a.min}, {"max", a.max}, {"bins", a.bins}};
}

}  // namespace

std::string_view DescriptorName(ArchiveDescriptor d) { return ToString(d); }

std::string_view DescriptorUnit(ArchiveDescriptor d) {
  if (d == ArchiveDescriptor::kFroude) return "1";
  const GaitDescriptor* g = FindGaitDescriptor(DescriptorName(d));
  assert(g && "every archive descriptor but froude is a gait descriptor");
  return g ? g->unit : "?";
}

double DescriptorValue(ArchiveDescriptor d, const Evaluation& e) {
  if (d == ArchiveDescriptor::kFroude) return e.froude;
  const GaitDescriptor* g = FindGaitDescriptor(DescriptorName(d));
  assert(g && "every archive descriptor but froude is a gait descriptor");
  return g ? g->get(e.gait) : std::nan("");
}

std::optional<int> ArchiveAxis::CellOf(double value) const {
  if (!std::isfinite(value)) return std::nullopt;
  const double t = std::floor((value - min) / (max - min) * bins);
  // NOTE: compared as doubles before the cast, so that a value far outside the range is clamped
  // rather than overflowing an int.
  if (!(t >= 0.0)) return 0;
  if (t >= bins) return bins - 1;
  return static_cast<int>(t);
}

void ValidateForMapElites(const Config& config) {
  Validate(config);
  const MapElitesDef& m = config.evolution.map_elites;
  const std::string key = "evolution.map_elites.";
  if (!(m.x_min < m.x_max)) {
    ThrowConfigError(config, key + "x_max", "must be above x_min (" + FormatNumber(m.x_min) + ")");
  }
  if (!(m.y_min < m.y_max)) {
    ThrowConfigError(config, key + "y_max", "must be above y_min (" + FormatNumber(m.y_min) + ")");
  }
  if (m.descriptor_x == m.descriptor_y) {
    ThrowConfigError(config, key + "descriptor_y",
                     "is descriptor_x (" + std::string(ToString(m.descriptor_x)) + ") too; the two axes must differ");
  }
  const auto cells = static_cast<std::size_t>(m.x_bins) * static_cast<std::size_t>(m.y_bins);
  if (cells > kMaxCells) {
    ThrowConfigError(config, key + "y_bins",
                     "x_bins x y_bins = " + std::to_string(cells) + " cells; at most " + std::to_string(kMaxCells));
  }
}

MapElites::MapElites(const Config& config) : config_(config), axes_(AxesOf(config.evolution.map_elites)) {
  ValidateForMapElites(config);
}

std::size_t MapElites::CellCount() const {
  std::size_t n = 1;
  for (const ArchiveAxis& a : axes_) n *= static_cast<std::size_t>(a.bins);
  return n;
}

double MapElites::Coverage() const { return static_cast<double>(elites_.size()) / static_cast<double>(CellCount()); }

double MapElites::QdScore() const {
  double sum = 0.0;
  for (const auto& [cell, elite] : elites_) sum += std::max(elite.result.fitness, 0.0);
  return sum;
}

std::optional<std::vector<int>> MapElites::CellOf(const Evaluation& e) const {
  // A numerical failure's descriptors describe no gait (docs/map_elites.md, "Insertion").
  if (IsNumericalFailure(e.death) || !std::isfinite(e.fitness)) return std::nullopt;
  std::vector<int> cell;
  for (const ArchiveAxis& a : axes_) {
    const std::optional<int> i = a.CellOf(DescriptorValue(a.descriptor, e));
    if (!i) return std::nullopt;
    cell.push_back(*i);
  }
  return cell;
}

std::size_t MapElites::FlatIndex(const std::vector<int>& cell) const {
  assert(cell.size() == axes_.size());
  std::size_t flat = 0;
  for (std::size_t k = 0; k < axes_.size(); ++k) {
    assert(cell[k] >= 0 && cell[k] < axes_[k].bins);
    flat = flat * static_cast<std::size_t>(axes_[k].bins) + static_cast<std::size_t>(cell[k]);
  }
  return flat;
}

std::vector<int> MapElites::CellAt(std::size_t flat) const {
  assert(flat < CellCount());
  std::vector<int> cell(axes_.size());
  for (std::size_t k = axes_.size(); k-- > 0;) {
    const auto bins = static_cast<std::size_t>(axes_[k].bins);
    cell[k] = static_cast<int>(flat % bins);
    flat /= bins;
  }
  return cell;
}

Genome IsoLineChild(const Genome& a, const Genome& b, const Config& config, double sigma_iso, double sigma_line,
                    RandomStream& rng) {
  const double line = sigma_line * NormalDeviate(rng);
  Genome child;
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    const GeneBounds& r = config.genes[g];
    if (!r.evolve) {
      child.values[g] = r.fixed;
      continue;
    }
    const double width = r.max - r.min;
    const double iso = sigma_iso * NormalDeviate(rng);
    if (!(width > 0.0)) {
      child.values[g] = r.min;
      continue;
    }
    const double ua = (a.values[g] - r.min) / width;
    const double ub = (b.values[g] - r.min) / width;
    const double u = std::clamp(ua + iso + line * (ub - ua), 0.0, 1.0);
    // NOTE: clamped again in gene units: min + 1 * width may round past max.
    child.values[g] = std::clamp(r.min + u * width, r.min, r.max);
  }
  return child;
}

Population MapElites::Ask(int batch, int generation, std::int64_t& next_id) const {
  assert(batch >= 0 && generation >= 0);
  const MapElitesDef& m = config_.evolution.map_elites;
  const std::uint64_t seed = config_.evolution.seed;
  const auto gen = static_cast<std::uint64_t>(generation);
  std::vector<const Individual*> parents;
  for (const auto& [cell, elite] : elites_) parents.push_back(&elite);
  const bool at_random = generation < m.initial_batches || parents.empty();

  Population pop(static_cast<std::size_t>(batch));
  for (std::size_t i = 0; i < pop.size(); ++i) {
    Individual& ind = pop[i];
    ind.id = next_id++;
    if (at_random) {
      RandomStream rng(seed, gen, Purpose::kInitial, i);
      ind.origin = Origin::kInitial;
      ind.genome = RandomGenome(config_, rng);
      continue;
    }
    RandomStream rng(seed, gen, Purpose::kVariation, i);
    const Individual& a = *parents[rng.Below(parents.size())];
    const Individual& b = *parents[rng.Below(parents.size())];
    ind.origin = Origin::kOffspring;
    ind.parent1 = a.id;
    ind.parent2 = b.id;
    ind.genome = IsoLineChild(a.genome, b.genome, config_, m.sigma_iso, m.sigma_line, rng);
  }
  return pop;
}

void MapElites::Tell(const Population& evaluated) {
  std::vector<std::size_t> order(evaluated.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  // NOTE: in id order, whatever order the batch came back in, so that which of two equally fit
  // bodies of one batch keeps a cell never depends on scheduling.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return evaluated[x].id < evaluated[y].id; });
  for (std::size_t i : order) {
    const Individual& ind = evaluated[i];
    assert(ind.evaluated);
    const std::optional<std::vector<int>> cell = CellOf(ind.result);
    if (!cell) continue;
    const std::size_t flat = FlatIndex(*cell);
    const auto it = elites_.find(flat);
    if (it == elites_.end()) {
      elites_.emplace(flat, ind);
    } else if (ind.result.fitness > it->second.result.fitness) {
      it->second = ind;
    }
  }
}

json MapElites::Save() const {
  json grid = json::array();
  for (const ArchiveAxis& a : axes_) grid.push_back(AxisToJson(a));
  json elites = json::array();
  for (const auto& [flat, elite] : elites_) {
    elites.push_back({{"cell", CellAt(flat)}, {"individual", IndividualToJson(elite)}});
  }
  return {{"grid", grid}, {"elites", elites}};
}

MapElites MapElites::Load(const json& j, const Config& config, const std::string& source, std::int64_t max_id) {
  MapElites archive(config);
  const std::string key = "state.algorithm_state";
  auto fail = [&](const std::string& k, const std::string& what) { ThrowInputError(source, 0, k, what); };
  if (!j.is_object() || j.size() != 2 || !j.contains("grid") || !j.contains("elites")) {
    fail(key, "must be {\"grid\": [...], \"elites\": [...]} for map_elites");
  }
  json grid = json::array();
  for (const ArchiveAxis& a : archive.axes_) grid.push_back(AxisToJson(a));
  if (j.at("grid") != grid) {
    fail(key + ".grid", "is not the run's grid " + grid.dump() + " (evolution.map_elites of its config.yaml)");
  }
  const json& elites = j.at("elites");
  if (!elites.is_array()) fail(key + ".elites", "must be a list");
  if (elites.size() > archive.CellCount()) fail(key + ".elites", "more elites than cells");
  std::set<std::int64_t> ids;
  std::optional<std::size_t> previous;
  for (std::size_t n = 0; n < elites.size(); ++n) {
    const std::string k = key + ".elites[" + std::to_string(n) + "]";
    const json& e = elites[n];
    if (!e.is_object() || e.size() != 2 || !e.contains("cell") || !e.contains("individual")) {
      fail(k, "must be {\"cell\": [...], \"individual\": {...}}");
    }
    const json& c = e.at("cell");
    std::vector<int> cell;
    if (!c.is_array() || c.size() != archive.axes_.size()) {
      fail(k + ".cell", "must be " + std::to_string(archive.axes_.size()) + " whole numbers");
    }
    for (std::size_t a = 0; a < c.size(); ++a) {
      const int bins = archive.axes_[a].bins;
      if (!c[a].is_number_integer() || c[a].get<std::int64_t>() < 0 || c[a].get<std::int64_t>() >= bins) {
        fail(k + ".cell", "index " + std::to_string(a) + " must be a whole number in [0, " + std::to_string(bins) + ")");
      }
      cell.push_back(c[a].get<int>());
    }
    const std::size_t flat = archive.FlatIndex(cell);
    if (previous && flat <= *previous) fail(k + ".cell", "cells must be listed once each, in cell order");
    previous = flat;
    Individual ind = IndividualFromJson(e.at("individual"), config, max_id, source, k + ".individual");
    if (ind.origin == Origin::kSurvivor) fail(k + ".individual.origin", "must be initial or offspring in map_elites");
    if (!ids.insert(ind.id).second) fail(k + ".individual.id", std::to_string(ind.id) + " is the elite of another cell too");
    // What its result says must be what is on file: the fitness under the run's function (bit for
    // bit, since both come from the same Fitness) and the cell its descriptors fall in. NOTE: with
    // fitness.staged_half_step the fitness keeps the smaller reward of two lives, the second not on
    // file: anything from eq. 1 (StagedFitness of no reward) up to the first life's own.
    const double scored = Fitness(ind.result, config.fitness);
    if (config.fitness.staged_half_step
            ? !(ind.result.fitness <= scored && ind.result.fitness >= StagedFitness(ind.result, config.fitness, 0.0))
            : scored != ind.result.fitness) {
      fail(k + ".individual.result.fitness",
           FormatNumber(ind.result.fitness) + " is not what its result scores under fitness.function " +
               std::string(ToString(config.fitness.function)) + " (" +
               FormatNumber(scored) + ")");
    }
    const std::optional<std::vector<int>> own = archive.CellOf(ind.result);
    if (own != cell) {
      fail(k + ".cell", own ? "its descriptors place the individual in cell " + json(*own).dump()
                            : std::string("the individual has no cell (a numerical failure or a non-finite descriptor)"));
    }
    archive.elites_.emplace(flat, std::move(ind));
  }
  return archive;
}

}  // namespace pdw
