#include "core/genome.hpp"

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "core/input_file.hpp"
#include "util/fnv1a.hpp"

namespace pdw {

std::uint64_t Genome::Hash() const {
  // FNV-1a over the raw bits, least significant byte first: two genomes hash equal only if every
  // value is bitwise equal.
  std::uint64_t h = kFnv1aOffset;
  for (double v : values) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    char bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((bits >> (8 * i)) & 0xffu);
    h = Fnv1a(std::string_view(bytes, sizeof bytes), h);
  }
  return h;
}

Genome GenomeFromJson(const nlohmann::json& j, const Config& config, const std::string& source) {
  if (!j.is_object()) ThrowInputError(source, 0, "", "a genome file must be a JSON object with a \"genes\" object");
  for (const auto& [key, value] : j.items()) {
    if (key != "genes" && key != "description" && key != "result" && key != "origin") {
      ThrowInputError(source, 0, key, "unknown key; allowed: genes, description, result, origin");
    }
  }
  if (!j.contains("genes") || !j["genes"].is_object()) {
    ThrowInputError(source, 0, "genes", "missing: a genome file needs a \"genes\" object");
  }
  const auto& genes = j["genes"];
  for (const auto& [key, value] : genes.items()) {
    if (!FindGene(key)) {
      ThrowInputError(source, 0, "genes." + key, "unknown gene; allowed: " + std::string(AllGeneNames()));
    }
  }
  Genome g;
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    const GeneInfo& info = kGenes[i];
    const std::string key = "genes." + std::string(info.name);
    if (!genes.contains(info.name)) {
      if (info.table_one) ThrowInputError(source, 0, key, "missing; every Table I gene is required");
      g.values[i] = config.genes[i].fixed;
      continue;
    }
    const auto& v = genes[std::string(info.name)];
    if (!v.is_number()) ThrowInputError(source, 0, key, "must be a number (" + std::string(info.unit) + ")");
    const double x = v.get<double>();
    const GeneBounds& b = config.genes[i];
    if (!std::isfinite(x) || x < b.min || x > b.max) {
      ThrowInputError(source, 0, key, std::to_string(x) + " is out of range " + RangeText(b.min, b.max, std::string(info.unit)));
    }
    g.values[i] = x;
  }
  return g;
}

Genome LoadGenome(const std::string& path, const Config& config) {
  return GenomeFromJson(ParseJsonInput(ReadInputFile(path, "genome"), path), config, path);
}

nlohmann::json GenesToJson(const Genome& genome) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < kGeneCount; ++i) j[std::string(kGenes[i].name)] = genome.values[i];
  return j;
}

Genome ApplyFixedGenes(Genome genome, const Config& config) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (!config.genes[i].evolve) genome.values[i] = config.genes[i].fixed;
  }
  return genome;
}

}  // namespace pdw
