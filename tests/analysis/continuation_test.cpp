// Natural-parameter continuation on the logistic map: the branch 1 - 1/r, its flip at r = 3, and
// the attractor's period doubling 1 -> 2 -> 4 and chaos.

#include "analysis/continuation.hpp"

#include <gtest/gtest.h>

#include "known_maps.hpp"

namespace pdw {
namespace {

std::vector<double> Grid(double from, double step, int n) {
  std::vector<double> g;
  for (int i = 0; i < n; ++i) g.push_back(from + step * i);
  return g;
}

ContinuationOptions LogisticOptions() {
  ContinuationOptions o;
  // Near a flip the attractor settles slowly (the 2-cycle's multiplier is 0.92 at r = 3.02), so
  // the transient is long; the map is cheap.
  o.transients = 4000;
  o.returns = 16;
  o.period_tolerance = 1e-7;
  return o;
}

TEST(Continuation, LogisticBranchFlipsAtRThreeAndTheAttractorDoubles) {
  const StrideMapFamily family = [](double r) { return known::LogisticMap(r); };
  const std::vector<double> rs = Grid(2.52, 0.05, 21);  // 2.52 .. 3.52, never exactly 3
  const Continuation c = Continue(family, rs, Eigen::VectorXd::Constant(1, 0.6), LogisticOptions());
  ASSERT_EQ(c.points.size(), rs.size());
  for (const ContinuationPoint& p : c.points) {
    const double r = p.parameter;
    // The branch is continued through its loss of stability: still 1 - 1/r, now unstable.
    ASSERT_TRUE(p.fixed_point.converged) << "r = " << r;
    EXPECT_EQ(p.fixed_point.period, 1);
    EXPECT_NEAR(p.fixed_point.state[0], known::LogisticFixedPoint(r), 1e-10) << "r = " << r;
    ASSERT_EQ(p.floquet.multipliers.size(), 1u);
    EXPECT_NEAR(p.floquet.multipliers[0].real(), known::LogisticMultiplier(r), 1e-8) << "r = " << r;
    EXPECT_EQ(p.floquet.stable, r < 3) << "r = " << r;
    EXPECT_FALSE(p.fell);
    // The attractor: period 1 below 3, 2 up to 1 + sqrt 6 = 3.449, 4 beyond (to 3.544).
    const int expected = r < 3 ? 1 : r < 1 + std::sqrt(6.0) ? 2 : 4;
    EXPECT_EQ(p.attractor_period, expected) << "r = " << r;
    ASSERT_EQ(p.returns.size(), 16u);
    if (expected == 2) {
      const double hi = known::LogisticTwoCycle(r, +1), lo = known::LogisticTwoCycle(r, -1);
      for (double x : p.returns) EXPECT_LT(std::min(std::abs(x - hi), std::abs(x - lo)), 1e-9) << "r = " << r;
    }
    // Past the flip the attractor's own orbit is solved too: the period-2 gait and its multiplier
    // 4 + 2r - r^2, the period-4 one with the product of slopes (finite differences against the
    // product: observed error 1.8e-9).
    if (expected == 1) {
      EXPECT_EQ(p.attractor_orbit.iterations, 0) << "r = " << r;  // the branch is the attractor
      EXPECT_FALSE(p.attractor_orbit.converged);
    } else {
      ASSERT_TRUE(p.attractor_orbit.converged) << "r = " << r;
      EXPECT_EQ(p.attractor_orbit.period, expected);
      ASSERT_EQ(p.attractor_floquet.multipliers.size(), 1u);
      EXPECT_TRUE(p.attractor_floquet.stable) << "r = " << r;
      double chain = 1;
      for (const Eigen::VectorXd& s : p.attractor_orbit.orbit) chain *= r * (1 - 2 * s[0]);
      EXPECT_NEAR(p.attractor_floquet.multipliers[0].real(), chain, 1e-8) << "r = " << r;
      if (expected == 2) {
        EXPECT_NEAR(chain, known::LogisticTwoCycleMultiplier(r), 1e-12) << "r = " << r;  // observed 2e-14
      }
    }
  }
  ASSERT_EQ(c.bifurcations.size(), 1u);
  const Bifurcation& b = c.bifurcations[0];
  EXPECT_EQ(b.kind, "flip");
  EXPECT_NEAR(b.from, 2.97, 1e-12);
  EXPECT_NEAR(b.to, 3.02, 1e-12);
  // |2 - r| is linear on both sides, so the interpolated crossing is r = 3 but for rounding
  // (observed 1.8e-12).
  EXPECT_NEAR(b.estimate, 3.0, 2e-11);
}

TEST(Continuation, ChaosHasNoPeriodAndSpreadReturns) {
  const StrideMapFamily family = [](double r) { return known::LogisticMap(r); };
  const Continuation c = Continue(family, {3.9}, Eigen::VectorXd::Constant(1, 0.6), LogisticOptions());
  ASSERT_EQ(c.points.size(), 1u);
  EXPECT_EQ(c.points[0].attractor_period, 0);
  const auto [lo, hi] = std::minmax_element(c.points[0].returns.begin(), c.points[0].returns.end());
  EXPECT_GT(*hi - *lo, 0.3);
}

TEST(Continuation, RimlessWheelFallsWhereNoRollingGaitExists) {
  // On a shallow slope the wheel's steady roll would be too slow to vault over a spoke: the
  // attractor falls and the branch no longer returns (no fixed point, no false bifurcation).
  const StrideMapFamily family = [](double slope) {
    known::RimlessWheel w;
    w.slope = slope;
    return w.Map();
  };
  const Continuation c = Continue(family, {0.10, 0.08, 0.001}, Eigen::Vector2d(1.1, 1.5), LogisticOptions());
  ASSERT_EQ(c.points.size(), 3u);
  for (int i = 0; i < 2; ++i) {
    known::RimlessWheel w;
    w.slope = c.points[i].parameter;
    ASSERT_GT(w.FixedRate(), w.VaultRate());
    EXPECT_TRUE(c.points[i].fixed_point.converged);
    EXPECT_NEAR(c.points[i].fixed_point.state[0], w.FixedRate(), 1e-10);
    EXPECT_EQ(c.points[i].attractor_period, 1);
    EXPECT_FALSE(c.points[i].fell);
  }
  known::RimlessWheel flat;
  flat.slope = 0.001;
  ASSERT_LT(flat.FixedRate(), flat.VaultRate());  // no rolling gait exists there
  EXPECT_TRUE(c.points[2].fell);
  EXPECT_EQ(c.points[2].attractor_period, 0);
  EXPECT_FALSE(c.points[2].fixed_point.converged);
  EXPECT_TRUE(c.bifurcations.empty());
}

TEST(Continuation, TheAttractorIsFollowedFromTheLastReturnNotFromTheGuess) {
  // The guess 0.9 rad/s rolls on a slope of 0.10 rad but is below the vault rate (0.964) on 0.07,
  // where the wheel still has a gait (1.05): started afresh from the guess, the sweep would fall.
  const StrideMapFamily family = [](double slope) {
    known::RimlessWheel w;
    w.slope = slope;
    return w.Map();
  };
  known::RimlessWheel at;
  at.slope = 0.07;
  ASSERT_LT(0.9, at.VaultRate());
  ASSERT_GT(at.FixedRate(), at.VaultRate());
  const Continuation c = Continue(family, {0.10, 0.07}, Eigen::Vector2d(0.9, 0), LogisticOptions());
  ASSERT_EQ(c.points.size(), 2u);
  EXPECT_FALSE(c.points[1].fell);
  EXPECT_EQ(c.points[1].attractor_period, 1);
  EXPECT_NEAR(c.points[1].returns.back(), at.FixedRate(), 1e-9);
}

TEST(Continuation, DetectPeriodNeedsTwoFullPeriodsAndTheSmallestFit) {
  auto states = [](std::initializer_list<double> xs) {
    std::vector<Eigen::VectorXd> v;
    for (double x : xs) v.push_back(Eigen::VectorXd::Constant(1, x));
    return v;
  };
  EXPECT_EQ(DetectPeriod(states({1, 1, 1}), 1e-9, {}), 1);
  EXPECT_EQ(DetectPeriod(states({1, 2, 1, 2, 1}), 1e-9, {}), 2);
  EXPECT_EQ(DetectPeriod(states({1, 2, 3, 4, 1, 2, 3, 4, 1}), 1e-9, {}), 4);
  EXPECT_EQ(DetectPeriod(states({1, 2, 3, 1, 2, 3, 1, 2, 3}), 1e-9, {}), 0);  // period 3 is not looked for
  EXPECT_EQ(DetectPeriod(states({1, 2, 1, 2}), 1e-9, {}), 0);                  // too short for period 2
  EXPECT_EQ(DetectPeriod(states({1, 1 + 1e-6, 1}), 1e-5, {}), 1);
  EXPECT_EQ(DetectPeriod(states({1, 1, 1.5, 1, 1}), 1e-9, {}), 0);  // every pair counts, not the first
}

TEST(Continuation, RejectsOptionsOutOfRange) {
  const StrideMapFamily family = [](double r) { return known::LogisticMap(r); };
  ContinuationOptions o;
  o.returns = 7;
  try {
    Continue(family, {2.5}, Eigen::VectorXd::Constant(1, 0.5), o);
    ADD_FAILURE() << "returns = 7 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ContinuationOptions.returns = 7"), std::string::npos) << e.what();
  }
  o = {};
  o.stride_variable = 1;
  EXPECT_THROW(Continue(family, {2.5}, Eigen::VectorXd::Constant(1, 0.5), o), std::invalid_argument);
}

}  // namespace
}  // namespace pdw
