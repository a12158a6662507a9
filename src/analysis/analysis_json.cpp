#include "analysis/analysis_json.hpp"

#include <nlohmann/json.hpp>

namespace pdw {

namespace {
nlohmann::json Vector(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
}  // namespace

nlohmann::json ToJson(const FixedPoint& f) {
  nlohmann::json j = {{"converged", f.converged}, {"period", f.period},         {"state", Vector(f.state)},
                      {"residual", f.residual},   {"iterations", f.iterations}};
  if (!f.converged) j["failure"] = f.failure;
  return j;
}

nlohmann::json ToJson(const Floquet& f) {
  nlohmann::json m = nlohmann::json::array();
  for (const std::complex<double>& z : f.multipliers) m.push_back({z.real(), z.imag()});
  nlohmann::json n = nlohmann::json::array();
  for (const NeutralMultiplier& d : f.neutral)
    n.push_back({{"name", d.name}, {"declared", d.declared}, {"measured", d.measured},
                 {"invariance_error", d.invariance_error}});
  return {{"multipliers", m}, {"max_abs", f.max_abs}, {"stable", f.stable}, {"neutral", n}};
}

nlohmann::json ToJson(const BisectionResult& b) {
  return {{"largest", b.largest}, {"smallest_failing", b.smallest_failing}, {"saturated", b.saturated},
          {"trials", b.trials}};
}

nlohmann::json ToJson(const FractionEstimate& f) {
  return {{"fraction", f.fraction}, {"standard_error", f.standard_error}, {"passed", f.passed},
          {"samples", f.samples}};
}

nlohmann::json ToJson(const Continuation& c) {
  nlohmann::json points = nlohmann::json::array();
  for (const ContinuationPoint& p : c.points)
    points.push_back({{"parameter", p.parameter},
                      {"fixed_point", ToJson(p.fixed_point)},
                      {"floquet", ToJson(p.floquet)},
                      {"attractor_period", p.attractor_period},
                      {"fell", p.fell},
                      {"returns", p.returns},
                      {"attractor_orbit", ToJson(p.attractor_orbit)},
                      {"attractor_floquet", ToJson(p.attractor_floquet)}});
  nlohmann::json bifs = nlohmann::json::array();
  for (const Bifurcation& b : c.bifurcations)
    bifs.push_back({{"kind", b.kind}, {"from", b.from}, {"to", b.to}, {"estimate", b.estimate}});
  return {{"points", points}, {"bifurcations", bifs}};
}

}  // namespace pdw
