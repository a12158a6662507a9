#include "evo/search_algorithm.hpp"

#include "evo/cmaes_search.hpp"
#include "evo/ga_search.hpp"
#include "evo/map_elites_search.hpp"

namespace pdw {

std::unique_ptr<Search> MakeSearch(const Config& config) {
  switch (config.evolution.algorithm) {
    case SearchAlgorithm::kGa: return std::make_unique<GaSearch>(config);
    case SearchAlgorithm::kCmaes: return std::make_unique<CmaesSearch>(config);
    case SearchAlgorithm::kMapElites: return std::make_unique<MapElitesSearch>(config);
  }
  return nullptr;  // not reached: Validate refuses an unnamed algorithm
}

namespace {

// The run loop's own options (evo/evolution.cpp), beside every algorithm's.
void ValidateRunLoop(const Config& config) {
  // NOTE: refused rather than ignored: a hall nobody certifies costs a checkpoint key and says
  // nothing, and a user who set it meant the certified champion.
  if (config.evolution.certify_hall > 0 && config.evolution.certify_top == 0) {
    ThrowConfigError(config, "evolution.certify_hall",
                     std::to_string(config.evolution.certify_hall) +
                         " walkers kept for certification, but evolution.certify_top is 0 (nothing is certified); "
                         "set certify_top in [1, 1000] or certify_hall to 0");
  }
}

}  // namespace

void ValidateForSearch(const Config& config) {
  switch (config.evolution.algorithm) {
    case SearchAlgorithm::kGa: ValidateForGa(config); break;
    case SearchAlgorithm::kCmaes: ValidateForCmaes(config); break;
    case SearchAlgorithm::kMapElites: ValidateForMapElites(config); break;
    default: Validate(config);  // names the unnamed value
  }
  ValidateRunLoop(config);
}

}  // namespace pdw
