#include "reports/synthetic_run.hpp"

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <vector>

#include "core/config.hpp"
#include "core/genes.hpp"
#include "evo/run_directory.hpp"
#include "reports/run_data.hpp"
#include "util/atomic_file.hpp"

namespace pdw::reports {

void WriteSyntheticRun(const std::string& dir, const SyntheticRunDef& def) {
  assert(def.population >= 4 && def.population % 2 == 0 && def.generations >= 1);
  std::filesystem::create_directories(dir);
  Config config = Config::Defaults();
  config.world.slope_deg = def.slope_deg;
  config.world.feet = def.feet;
  config.genes[Index(Gene::slope)].fixed = def.slope_deg;
  config.evolution.population = def.population;
  config.evolution.generations = def.generations;
  config.evolution.seed = def.seed;
  WriteFileAtomically(dir + "/config.yaml", ToYaml(config));

  std::mt19937_64 rng(def.seed);
  auto uniform = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };  // [0, 1) from raw bits

  std::string individuals;
  individuals.reserve(static_cast<std::size_t>(def.population) * def.generations * 260);
  // The headers pdw evolve writes, from the same functions.
  individuals += IndividualsHeader();
  std::ostringstream generations;
  generations << GenerationsHeader();

  struct Best {
    double fitness = -1;
    std::int64_t id = -1;
    int generation = -1, steps = 0;
    std::vector<double> genes;
  } best;
  std::int64_t next_id = 0;
  char buf[64];
  auto num = [&buf](double x) {
    std::snprintf(buf, sizeof buf, "%.10g", x);
    return std::string(buf);
  };
  std::vector<double> fitness(static_cast<std::size_t>(def.population));
  std::vector<double> genes(kGeneCount);
  for (int gen = 0; gen < def.generations; ++gen) {
    // Progress over the run: later generations walk further, as evolution should make them.
    const double progress = def.generations > 1 ? double(gen) / (def.generations - 1) : 1.0;
    int steps_max = 0, reused = 0;
    double steps_sum = 0, gen_best = -1;
    std::int64_t gen_best_id = -1;
    for (int k = 0; k < def.population; ++k) {
      const std::int64_t id = next_id++;
      const bool is_reused = gen > 0 && k < def.population / 2;
      reused += is_reused;
      const char* origin = gen == 0 ? "initial" : (k < def.population / 2 ? "survivor" : "offspring");
      const std::int64_t p1 = origin[0] == 'o' ? id - def.population : -1;
      const std::int64_t p2 = origin[0] == 'o' ? id - def.population + 1 : -1;
      for (std::size_t g = 0; g < kGeneCount; ++g) {
        const GeneBounds& b = config.genes[g];
        genes[g] = b.evolve ? b.min + uniform() * (b.max - b.min) : b.fixed;
      }
      const double u = uniform();
      const int steps = static_cast<int>(u * u * (1 + 6 * progress));
      const double distance = 0.05 + 0.3 * steps + 0.1 * uniform();
      const double lifetime = 0.5 + 2.0 * steps * uniform();
      const double f = distance * (steps + 0.1) * (1 + 4 * progress) * (0.5 + uniform());
      const std::size_t death = steps > 4 ? 0 : static_cast<std::size_t>(rng() % kDeathReasons.size());
      fitness[static_cast<std::size_t>(k)] = f;
      steps_max = std::max(steps_max, steps);
      steps_sum += steps;
      if (f > gen_best) gen_best = f, gen_best_id = id;
      if (f > best.fitness) best = {f, id, gen, steps, genes};
      individuals += std::to_string(gen) + "," + std::to_string(id) + "," + origin + "," + std::to_string(p1) + "," +
                     std::to_string(p2);
      for (double x : genes) individuals += "," + num(x);
      individuals += "," + std::to_string(steps) + "," + num(distance) + "," + num(lifetime) + ",0.4,0.02,0.1,0," +
                     "12.5,11.9,0.001," + num(f) + "," + std::string(kDeathReasons[death]) + "," +
                     (is_reused ? "1" : "0") + ",0,-1\n";  // no limit-cycle verdict
    }
    std::vector<double> sorted = fitness;
    std::sort(sorted.begin(), sorted.end());
    double sum = 0;
    for (double x : sorted) sum += x;
    const std::size_t n = sorted.size();
    generations << gen << ',' << def.population - reused << ',' << reused << ',' << num(sorted.back()) << ','
                << num(sum / n) << ',' << num(0.5 * (sorted[n / 2 - 1] + sorted[n / 2])) << ',' << num(sorted.front())
                << ',' << steps_max << ',' << num(steps_sum / n) << ',' << gen_best_id << ',' << def.population << ','
                << num(0.25) << '\n';
  }
  WriteFileAtomically(dir + "/individuals.csv", individuals);
  WriteFileAtomically(dir + "/generations.csv", generations.str());

  nlohmann::json champion;
  for (std::size_t g = 0; g < kGeneCount; ++g) champion["genes"][std::string(kGenes[g].name)] = best.genes[g];
  champion["result"] = {{"steps", best.steps}, {"distance", 1.0}, {"lifetime", 5.0}, {"avg_hip", 0.4},
                        {"avg_roll", 0.02}, {"froude", 0.1}, {"flight_time", 0.0}, {"fitness", best.fitness},
                        {"death_reason", "timeout"},
                        {"energy", {{"initial", 12.5}, {"final", 11.9}, {"max_rise", 0.001}}}};
  champion["origin"] = {{"id", best.id}, {"generation", best.generation}};
  WriteFileAtomically(dir + "/champion.json", champion.dump(2) + "\n");
}

}  // namespace pdw::reports
