#include "refine/champion_certification.hpp"

#include <cstdio>

#include "evo/evolution.hpp"

namespace pdw {

WalkerAnalysis CertifyingAnalysis(const Genome& genome, const Config& config, int threads) {
  WalkerAnalysisOptions options;
  options.robustness = false;
  options.threads = threads;
  return AnalyzeWalker(genome, config, options);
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
  const WalkerAnalysis a = CertifyingAnalysis(genome, config, threads);
  if (log) log->push_back(CertificationSummary(a, target));
  const bool certified = IsCertifiedChampion(a, target);
  if (!certified || !config.evolution.certify_half_step) return certified;
  const WalkerAnalysis half = CertifyingAnalysis(genome, AtHalfTheTimeStep(config), threads);
  if (log) log->push_back("at half the step: " + CertificationSummary(half, target));
  return IsCertifiedChampion(half, target);
}

}  // namespace pdw
