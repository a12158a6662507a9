#include "core/genes.hpp"

#include <string>

namespace pdw {

std::optional<Gene> FindGene(std::string_view name) {
  for (std::size_t i = 0; i < kGeneCount; ++i) {
    if (kGenes[i].name == name) return static_cast<Gene>(i);
  }
  return std::nullopt;
}

std::string_view AllGeneNames() {
  static const std::string names = [] {
    std::string s;
    for (const auto& g : kGenes) {
      if (!s.empty()) s += ", ";
      s += g.name;
    }
    return s;
  }();
  return names;
}

}  // namespace pdw
