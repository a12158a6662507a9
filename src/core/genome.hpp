#pragma once
// A genome: one value per gene of the gene table, in the table's units. Genome files are JSON:
//   {"genes": {"m_h": 4.0, ...}, "description": "...", "result": {...}}
// Every Table I gene is required; the optional genes (v_ini, omega_ini, slope) may be left out and
// then take the config's fixed values. Unknown genes and unknown top-level keys are errors.

#include <array>
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/config.hpp"
#include "core/genes.hpp"

namespace pdw {

struct Genome {
  std::array<double, kGeneCount> values{};

  double& operator[](Gene g) { return values[Index(g)]; }
  double operator[](Gene g) const { return values[Index(g)]; }
  bool operator==(const Genome&) const = default;

  /// A 64-bit hash of the exact bit patterns (for reuse of evaluations and determinism checks).
  std::uint64_t Hash() const;
};

/// Reads {"genes": {...}} from parsed JSON; optional genes missing from it come from `config`.
/// `source` names the file in messages. Values must lie within the gene's physical limits, and
/// within the config's range where the config evolves the gene.
Genome GenomeFromJson(const nlohmann::json& j, const Config& config, const std::string& source);

/// Loads a genome file (see GenomeFromJson). Throws InputError.
Genome LoadGenome(const std::string& path, const Config& config);

/// {"name": value, ...} with every gene; values are written to round-trip exactly.
nlohmann::json GenesToJson(const Genome& genome);

/// The config's fixed values for genes it does not evolve, kept, others from `genome`.
Genome ApplyFixedGenes(Genome genome, const Config& config);

}  // namespace pdw
