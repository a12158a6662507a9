#include "walker_analysis/trial_codec.hpp"

namespace pdw::trial_codec {

std::string PushOutcome(const BisectionResult& b) {
  ContextWriter w;
  w.Put(b.largest);
  w.Put(b.smallest_failing);
  w.Put(b.saturated);
  w.Put(b.trials);
  return std::move(w.bytes);
}

BisectionResult ReadPush(const std::string& bytes) {
  ContextReader r{bytes};
  BisectionResult b;
  b.largest = r.Get<double>();
  b.smallest_failing = r.Get<double>();
  b.saturated = r.Get<bool>();
  b.trials = r.Get<int>();
  return b;
}

void PutFixedPoint(ContextWriter& w, const FixedPoint& f) {
  w.Put(f.converged);
  w.Put(f.period);
  w.PutVector(f.state);
  w.Put(f.residual);
  w.Put(f.iterations);
  w.Put(f.map_evaluations);
  w.PutString(f.failure);
  w.PutMatrix(f.jacobian);
  w.PutStates(f.orbit);
}

FixedPoint GetFixedPoint(ContextReader& r) {
  FixedPoint f;
  f.converged = r.Get<bool>();
  f.period = r.Get<int>();
  f.state = r.GetVector();
  f.residual = r.Get<double>();
  f.iterations = r.Get<int>();
  f.map_evaluations = r.Get<int>();
  f.failure = r.GetString();
  f.jacobian = r.GetMatrix();
  f.orbit = r.GetStates();
  return f;
}

void PutFloquet(ContextWriter& w, const Floquet& f) {
  w.PutList(f.multipliers);
  w.Put(f.max_abs);
  w.Put(f.stable);
  w.Put(static_cast<std::uint64_t>(f.neutral.size()));
  for (const NeutralMultiplier& n : f.neutral) {
    w.PutString(n.name);
    w.Put(n.declared);
    w.Put(n.measured);
    w.Put(n.invariance_error);
  }
}

Floquet GetFloquet(ContextReader& r) {
  Floquet f;
  f.multipliers = r.GetList<std::complex<double>>();
  f.max_abs = r.Get<double>();
  f.stable = r.Get<bool>();
  f.neutral.resize(r.Get<std::uint64_t>());
  for (NeutralMultiplier& n : f.neutral) {
    n.name = r.GetString();
    n.declared = r.Get<double>();
    n.measured = r.Get<double>();
    n.invariance_error = r.Get<double>();
  }
  return f;
}

std::string EncodeContinuation(const Continuation& c) {
  ContextWriter w;
  w.Put(static_cast<std::uint64_t>(c.points.size()));
  for (const ContinuationPoint& p : c.points) {
    w.Put(p.parameter);
    PutFixedPoint(w, p.fixed_point);
    PutFloquet(w, p.floquet);
    w.Put(p.attractor_period);
    w.Put(p.fell);
    w.PutList(p.returns);
    PutFixedPoint(w, p.attractor_orbit);
    PutFloquet(w, p.attractor_floquet);
  }
  w.Put(static_cast<std::uint64_t>(c.bifurcations.size()));
  for (const Bifurcation& b : c.bifurcations) {
    w.PutString(b.kind);
    w.Put(b.from);
    w.Put(b.to);
    w.Put(b.estimate);
  }
  return std::move(w.bytes);
}

Continuation DecodeContinuation(const std::string& bytes) {
  ContextReader r{bytes};
  Continuation c;
  c.points.resize(r.Get<std::uint64_t>());
  for (ContinuationPoint& p : c.points) {
    p.parameter = r.Get<double>();
    p.fixed_point = GetFixedPoint(r);
    p.floquet = GetFloquet(r);
    p.attractor_period = r.Get<int>();
    p.fell = r.Get<bool>();
    p.returns = r.GetList<double>();
    p.attractor_orbit = GetFixedPoint(r);
    p.attractor_floquet = GetFloquet(r);
  }
  c.bifurcations.resize(r.Get<std::uint64_t>());
  for (Bifurcation& b : c.bifurcations) {
    b.kind = r.GetString();
    b.from = r.Get<double>();
    b.to = r.Get<double>();
    b.estimate = r.Get<double>();
  }
  if (r.at != bytes.size()) throw std::invalid_argument("a sweep half's outcome is malformed");
  return c;
}

std::string EncodeRobustnessContext(const RobustnessContext& c) {
  const WalkerAnalysisOptions& o = c.options;
  ContextWriter w;
  w.Put(c.genome.values);
  w.PutString(ToYaml(c.config));
  w.Put(o.base);
  w.Put(o.seed);
  w.Put(o.return_tolerance);
  w.Put(o.max_returns);
  w.Put(o.push_phase);
  w.Put(o.push_max);
  w.Put(o.push_resolution);
  w.Put(o.basin_size);
  w.Put(o.basin_samples);
  w.Put(o.build_error);
  w.Put(o.build_samples);
  w.Put(o.build_steps);
  w.Put(o.slope_sigma_deg);
  w.Put(o.slope_samples);
  w.Put(o.slope_strides);
  w.PutStates(c.orbit);
  return std::move(w.bytes);
}

RobustnessContext DecodeRobustnessContext(const std::string& bytes) {
  RobustnessContext c;
  ContextReader r{bytes};
  c.genome.values = r.Get<decltype(c.genome.values)>();
  c.config = ParseConfig(r.GetString(), "the robustness trials' config");
  WalkerAnalysisOptions& o = c.options;
  o.base = r.Get<int>();
  o.seed = r.Get<std::uint64_t>();
  o.return_tolerance = r.Get<double>();
  o.max_returns = r.Get<int>();
  o.push_phase = r.Get<double>();
  o.push_max = r.Get<double>();
  o.push_resolution = r.Get<double>();
  o.basin_size = r.Get<double>();
  o.basin_samples = r.Get<int>();
  o.build_error = r.Get<double>();
  o.build_samples = r.Get<int>();
  o.build_steps = r.Get<int>();
  o.slope_sigma_deg = r.Get<double>();
  o.slope_samples = r.Get<int>();
  o.slope_strides = r.Get<int>();
  c.orbit = r.GetStates();
  if (r.at != bytes.size() || c.orbit.empty()) throw std::invalid_argument("robustness trial context is malformed");
  return c;
}

std::string EncodeSweepContext(const SweepContext& c) {
  const ContinuationOptions& o = c.options;
  ContextWriter w;
  w.Put(c.genome.values);
  w.PutString(ToYaml(c.config));
  w.Put(c.base);
  w.Put(o.newton.tolerance);
  w.Put(o.newton.relative_step);
  w.Put(o.newton.max_iterations);
  w.Put(o.newton.period);
  w.Put(o.transients);
  w.Put(o.returns);
  w.Put(o.stride_variable);
  w.Put(o.period_tolerance);
  w.Put(static_cast<int>(c.gene));
  w.PutList(c.halves[0]);
  w.PutList(c.halves[1]);
  w.PutStates({c.guess});
  return std::move(w.bytes);
}

SweepContext DecodeSweepContext(const std::string& bytes) {
  SweepContext c;
  ContextReader r{bytes};
  c.genome.values = r.Get<decltype(c.genome.values)>();
  c.config = ParseConfig(r.GetString(), "the sweep's config");
  c.base = r.Get<int>();
  ContinuationOptions& o = c.options;
  o.newton.tolerance = r.Get<double>();
  o.newton.relative_step = r.Get<double>();
  o.newton.max_iterations = r.Get<int>();
  o.newton.period = r.Get<int>();
  o.transients = r.Get<int>();
  o.returns = r.Get<int>();
  o.stride_variable = r.Get<int>();
  o.period_tolerance = r.Get<double>();
  const int gene = r.Get<int>();
  if (gene < 0 || gene > static_cast<int>(Gene::kCount)) throw std::invalid_argument("sweep context is malformed");
  c.gene = static_cast<Gene>(gene);
  c.halves[0] = r.GetList<double>();
  c.halves[1] = r.GetList<double>();
  const std::vector<Eigen::VectorXd> guess = r.GetStates();
  if (r.at != bytes.size() || guess.size() != 1) throw std::invalid_argument("sweep context is malformed");
  c.guess = guess[0];
  return c;
}

}  // namespace pdw::trial_codec
