#include "reports/figure_data.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>

#include "evo/run_format.hpp"

namespace pdw::reports {

std::vector<GenerationStats> ComputeGenerationStats(const RunData& run) {
  // Group the rows by generation; a map keeps generations in order even if the file does not.
  std::map<int, std::vector<const IndividualRow*>> by_gen;
  for (const IndividualRow& r : run.individuals) by_gen[r.generation].push_back(&r);

  std::vector<GenerationStats> out;
  out.reserve(by_gen.size());
  std::int64_t bodies = 0, evaluations = 0;
  double best = -INFINITY;
  std::vector<double> fitness;
  for (const auto& [gen, rows] : by_gen) {
    assert(!rows.empty());
    GenerationStats s;
    s.generation = gen;
    s.population = static_cast<int>(rows.size());
    bodies += s.population;
    s.bodies_tested = bodies;
    fitness.clear();
    double fit_sum = 0, steps_sum = 0;
    for (const IndividualRow* r : rows) {
      fitness.push_back(r->fitness);
      fit_sum += r->fitness;
      steps_sum += r->steps;
      s.steps_max = std::max(s.steps_max, r->steps);
      evaluations += r->reused ? 0 : 1;
      best = std::max(best, r->fitness);
      ++s.deaths[static_cast<std::size_t>(r->death)];
    }
    const std::size_t n = fitness.size();
    s.fitness_min = *std::min_element(fitness.begin(), fitness.end());
    s.fitness_max = *std::max_element(fitness.begin(), fitness.end());
    s.fitness_mean = fit_sum / static_cast<double>(n);
    s.fitness_median = Median(fitness);  // the run files' own median (evo/run_format.hpp)
    s.steps_mean = steps_sum / static_cast<double>(n);
    s.evaluations = evaluations;
    s.fitness_best = best;
    out.push_back(s);
  }
  return out;
}

double PercentOfMax(double fitness, double run_max) {
  if (!(run_max > 0)) return 0.0;
  return std::clamp(100.0 * fitness / run_max, 0.0, 100.0);
}

FitnessDensity ComputeFitnessDensity(const RunData& run, const std::vector<GenerationStats>& stats, int bins) {
  assert(bins > 0);
  FitnessDensity d;
  d.bins = bins;
  d.run_max = run.individuals.front().fitness;
  for (const IndividualRow& r : run.individuals) d.run_max = std::max(d.run_max, r.fitness);

  std::map<int, std::size_t> row_of;
  for (const GenerationStats& s : stats) {
    row_of[s.generation] = d.generations.size();
    d.generations.push_back(s.generation);
    d.mean_percent.push_back(PercentOfMax(s.fitness_mean, d.run_max));
  }
  d.counts.assign(d.generations.size(), std::vector<int>(static_cast<std::size_t>(bins), 0));
  for (const IndividualRow& r : run.individuals) {
    const double pct = PercentOfMax(r.fitness, d.run_max);
    // The top edge (exactly 100 percent) belongs to the last bin.
    const int bin = std::min(bins - 1, static_cast<int>(std::floor(pct / 100.0 * bins)));
    ++d.counts[row_of.at(r.generation)][static_cast<std::size_t>(bin)];
  }
  return d;
}

GenerationSize BodiesPerGeneration(const RunData& run) {
  std::map<int, int> counts;
  for (const IndividualRow& r : run.individuals) ++counts[r.generation];
  GenerationSize size;
  for (const auto& [generation, n] : counts) {
    size.fewest = size.most == 0 ? n : std::min(size.fewest, n);
    size.most = std::max(size.most, n);
  }
  return size;
}

std::string ToText(const GenerationSize& size) {
  if (size.fewest == size.most) return std::to_string(size.most);
  return std::to_string(size.fewest) + " to " + std::to_string(size.most);
}

RunSummary Summarize(const RunData& run, const std::vector<GenerationStats>& stats) {
  RunSummary s;
  s.name = run.name;
  s.slope_deg = run.SlopeDeg();
  s.feet = run.config.world.feet;
  s.population = run.config.evolution.population;
  s.per_generation = BodiesPerGeneration(run);
  s.generations = static_cast<int>(stats.size());
  s.best_fitness = stats.empty() ? 0.0 : stats.front().fitness_max;
  for (const GenerationStats& g : stats) {
    s.bodies_tested += g.population;
    s.best_steps = std::max(s.best_steps, g.steps_max);
    s.best_fitness = std::max(s.best_fitness, g.fitness_max);
  }
  if (!stats.empty()) s.final_mean_steps = stats.back().steps_mean;
  for (const GenerationRow& g : run.generations) s.wall_time += g.wall_time;
  s.algorithm = std::string(ToString(run.config.evolution.algorithm));
  s.fitness_function = std::string(ToString(run.config.fitness.function));
  return s;
}

std::vector<ClassBest> BestOfEachClass(const std::vector<ArchiveCell>& archive) {
  std::map<int, ClassBest> by_class;
  for (const ArchiveCell& c : archive) {
    ClassBest& b = by_class[static_cast<int>(c.gait)];
    if (b.cells++ == 0 || c.fitness > b.best.fitness) b.best = c;
    b.gait = c.gait;
  }
  std::vector<ClassBest> out;
  for (const auto& [k, b] : by_class) out.push_back(b);
  return out;
}

}  // namespace pdw::reports
