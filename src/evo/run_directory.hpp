#pragma once
// A run directory: everything a researcher needs, written every generation (docs/run_directory.md).
//   config.yaml       the resolved config (every default filled in) and the seed
//   individuals.csv   one row per individual per generation
//   generations.csv   one row per generation
//   champion.json     the best genome so far with its result (a genome file for pdw simulate)
//   checkpoint.json   the state after the last complete generation, written atomically
// Order per generation: append the CSV rows (fsync), then champion.json, then checkpoint.json, which
// records the CSV sizes it belongs to. A resume truncates the CSVs back to those sizes, so rows
// written after the last checkpoint by a killed run are replaced, never repeated.

#include <cstdint>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "evo/evaluator.hpp"
#include "evo/population.hpp"

namespace pdw {

/// The state a run resumes from.
struct RunState {
  int generation = -1;         ///< last complete generation (-1: none yet)
  std::int64_t next_id = 0;
  Population population;       ///< evaluated population of `generation`
  std::optional<Individual> champion;
  int champion_generation = -1;
  bool finished = false;
  std::string stop_reason;     ///< why it finished: generations, target_fitness, target_steps
};

struct GenerationSummary {
  int generation = 0;
  EvaluationCounts counts;
  double wall_time = 0;  ///< seconds spent on this generation (the one column that is not reproducible)
};

class RunDirectory {
 public:
  /// Creates a new run in `dir` (made if missing). Refuses (InputError) if it already holds a run.
  static RunDirectory Create(const std::string& dir, const Config& config);
  /// Opens an existing run to resume it. Refuses if the checkpoint is missing or damaged, or if
  /// `config` resolves differently from the run's own; nothing is written before these checks pass.
  static RunDirectory Resume(const std::string& dir, const Config& config, RunState& state);

  /// Records one complete, evaluated generation and checkpoints `state` (already updated by the caller).
  void WriteGeneration(const Population& pop, const GenerationSummary& summary, const RunState& state);

  const std::string& dir() const { return dir_; }

 private:
  explicit RunDirectory(std::string dir) : dir_(std::move(dir)) {}
  std::string Path(const char* name) const { return dir_ + "/" + name; }
  void WriteCheckpoint(const RunState& state);
  std::string dir_;
  std::string config_yaml_;
};

/// The individuals.csv header (gene columns from the gene table).
std::string IndividualsHeader();
/// The generations.csv header.
std::string GenerationsHeader();

}  // namespace pdw
