#include "refine/champion_certification.hpp"

#include <cstdio>

#include "evo/evolution.hpp"
#include "sim/evaluate.hpp"

namespace pdw {

namespace {

WalkerAnalysisOptions CertifyingOptions(int threads) {
  WalkerAnalysisOptions options;
  options.robustness = false;
  options.threads = threads;
  // NOTE: a certificate accepts periods 1 and 2 only (IsCertifiedChampion), so period 4 is not
  // searched: on a body with no orbit it was most of the analysis's strides.
  options.periods = {1, 2};
  return options;
}

/// `config` judged by one life: fitness.staged_half_step off. NOTE: a certificate reads a life's gait
/// and cycle and the stride map's orbit, never the fitness, so the key's second life would be paid
/// for nothing (under certify_quarter_step the screen at 0.25 ms would live again at 0.125 ms).
Config OneLife(Config config) {
  config.fitness.staged_half_step = false;
  return config;
}

/// The certificate's first screen at half config's step: the body's own life there has the class
/// steps of fitness.target_gait and repeats at period 1 or 2. One line to `log` when refused.
bool HalfStepLifeQualifies(const Genome& genome, const Config& config, TargetGait target, std::vector<std::string>* log) {
  const Evaluation life = Evaluate(genome, OneLife(AtHalfTheTimeStep(config)));
  const std::string head = "at half the step: " + std::string(ToString(life.gait.gait)) + ", " +
                           std::to_string(life.gait.class_steps) + " class steps, ";
  if (!HasCertifiableSteps(life.gait, target)) {
    // A skip's 57 class steps are not "too few" for a runner: they are not a run's.
    const bool other_class = (target == TargetGait::kWalk && life.gait.gait != GaitClass::kWalk) ||
                             (target == TargetGait::kRun && life.gait.gait != GaitClass::kRun);
    if (log) {
      log->push_back(head + (other_class ? "not a " + std::string(ToString(target)) + ", not certified"
                                         : "too few to certify, not certified"));
    }
    return false;
  }
  const LimitCycle& lc = life.limit_cycle;
  if (!RepeatsAtPeriodOneOrTwo(lc)) {
    char line[160];
    std::snprintf(line, sizeof line, "its life keeps to no cycle of period 1 or 2 within %g (period %d: %.3g), not certified",
                  config.simulation.limit_cycle_tolerance, lc.period, PeriodError(lc));
    if (log) log->push_back(head + line);
    return false;
  }
  return true;
}

std::string FormatStep(const Config& config) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", config.world.time_step);
  return text;
}

}  // namespace

WalkerAnalysis CertifyingAnalysis(const Genome& genome, const Config& config, int threads) {
  return AnalyzeWalker(genome, OneLife(config), CertifyingOptions(threads));
}

bool IsCertifiedChampion(const WalkerAnalysis& a, TargetGait target) {
  return IsCertified(a) && (a.fixed_point.period == 1 || a.fixed_point.period == 2) &&
         HasCertifiableSteps(a.evaluation.gait, target);
}

std::string CertificationSummary(const WalkerAnalysis& a, TargetGait target) {
  char line[256];
  if (a.fixed_point.converged) {
    std::snprintf(line, sizeof line, "%s, %d class steps, period %d, max |multiplier| %.4g%s",
                  std::string(ToString(a.evaluation.gait.gait)).c_str(), a.evaluation.gait.class_steps,
                  a.fixed_point.period, a.floquet.max_abs, IsCertifiedChampion(a, target) ? ", certified" : ", not certified");
  } else {
    std::snprintf(line, sizeof line, "%s, %d class steps, no orbit found, not certified",
                  std::string(ToString(a.evaluation.gait.gait)).c_str(), a.evaluation.gait.class_steps);
  }
  return line;
}

bool CertifyChampion(const Genome& genome, const Config& config, std::vector<std::string>* log, int threads) {
  const TargetGait target = config.fitness.target_gait;
  // NOTE: with certify_half_step the life at half the step is judged first, before any Newton
  // search: a certificate at both steps needs its class steps (IsCertifiedChampion) and its
  // repeating at a divisor of the orbit's period 1 or 2 (CertifiedAtBothSteps), and a life is a
  // fraction of a second against an analysis's seconds. On the quick job's seed 4 it refused 13 of
  // 18 candidates, 4 of them not certified at 1 ms either (docs/search.md, "The half-step life first").
  if (config.evolution.certify_half_step && !HalfStepLifeQualifies(genome, config, target, log)) return false;
  const WalkerAnalysis a = CertifyingAnalysis(genome, config, threads);
  if (log) log->push_back(CertificationSummary(a, target));
  const bool certified = IsCertifiedChampion(a, target);
  if (!certified || !config.evolution.certify_half_step) return certified;
  WalkerAnalysis half;
  if (!CertifiedAtHalfTheStepToo(genome, config, a, target, log, threads, &half)) return false;
  return !config.evolution.certify_quarter_step || CertifiedAtAQuarterOfTheStepToo(genome, config, half, target, log, threads);
}

bool CertifiedAtAQuarterOfTheStepToo(const Genome& genome, const Config& config, const WalkerAnalysis& half,
                                     TargetGait target, std::vector<std::string>* log, int threads) {
  // The same certificate one halving down: the life at a quarter of the step first, then the
  // orbit at half the step (the one continued from the config's step) continued to a quarter.
  const Config finer = AtHalfTheTimeStep(config);
  const std::string prefix = "one halving down (" + FormatStep(finer) + "): ";
  std::vector<std::string> finer_log;
  const bool quarter = HalfStepLifeQualifies(genome, finer, target, log ? &finer_log : nullptr) &&
                       CertifiedAtHalfTheStepToo(genome, finer, half, target, log ? &finer_log : nullptr, threads);
  if (log) {
    for (const std::string& line : finer_log) log->push_back(prefix + line);
  }
  return quarter;
}

bool CertifiedAtHalfTheStepToo(const Genome& genome, const Config& config, const WalkerAnalysis& a, TargetGait target,
                               std::vector<std::string>* log, int threads, WalkerAnalysis* half_out) {
  const WalkerAnalysis half = AnalyzeAtHalfTheStep(genome, OneLife(config), a, CertifyingOptions(threads));
  if (half_out) *half_out = half;
  const bool both = IsCertifiedChampion(half, target) && CertifiedAtBothSteps(a, half);
  if (log) {
    std::string line = "at half the step: " + CertificationSummary(half, target);
    // NOTE: only a divisor of the orbit's period is searched there; a period-1 orbit standing in
    // for a period-2 one is another orbit.
    if (IsCertifiedChampion(half, target) && !both) {
      if (half.fixed_point.period != a.fixed_point.period) {
        line += " at its period, but the orbit at the search's step has period " + std::to_string(a.fixed_point.period) +
                ": not certified";
      } else {  // the life at half the step is not on this orbit (a life of period 1 or 2 elsewhere)
        line += " there, but its life at half the step does not keep to it (it repeats at period " +
                std::to_string(half.evaluation.limit_cycle.period) + "): not certified";
      }
    }
    log->push_back(line);
  }
  return both;
}

}  // namespace pdw
