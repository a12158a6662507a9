#pragma once
// The portfolio: CMA-ES (evo/cmaes_search.hpp) for the run's first bodies, then the paper's GA
// (evo/ga_search.hpp) for the rest of the budget. Why two searches one after the other: on the
// quick job they find certified walkers on different seeds, CMA-ES within its first few thousand
// bodies or not at all, the GA later (docs/search.md, "The portfolio: CMA-ES, then the GA").
//
// The hand-over: before generation g is asked, once evolution.portfolio_cmaes_bodies bodies have
// been judged (next_id, which counts every body asked for) or CMA-ES has spent its restarts, the
// GA takes over for good at g. A CMA-ES generation is never cut short, so CMA-ES may judge up to
// lambda - 1 bodies more than the threshold.
//
// Each part is the run its own algorithm would make with the same config and seed: CMA-ES is asked
// with the run's generation numbers, and the GA with its own, counted from the hand-over (its
// random streams, its restart memory and its generation 0 drawn uniformly), so the GA's part is
// the GA's run of that seed. Lineage in individuals.csv is each part's own: samples (the CMA-ES
// run, the sample's index), then the GA's initial, survivor and offspring rows.

#include <optional>

#include "evo/cmaes_search.hpp"
#include "evo/ga_search.hpp"

namespace pdw {

/// The portfolio's rules: the GA's on its population (ValidateForGa) and CMA-ES's on its genes and
/// lambda (ValidateForCmaes). Throws InputError naming the file, line and key.
void ValidateForPortfolio(const Config& config);

class PortfolioSearch final : public Search {
 public:
  /// `config` must outlive the object and have passed ValidateForPortfolio.
  explicit PortfolioSearch(const Config& config) : config_(config), cmaes_(config), ga_(config) {}
  std::string_view name() const override { return "portfolio"; }
  Population Ask(const Population& last, int generation, std::int64_t& next_id) override;
  void Tell(const Population& evaluated, int generation) override;
  /// {"cmaes": CMA-ES's state} before the hand-over; {"ga_start": g, "ga": the GA's state} after
  /// (CMA-ES is not needed again, so its state is dropped).
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) override;

  /// The run generation at which the GA took over; none while CMA-ES searches.
  std::optional<int> ga_start() const { return ga_start_; }

 private:
  const Config& config_;
  CmaesSearch cmaes_;
  GaSearch ga_;
  std::optional<int> ga_start_;
};

}  // namespace pdw
