#pragma once
// The seam between the run loop (evo/evolution.cpp) and a search algorithm: ask for a batch of
// individuals, have them evaluated (EvaluatePopulation: the backend, the workers and the reuse of
// identical genomes belong to the loop, not to the algorithm), tell the results, and save or load
// what the algorithm must remember between generations. docs/search.md describes the contract.
//
// Determinism: Ask must be a pure function of the algorithm's state, `last` and `generation`
// (random numbers only from RandomStream keyed by the run seed and `generation`), and Tell a pure
// function of the state and the results, so a run gives the same files for any number of workers
// and, resumed from SaveState, the same files as a run never interrupted.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "evo/population.hpp"
#include "evo/run_format.hpp"

namespace pdw {

/// A file an algorithm keeps beside the run files (its name in the run directory, its whole text).
struct RunFile {
  std::string name;
  std::string text;
};

/// One search algorithm, asked and told by the run loop from one thread.
class Search {
 public:
  virtual ~Search() = default;

  /// The checkpoint's name of the algorithm ("ga", "cmaes"): the codec of evo/algorithm_state.cpp.
  virtual std::string_view name() const = 0;

  /// The unevaluated individuals of generation `generation` (0, 1, ...): genes, origin and lineage,
  /// ids from `next_id` on in order (next_id is advanced past them). `last` is the evaluated
  /// previous generation (empty for generation 0, and what a resume read from the checkpoint).
  virtual Population Ask(const Population& last, int generation, std::int64_t& next_id) = 0;

  /// The batch of the last Ask, evaluated, in the same order.
  virtual void Tell(const Population& evaluated, int generation) = 0;

  /// True once the algorithm has nothing left to try (CMA-ES without restarts, converged): the run
  /// then stops with stop_reason "converged".
  virtual bool Finished() const { return false; }

  /// Everything it must remember beyond the last evaluated generation (which the checkpoint holds
  /// for every algorithm), as JSON; null when there is nothing (the GA).
  virtual nlohmann::json SaveState() const = 0;

  /// Files of its own that the run directory holds beside the run files, rewritten whole (and
  /// atomically) after every generation's checkpoint, e.g. MAP-Elites' archive.csv. They are views
  /// of the checkpointed state: a resumed run rewrites them after its first generation.
  virtual std::vector<RunFile> Files() const { return {}; }

  /// Its archive's figures after the last Tell, for generations.csv (filled_cells, coverage,
  /// qd_score); none for an algorithm without an archive (the GA, CMA-ES).
  virtual std::optional<ArchiveFigures> Figures() const { return std::nullopt; }

  /// Reads back what SaveState wrote. Throws InputError naming `source` and `key` for anything a
  /// run of this config could not have written.
  virtual void LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) = 0;
};

/// The algorithm `config.evolution.algorithm` names, at its start (generation 0). The config must
/// have passed ValidateForSearch.
std::unique_ptr<Search> MakeSearch(const Config& config);

/// The rules of the config's algorithm on top of core's Validate (which runs first):
/// ValidateForGa, ValidateForCmaes, ValidateForMapElites or ValidateForPortfolio. Throws InputError naming the file, line and key.
void ValidateForSearch(const Config& config);

}  // namespace pdw
