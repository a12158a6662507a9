#pragma once
// The numbers behind each figure, computed from a RunData alone. Pure functions: no files, no
// plotting, so tests can check them against the run's own files.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "reports/run_data.hpp"

namespace pdw::reports {

/// One generation of a run, computed from individuals.csv.
struct GenerationStats {
  int generation = 0;
  int population = 0;                 ///< rows of individuals.csv in this generation
  std::int64_t bodies_tested = 0;     ///< individuals so far, this generation included (the common axis)
  std::int64_t evaluations = 0;       ///< bodies simulated so far (rows not `reused`), this generation included
  double fitness_best = 0;            ///< the largest fitness of any body so far, this generation included
  double fitness_max = 0, fitness_mean = 0, fitness_median = 0, fitness_min = 0;
  int steps_max = 0;                  ///< Figs. 8 and 9
  double steps_mean = 0;              ///< Figs. 8 and 9
  std::array<int, kDeathReasons.size()> deaths{};  ///< individuals per cause of death
};

/// Per generation, in increasing generation order (generations absent from the file are absent here).
std::vector<GenerationStats> ComputeGenerationStats(const RunData& run);

/// Fig. 7: a histogram of fitness per generation, fitness in percent of the run's maximum.
struct FitnessDensity {
  int bins = 0;                       ///< equal bins over [0, 100] percent
  double run_max = 0;                 ///< the run's largest fitness (100 percent)
  std::vector<int> generations;       ///< the generation of each row of counts
  std::vector<std::vector<int>> counts;  ///< [row][bin]; each row sums to that generation's population
  std::vector<double> mean_percent;   ///< average fitness of each generation in percent of run_max
};

/// NOTE: fitness below zero (a body that went uphill) falls in the lowest bin, as selection counts it
/// as zero; when no body scored above zero, every body is in the lowest bin.
FitnessDensity ComputeFitnessDensity(const RunData& run, const std::vector<GenerationStats>& stats, int bins = 50);

/// The percent of `run_max` that `fitness` is, clamped to [0, 100] (0 when run_max <= 0).
double PercentOfMax(double fitness, double run_max);

/// The best elite of one gait class in a MAP-Elites archive.
struct ClassBest {
  GaitClass gait = GaitClass::kFall;
  int cells = 0;                      ///< cells whose elite has this class
  ArchiveCell best;                   ///< the one of largest fitness (the first in cell order on a tie)
};

/// Per gait class present in the archive, in GaitClass order.
std::vector<ClassBest> BestOfEachClass(const std::vector<ArchiveCell>& archive);

/// One line of the comparison between runs.
/// The fewest and the most bodies in one generation of individuals.csv: P for the GA and MAP-Elites;
/// a CMA-ES generation holds lambda, which its IPOP and BIPOP restarts change.
struct GenerationSize {
  int fewest = 0;
  int most = 0;
};
GenerationSize BodiesPerGeneration(const RunData& run);
/// "256", or "10 to 160" when the generations differ in size.
std::string ToText(const GenerationSize& size);

struct RunSummary {
  std::string name;
  double slope_deg = 0;               ///< RunData::SlopeDeg (unit: degree)
  bool feet = true;                   ///< world.feet
  int population = 0;                 ///< evolution.population of the config
  GenerationSize per_generation;      ///< bodies per generation as run (not the config's P for CMA-ES)
  int generations = 0;                ///< generations present in individuals.csv
  std::int64_t bodies_tested = 0;     ///< rows of individuals.csv
  int best_steps = 0;                 ///< the most steps any body took
  double best_fitness = 0;            ///< the largest fitness of the run
  double final_mean_steps = 0;        ///< steps_mean of the last generation
  double wall_time = 0;               ///< sum of generations.csv wall_time (unit: s)
  std::string algorithm;              ///< evolution.algorithm: ga, cmaes, map_elites or portfolio
  std::string fitness_function;       ///< fitness.function of the config
};

RunSummary Summarize(const RunData& run, const std::vector<GenerationStats>& stats);

}  // namespace pdw::reports
