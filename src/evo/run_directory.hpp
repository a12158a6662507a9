#pragma once
// A run directory: everything a researcher needs, written every generation (docs/run_directory.md).
//   .pdw-run          pdw's mark: this directory was started by pdw evolve; its lock (flock)
//   config.yaml       the resolved config (every default filled in) and the seed
//   individuals.csv   one row per individual per generation (evo/run_format.hpp)
//   generations.csv   one row per generation (evo/run_format.hpp)
//   champion.json     the best genome so far with its result (a genome file for pdw simulate)
//   checkpoint.json   the state after the last complete generation, written atomically
// Order per generation: append the CSV rows (fsync), then champion.json, then checkpoint.json, which
// records the CSV sizes it belongs to. A resume truncates the CSVs back to those sizes, so rows
// written after the last checkpoint by a killed run are replaced, never repeated.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "evo/evaluator.hpp"
#include "evo/population.hpp"
#include "evo/run_format.hpp"

namespace pdw {

/// The state a run resumes from.
/// A walker kept by evolution.certify_hall, with the generation it was first evaluated in.
struct HallEntry {
  Individual individual;
  int generation = -1;
};

struct RunState {
  int generation = -1;         ///< last complete generation (-1: none yet)
  std::int64_t next_id = 0;
  std::string algorithm = "ga";  ///< the search algorithm whose state this is (evo/algorithm_state.hpp)
  Population population;       ///< the evaluated individuals of `generation` (every algorithm; the GA's whole state)
  /// The algorithm's state beyond `population` (Search::SaveState: CMA-ES's distribution and
  /// restarts); null for the GA.
  nlohmann::json search_state;
  std::optional<Individual> champion;
  int champion_generation = -1;
  /// evolution.certify_hall: the run's walkers closest to a cycle so far (UpdateHall, evo/
  /// evolution.hpp), best first; empty with the option off (and then not in the checkpoint).
  std::vector<HallEntry> hall;
  bool finished = false;
  std::string stop_reason;     ///< why it finished: generations, target_fitness, target_steps, max_evaluations, converged
};

/// The checkpoint's format version; a checkpoint of another version is refused.
inline constexpr int kCheckpointVersion = 2;

/// The run's config.yaml for `config`: the resolved YAML in the form that reads back to itself
/// (ToYaml(ParseConfig(text)) == text). Throws InputError if there is none.
std::string RunConfigText(const Config& config);
/// The identity of a resolved config: FNV-1a of RunConfigText(config), 16 hex digits.
std::string ConfigHash(const Config& config);

/// An exclusive advisory lock (flock) on a run directory's mark file, held for the owner's life and
/// released by the kernel if the process dies. Move-only.
class RunLock {
 public:
  RunLock() = default;
  explicit RunLock(int fd) : fd_(fd) {}
  RunLock(RunLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  RunLock& operator=(RunLock&& o) noexcept;
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;
  ~RunLock();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

class RunDirectory {
 public:
  /// Creates a new run in `dir` (made if missing) and locks it. Refuses (InputError, nothing written)
  /// a directory that holds a run, holds files but no mark of pdw's, is locked by another pdw, or
  /// holds the --config file (config.source). A marked directory without a checkpoint (a run killed
  /// before its first generation) is started afresh.
  static RunDirectory Create(const std::string& dir, const Config& config);
  /// Opens an existing run to resume it and locks it. The checkpoint is evidence, not trust: its
  /// format, version, checksum, binding to the run (config hash, seed), every field against the
  /// config and the CSV files are checked, and anything that does not match is refused with
  /// InputError before a byte is changed.
  static RunDirectory Resume(const std::string& dir, const Config& config, RunState& state);

  /// Records one complete, evaluated generation and checkpoints `state` (already updated by the caller).
  void WriteGeneration(const Population& pop, const GenerationSummary& summary, const RunState& state);

  const std::string& dir() const { return dir_; }

 private:
  explicit RunDirectory(std::string dir) : dir_(std::move(dir)) {}
  std::string Path(const char* name) const { return dir_ + "/" + name; }
  void WriteCheckpoint(const RunState& state);
  std::string dir_;
  std::string config_hash_;
  std::uint64_t seed_ = 0;
  bool keeps_hall_ = false;  // evolution.certify_hall: the checkpoint holds state.hall
  RunLock lock_;
};

/// The individuals.csv header (the column table's names).
std::string IndividualsHeader();
/// The generations.csv header.
std::string GenerationsHeader();

}  // namespace pdw
