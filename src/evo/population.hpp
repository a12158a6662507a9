#pragma once
// The individuals of a run and how one generation becomes the next.

#include <cstdint>
#include <string_view>
#include <vector>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluation.hpp"

namespace pdw {

/// How an individual was made. The GA makes initial, survivor and offspring; CMA-ES makes sample.
enum class Origin { kInitial, kSurvivor, kOffspring, kSample };
std::string_view ToString(Origin o);

struct Individual {
  std::int64_t id = -1;       ///< unique in the run; rows of later generations have larger ids
  Origin origin = Origin::kInitial;
  /// Lineage in the algorithm's terms (docs/run_directory.md). GA: a survivor's own row in the
  /// previous generation (parent2 -1), an offspring's two parents. CMA-ES: parent1 the run
  /// (restart) number, parent2 the sample's index within its generation.
  std::int64_t parent1 = -1;
  std::int64_t parent2 = -1;
  Genome genome;
  Evaluation result;
  bool evaluated = false;
  bool reused = false;        ///< the result was copied from an identical genome, not simulated
};

using Population = std::vector<Individual>;

/// The GA's own rules on a config, beyond core's Validate (which it runs first): P must be a
/// multiple of 4, since P/2 parents are paired to make P/2 offspring, and with evolution.islands = K
/// each island's P/K too. Throws InputError naming the file, line and key. Call it before any work (evo/evolution.cpp and pdw evolve do).
void ValidateForGa(const Config& config);

/// Generation 0: P genomes drawn uniformly within the ranges, ids from `next_id`.
Population InitialPopulation(const Config& config, std::int64_t& next_id);

/// A GA restart at generation `generation` > 0 (evolution.restart_stall): P genomes drawn
/// uniformly within the ranges from streams keyed by that generation, origin initial, no parents.
/// With evolution.islands = K > 1, `island`'s P/K genomes: the draws of population slots
/// [island P/K, (island + 1) P/K), so islands drawn at the same generation differ.
Population FreshPopulation(const Config& config, int generation, std::int64_t& next_id, int island = 0);

/// The paper's step from an evaluated population to the next (unevaluated offspring):
/// SUS picks P/2 parents, a shuffle pairs them, each pair makes two offspring by per-gene crossover
/// and mutation, and the next population is the P/2 survivors followed by the P/2 offspring.
/// `generation` is the number of the generation being made (it seeds its streams). With islands,
/// `parents` is one island and `island` its number, which keys its streams (island 0's are those
/// of a run without islands).
Population NextGeneration(const Population& parents, const Config& config, int generation, std::int64_t& next_id,
                          int island = 0);

}  // namespace pdw
