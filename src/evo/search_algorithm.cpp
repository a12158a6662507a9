#include "evo/search_algorithm.hpp"

#include "evo/cmaes_search.hpp"
#include "evo/ga_search.hpp"
#include "evo/map_elites_search.hpp"
#include "evo/portfolio_search.hpp"

namespace pdw {

std::unique_ptr<Search> MakeSearch(const Config& config) {
  switch (config.evolution.algorithm) {
    case SearchAlgorithm::kGa: return std::make_unique<GaSearch>(config);
    case SearchAlgorithm::kCmaes: return std::make_unique<CmaesSearch>(config);
    case SearchAlgorithm::kMapElites: return std::make_unique<MapElitesSearch>(config);
    case SearchAlgorithm::kPortfolio: return std::make_unique<PortfolioSearch>(config);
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
  if (config.evolution.stop_certified && config.evolution.certify_top == 0) {
    ThrowConfigError(config, "evolution.stop_certified",
                     "true, but evolution.certify_top is 0 (the certification is certify_top's); "
                     "set certify_top in [1, 1000] or stop_certified to false");
  }
  if (config.evolution.certify_half_step && config.evolution.certify_top == 0) {
    ThrowConfigError(config, "evolution.certify_half_step",
                     "true, but evolution.certify_top is 0 (nothing is certified); "
                     "set certify_top in [1, 1000] or certify_half_step to false");
  }
  if (config.evolution.certify_quarter_step && !config.evolution.certify_half_step) {
    ThrowConfigError(config, "evolution.certify_quarter_step",
                     "true, but evolution.certify_half_step is false (the quarter step is asked after the half); "
                     "set certify_half_step to true or certify_quarter_step to false");
  }
  // NOTE: refused, as restart_stall is not: CMA-ES and MAP-Elites have no population to split, and
  // a user who asked for islands would otherwise get one search and think it was K.
  if (config.evolution.islands > 1 && config.evolution.algorithm != SearchAlgorithm::kGa) {
    ThrowConfigError(config, "evolution.islands",
                     std::to_string(config.evolution.islands) + " islands, but islands split the ga's population and "
                         "evolution.algorithm is " + std::string(ToString(config.evolution.algorithm)) + "; set islands to 1");
  }
}

}  // namespace

void ValidateForSearch(const Config& config) {
  switch (config.evolution.algorithm) {
    case SearchAlgorithm::kGa: ValidateForGa(config); break;
    case SearchAlgorithm::kCmaes: ValidateForCmaes(config); break;
    case SearchAlgorithm::kMapElites: ValidateForMapElites(config); break;
    case SearchAlgorithm::kPortfolio: ValidateForPortfolio(config); break;
    default: Validate(config);  // names the unnamed value
  }
  ValidateRunLoop(config);
}

}  // namespace pdw
