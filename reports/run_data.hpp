#pragma once
// A finished (or interrupted) evolution run, read back from its run directory and nothing else, so
// that an archived run can be reported again. The files are read through their one description
// (evo/run_format.hpp, docs/run_directory.md), and checked against each other: a missing, corrupt or
// inconsistent file is an InputError naming the file, the line and the column.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "core/genes.hpp"
#include "sim/evaluation.hpp"
#include "sim/gait.hpp"

namespace pdw::reports {

/// The causes of death, in the order of individuals.csv's death_reason vocabulary (the one list,
/// sim/evaluation.hpp).
inline constexpr const auto& kDeathReasons = kDeathReasonNames;

/// One row of individuals.csv: the columns the report needs.
struct IndividualRow {
  int generation = 0;          ///< 0-based
  std::int64_t id = 0;         ///< the individual's id within the run
  int steps = 0;               ///< S, double steps (Fig. 6)
  double distance = 0;         ///< the hip's travel down the slope (unit: m)
  double fitness = 0;          ///< eq. 1 (walking) or eq. 1 x eq. 2 (running)
  int death = 0;               ///< index into kDeathReasons
  bool reused = false;         ///< a survivor whose result was carried over, not re-simulated
};

/// One row of generations.csv (as `pdw evolve` logged it).
struct GenerationRow {
  int generation = 0;
  int evaluated = 0;           ///< bodies simulated in this generation
  int reused = 0;              ///< survivors whose result was carried over
  double fitness_max = 0, fitness_mean = 0, fitness_median = 0, fitness_min = 0;
  int steps_max = 0;
  double steps_mean = 0;
  std::int64_t best_id = 0;
  int distinct_genomes = 0;
  double wall_time = 0;        ///< (unit: s) wall-clock time of this generation
};

/// champion.json: the best body of the run.
struct Champion {
  std::array<double, kGeneCount> genes{};   ///< indexed by Gene, in the table's units
  std::array<bool, kGeneCount> has_gene{};  ///< false when champion.json leaves a gene out
  int steps = 0;
  double distance = 0, lifetime = 0, avg_hip = 0, avg_roll = 0, froude = 0, flight_time = 0, fitness = 0;
  std::string death_reason;
  double energy_initial = 0, energy_final = 0, energy_max_rise = 0;
  std::int64_t id = -1;
  int generation = -1;
};

/// One filled cell of a MAP-Elites archive (archive.csv, read through its column table).
struct ArchiveCell {
  int cell_x = 0, cell_y = 0;      ///< the cell along each axis, in [0, bins)
  double x = 0, y = 0;             ///< the elite's descriptor values (unclamped; an edge cell holds those beyond)
  std::int64_t id = 0;             ///< the elite's id in the run
  double fitness = 0;
  int steps = 0;                   ///< Fig. 6 steps
  GaitClass gait = GaitClass::kFall;
  int class_steps = 0;             ///< strides that belong to its class
};

/// Everything the report reads from one run directory.
struct RunData {
  std::string dir;                        ///< the run directory as given
  std::string name;                       ///< its last path component (a label for the page)
  Config config;                          ///< config.yaml, resolved
  std::vector<IndividualRow> individuals; ///< individuals.csv, in file order
  std::vector<GenerationRow> generations; ///< generations.csv, in file order
  Champion champion;                      ///< champion.json
  /// archive.csv in cell order, for a MAP-Elites run (evolution.algorithm: map_elites) that has
  /// written one; empty otherwise.
  std::vector<ArchiveCell> archive;

  /// The incline of this run (unit: degree): world.slope_deg, or the champion's slope gene when the
  /// slope evolves (a sweep may put the incline in the genome).
  double SlopeDeg() const;
};

/// Reads config.yaml, individuals.csv, generations.csv and champion.json from `dir`, and
/// archive.csv when the run is MAP-Elites'.
/// Throws InputError naming the file (and line, and column) for a missing or corrupt file.
RunData LoadRun(const std::string& dir);

}  // namespace pdw::reports
