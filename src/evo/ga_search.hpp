#pragma once
// The paper's genetic algorithm behind the search seam: generation 0 drawn uniformly
// (InitialPopulation), every later one made from the last by SUS, pairing, crossover and mutation
// (NextGeneration, evo/population.hpp). Without restarts its whole state is the last evaluated
// generation, which the run loop keeps and the checkpoint holds, so it remembers nothing itself.
//
// With evolution.restart_stall = N > 0 (docs/search.md, "GA restarts") it also remembers its
// current line (the generation it was last drawn afresh), that line's best fitness and when it last
// rose by 1%: once N generations pass without such a rise, and no body of the line has lived to the
// timer, the next generation is drawn afresh (FreshPopulation); a line that has reached the timer
// only after evolution.restart_stall_timer such generations, if that is set, and never one that
// has a body on a cycle.
//
// With evolution.islands = K > 1 (docs/search.md, "GA islands") the population is K GAs side by
// side, island k in slots [k P/K, (k + 1) P/K), each bred only from itself and, with restarts, each
// its own line with its own memory: a restart draws that island afresh and leaves the others.

#include "evo/search_algorithm.hpp"

namespace pdw {

/// The restart rule's memory, a pure function of the fitnesses told so far.
struct GaRestartState {
  int line_start = 0;         ///< the generation the current line was drawn afresh (0: the first)
  int restarts = 0;           ///< lines drawn after the first
  double best = 0.0;          ///< the line's best fitness so far
  int best_generation = 0;    ///< the generation whose best last rose by 1% over the line's best
  bool reached_timer = false; ///< a body of the line lived to simulation.max_time
  /// A body of the line took a certificate's class steps on a life repeating at period 1 or 2
  /// (RepeatsWithCertifiableSteps, evo/evolution.hpp): what restart_stall_timer spares.
  bool reached_cycle = false;
  bool restart_next = false;  ///< the next Ask draws a fresh line
  bool operator==(const GaRestartState&) const = default;
};

/// The fraction by which a line's best fitness must rise to count as progress (1%).
inline constexpr double kGaRestartMinGain = 0.01;

/// Folds generation `generation`'s evaluated population into the rule's memory and decides whether
/// the next generation restarts: `stall` generations without progress and no body of the line alive
/// at the timer, or `stall_timer` > 0 such generations with one but none on a cycle of `target`'s
/// class steps (0: a line at the timer never restarts).
void UpdateGaRestart(GaRestartState& s, const Population& evaluated, int generation, int stall, int stall_timer = 0,
                     TargetGait target = TargetGait::kAny);

class GaSearch final : public Search {
 public:
  /// `config` must outlive the object and have passed ValidateForGa.
  explicit GaSearch(const Config& config) : config_(config), lines_(static_cast<std::size_t>(config.evolution.islands)) {}
  std::string_view name() const override { return "ga"; }
  Population Ask(const Population& last, int generation, std::int64_t& next_id) override;
  void Tell(const Population& evaluated, int generation) override;
  /// null without restarts (the GA's checkpoint then is exactly the paper GA's); the restart
  /// memory otherwise: one object, or with islands an array of one per island.
  nlohmann::json SaveState() const override;
  void LoadState(const nlohmann::json& state, const std::string& source, const std::string& key) override;

  /// The restart rule's memory of island 0, the whole population's without islands (for tests).
  const GaRestartState& restart_state() const { return lines_.front(); }
  /// Every island's, in island order.
  const std::vector<GaRestartState>& lines() const { return lines_; }

 private:
  const Config& config_;
  std::vector<GaRestartState> lines_;  ///< one per island (evolution.islands)
};

}  // namespace pdw
