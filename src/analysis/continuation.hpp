#pragma once
// Natural-parameter continuation of a periodic orbit over a scalar parameter (for pdw, the slope),
// with the attractor beside it: the data of the classic bifurcation diagram. At each parameter value
// the branch's fixed point is found by Newton from the previous one, its multipliers tell where it
// loses stability and how (flip, fold, Neimark-Sacker); and the map is iterated past its transients
// to record where the returns actually go, so that period doubling and chaos show even where the
// branch is unstable.

#include <string>
#include <vector>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"

namespace pdw {

/// The stride map at parameter value p. Called once per parameter value; the map it returns is then
/// called many times (set a simulation up once per slope, not once per stride).
using StrideMapFamily = std::function<StrideMap(double parameter)>;

struct ContinuationOptions {
  NewtonOptions newton;                 ///< the branch's period is newton.period, kept along the branch
  std::vector<NeutralDirection> neutral;  ///< set apart from the multipliers at every point
  int transients = 200;                 ///< returns iterated and dropped before recording, >= 0
  int returns = 64;                     ///< returns recorded per parameter value, >= 8
  int stride_variable = 0;              ///< index of the section coordinate recorded per return
  /// The attractor has period k (1, 2 or 4, the smallest that fits) when every recorded return
  /// is within this scaled max norm of the return k later. > 0.
  double period_tolerance = 1e-6;
  /// Where the attractor's period (1, 2 or 4) differs from the branch's, also solve for the
  /// attractor's own orbit by Newton from its last return (its multipliers then say how stable the
  /// gait the body actually walks is, e.g. a period-2 gait past a flip). Costs one more search there.
  bool solve_attractor = true;
};

/// One parameter value of the sweep.
struct ContinuationPoint {
  double parameter = 0;
  FixedPoint fixed_point;      ///< the branch's orbit here (Newton from the previous converged one)
  Floquet floquet;             ///< its multipliers; empty unless fixed_point.converged
  /// The attractor's least period, 1, 2 or 4; 0 when none of these fits the recorded returns
  /// (chaos, a quasi-periodic or longer orbit, not yet settled) or the body fell.
  int attractor_period = 0;
  bool fell = false;           ///< the map failed while iterating the attractor
  std::vector<double> returns;  ///< the stride variable of each recorded return, in order (up to a fall)
  /// The attractor's orbit by Newton at period attractor_period, when solve_attractor is set and that
  /// period differs from the branch's (else not searched: converged false, iterations 0).
  FixedPoint attractor_orbit;
  Floquet attractor_floquet;   ///< its multipliers; empty unless attractor_orbit.converged
};

/// A change of stability between two neighbouring parameter values of the branch.
struct Bifurcation {
  /// "flip" (a real multiplier through -1: period doubling), "fold" (through +1: the orbit
  /// meets another and both vanish), "neimark_sacker" (a complex pair through the circle: a torus).
  std::string kind;
  double from = 0, to = 0;     ///< the neighbouring parameter values it lies between
  /// Where the largest |multiplier| crosses 1, linear in the parameter between the two.
  double estimate = 0;
};

struct Continuation {
  std::vector<ContinuationPoint> points;  ///< one per parameter value, in the order given
  std::vector<Bifurcation> bifurcations;  ///< in the order of `points`
};

/// Continues from `guess` (a state near the branch's orbit at parameters[0]) over `parameters`
/// (any order; a monotone grid is what makes "previous" mean "neighbouring"). The attractor at
/// each value is started from the last return of the previous value, or from the branch when the
/// body fell there. Throws std::invalid_argument on options out of range.
Continuation Continue(const StrideMapFamily& family, const std::vector<double>& parameters,
                      const Eigen::VectorXd& guess, const ContinuationOptions& options);

/// The smallest k in {1, 2, 4} such that every state of `states` is within `tolerance` (scaled max
/// norm) of the one k later; 0 if none, or fewer than 2k + 1 states.
int DetectPeriod(const std::vector<Eigen::VectorXd>& states, double tolerance, const SectionScale& scale);

}  // namespace pdw
