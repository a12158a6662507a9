#include "analysis/continuation.hpp"

#include <cmath>
#include <stdexcept>

namespace pdw {

namespace {

[[noreturn]] void Reject(const char* field, double value, const char* range) {
  throw std::invalid_argument(std::string("ContinuationOptions.") + field + " = " + std::to_string(value) +
                              " is out of range; valid: " + range);
}

// The kind of crossing of the dominant multiplier, judged on the side where it is outside.
std::string CrossingKind(std::complex<double> outside) {
  // NOTE: EigenSolver reports a real eigenvalue with an imaginary part of exactly 0.
  if (outside.imag() != 0) return "neimark_sacker";
  return outside.real() < 0 ? "flip" : "fold";
}

}  // namespace

int DetectPeriod(const std::vector<Eigen::VectorXd>& states, double tolerance, const SectionScale& scale) {
  for (int k : {1, 2, 4}) {
    const std::size_t ks = static_cast<std::size_t>(k);
    if (states.size() < 2 * ks + 1) return 0;
    bool fits = true;
    for (std::size_t i = 0; fits && i + ks < states.size(); ++i)
      fits = ScaledMaxNorm(states[i + ks] - states[i], scale) <= tolerance;
    if (fits) return k;
  }
  return 0;
}

Continuation Continue(const StrideMapFamily& family, const std::vector<double>& parameters,
                      const Eigen::VectorXd& guess, const ContinuationOptions& options) {
  Validate(options.newton, guess.size());
  if (options.transients < 0) Reject("transients", options.transients, ">= 0");
  if (options.returns < 8) Reject("returns", options.returns, ">= 8");
  if (options.stride_variable < 0 || options.stride_variable >= guess.size())
    Reject("stride_variable", options.stride_variable, "[0, size of the section state)");
  if (!(options.period_tolerance > 0)) Reject("period_tolerance", options.period_tolerance, "> 0");

  Continuation c;
  Eigen::VectorXd branch_guess = guess;     // the last converged fixed point
  Eigen::VectorXd attractor_start = guess;  // the last return of the previous attractor
  for (const double p : parameters) {
    const StrideMap map = family(p);
    ContinuationPoint pt;
    pt.parameter = p;
    pt.fixed_point = FindFixedPoint(map, branch_guess, options.newton);
    if (pt.fixed_point.converged) {
      branch_guess = pt.fixed_point.state;
      if (pt.fixed_point.jacobian.size() > 0)
        pt.floquet = FloquetMultipliers(pt.fixed_point.jacobian, options.neutral);
    }

    // The attractor: drop the transients, then record every return (a fall ends the record).
    Eigen::VectorXd x = attractor_start;
    std::vector<Eigen::VectorXd> recorded;
    for (int i = 0; i < options.transients + options.returns; ++i) {
      std::optional<Eigen::VectorXd> next = Iterate(map, x, 1);
      if (!next) {
        pt.fell = true;
        break;
      }
      x = std::move(*next);
      if (i >= options.transients) {
        recorded.push_back(x);
        pt.returns.push_back(x[options.stride_variable]);
      }
    }
    if (!pt.fell) {
      pt.attractor_period = DetectPeriod(recorded, options.period_tolerance, options.newton.scale);
      attractor_start = x;
      const bool branch_is_attractor = pt.fixed_point.converged && pt.fixed_point.period == pt.attractor_period;
      if (options.solve_attractor && pt.attractor_period > 0 && !branch_is_attractor) {
        NewtonOptions o = options.newton;
        o.period = pt.attractor_period;
        pt.attractor_orbit = FindFixedPoint(map, x, o);
        if (pt.attractor_orbit.converged && pt.attractor_orbit.jacobian.size() > 0)
          pt.attractor_floquet = FloquetMultipliers(pt.attractor_orbit.jacobian, options.neutral);
      }
    } else {
      attractor_start = branch_guess;  // start the next attractor from the branch instead
    }
    c.points.push_back(std::move(pt));
  }

  // Changes of stability along the branch: neighbours that both converged, with multipliers, at the
  // same period, on different sides of the unit circle.
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    const ContinuationPoint& a = c.points[i - 1];
    const ContinuationPoint& b = c.points[i];
    if (!a.fixed_point.converged || !b.fixed_point.converged || a.fixed_point.period != b.fixed_point.period ||
        a.floquet.multipliers.empty() || b.floquet.multipliers.empty())
      continue;
    const double ma = a.floquet.max_abs, mb = b.floquet.max_abs;
    if ((ma < 1) == (mb < 1)) continue;
    Bifurcation bif;
    bif.kind = CrossingKind(ma < 1 ? b.floquet.multipliers.front() : a.floquet.multipliers.front());
    bif.from = a.parameter;
    bif.to = b.parameter;
    bif.estimate = a.parameter + (b.parameter - a.parameter) * (1 - ma) / (mb - ma);
    c.bifurcations.push_back(bif);
  }
  return c;
}

}  // namespace pdw
