// Robustness estimators on the rimless wheel, whose basin is known exactly: from any omega+ above the
// vault rate the wheel returns to its steady roll (the map is increasing with slope eta^2 < 1), and
// below it the wheel rocks back.

#include "analysis/robustness.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "analysis/fixed_point.hpp"
#include "known_maps.hpp"

namespace pdw {
namespace {

struct Wheel {
  known::RimlessWheel w;
  StrideMap map = w.Map();
  std::vector<Eigen::VectorXd> orbit{Eigen::Vector2d(w.FixedRate(), w.FixedRate() / w.Eta())};
  double margin = w.FixedRate() - w.VaultRate();  // the basin's edge below the fixed point
};

TEST(Robustness, ReturnsToOrbitJudgesTheBasinEdge) {
  const Wheel k;
  const ReturnCriterion c;
  EXPECT_TRUE(ReturnsToOrbit(k.map, k.orbit, k.orbit[0] + Eigen::Vector2d(5, 0), c));
  EXPECT_TRUE(ReturnsToOrbit(k.map, k.orbit, k.orbit[0] - Eigen::Vector2d(0.99 * k.margin, 0), c));
  EXPECT_FALSE(ReturnsToOrbit(k.map, k.orbit, k.orbit[0] - Eigen::Vector2d(1.01 * k.margin, 0), c));
  ReturnCriterion hurried = c;
  hurried.max_returns = 2;  // a contraction of 0.53 per return cannot close 5 rad/s in two
  EXPECT_FALSE(ReturnsToOrbit(k.map, k.orbit, k.orbit[0] + Eigen::Vector2d(5, 0), hurried));
}

TEST(Robustness, ReturningToAnyPhaseOfTheOrbitCounts) {
  // The logistic 2-cycle at r = 3.2: one return from near x+ lands near x-, the orbit's other phase.
  const double r = 3.2;
  const std::vector<Eigen::VectorXd> orbit{Eigen::VectorXd::Constant(1, known::LogisticTwoCycle(r, +1)),
                                           Eigen::VectorXd::Constant(1, known::LogisticTwoCycle(r, -1))};
  ReturnCriterion one;
  one.max_returns = 1;
  one.tolerance = 1e-3;
  EXPECT_TRUE(ReturnsToOrbit(known::LogisticMap(r), orbit, orbit[0] + Eigen::VectorXd::Constant(1, 1e-4), one));
  // Far off, one return is not enough.
  EXPECT_FALSE(ReturnsToOrbit(known::LogisticMap(r), orbit, Eigen::VectorXd::Constant(1, 0.3), one));
}

TEST(Robustness, BisectionFindsTheVaultRate) {
  const Wheel k;
  const BisectionResult down =
      LargestReturningPerturbation(k.map, k.orbit, Eigen::Vector2d(-1, 0), 1.0, 1e-6, ReturnCriterion{});
  EXPECT_FALSE(down.saturated);
  EXPECT_LE(down.largest, k.margin);
  EXPECT_GE(down.smallest_failing, k.margin);
  EXPECT_LE(down.smallest_failing - down.largest, 1e-6);
  EXPECT_EQ(down.trials, 1 + 20);  // max_size, then ceil(log2(1 / 1e-6)) halvings
  // Faster is always fine: the basin is unbounded above.
  const BisectionResult up =
      LargestReturningPerturbation(k.map, k.orbit, Eigen::Vector2d(3, 0), 10.0, 1e-6, ReturnCriterion{});
  EXPECT_TRUE(up.saturated);
  EXPECT_EQ(up.largest, 10.0);
  EXPECT_TRUE(std::isinf(up.smallest_failing));
}

TEST(Robustness, BisectionOfAThresholdPredicate) {
  const BisectionResult r = LargestPassingSize([](double s) { return s < 0.3; }, 1.0, 1e-9);
  EXPECT_NEAR(r.largest, 0.3, 1e-9);
  EXPECT_GE(r.smallest_failing, 0.3);
  const BisectionResult none = LargestPassingSize([](double) { return false; }, 1.0, 1e-3);
  EXPECT_EQ(none.largest, 0);
  auto message = [](double max_size, double resolution) {
    try {
      LargestPassingSize([](double) { return true; }, max_size, resolution);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(0, 1e-3).find("max_size = 0.0"), std::string::npos) << message(0, 1e-3);
  EXPECT_NE(message(1, 0).find("resolution = 0.0"), std::string::npos) << message(1, 0);
}

TEST(Robustness, BasinFractionMatchesTheArcOfTheCircle) {
  // Perturbations of size s = 2 margin, uniform in direction on the (omega+, omega-) circle, fail
  // when omega+ falls by more than the margin: cos(phi) < -1/2, an arc of 1/3 of the circle.
  const Wheel k;
  const int n = 20000;
  const FractionEstimate f = BasinEstimate(k.map, k.orbit, 2 * k.margin, n, 42, ReturnCriterion{});
  const double expected = 1 - std::acos(0.5) / std::numbers::pi;  // 2/3
  EXPECT_EQ(f.samples, n);
  EXPECT_EQ(static_cast<int>(f.outcomes.size()), n);
  EXPECT_NEAR(f.standard_error, std::sqrt(expected * (1 - expected) / n), 1e-3);
  EXPECT_NEAR(f.fraction, expected, 4 * f.standard_error);  // SE 0.0033
  // Smaller than the margin everything returns.
  EXPECT_EQ(BasinEstimate(k.map, k.orbit, 0.9 * k.margin, 500, 42, ReturnCriterion{}).fraction, 1.0);
}

TEST(Robustness, SameSeedSameOutcomesForAnyNumberOfThreads) {
  const Wheel k;
  const FractionEstimate one = BasinEstimate(k.map, k.orbit, 2 * k.margin, 3000, 7, ReturnCriterion{}, 1);
  const FractionEstimate four = BasinEstimate(k.map, k.orbit, 2 * k.margin, 3000, 7, ReturnCriterion{}, 4);
  EXPECT_EQ(one.outcomes, four.outcomes);
  EXPECT_EQ(one.passed, four.passed);
  const FractionEstimate other = BasinEstimate(k.map, k.orbit, 2 * k.margin, 3000, 8, ReturnCriterion{}, 1);
  EXPECT_NE(one.outcomes, other.outcomes);
}

TEST(Robustness, EachSampleDrawsFromItsOwnStream) {
  // Sample i sees RandomStream(seed, stream, kAnalysis, i) whatever else ran before it.
  std::vector<std::uint64_t> first(8);
  const FractionEstimate f = EstimateFraction(
      [&](RandomStream& rng, int i) {
        first[static_cast<std::size_t>(i)] = rng.NextBits();
        return i % 2 == 0;
      },
      8, 99, 3, 3);
  for (int i = 0; i < 8; ++i) {
    RandomStream expected(99, 3, Purpose::kAnalysis, static_cast<std::uint64_t>(i));
    EXPECT_EQ(first[static_cast<std::size_t>(i)], expected.NextBits()) << i;
  }
  EXPECT_EQ(f.passed, 4);
  EXPECT_DOUBLE_EQ(f.fraction, 0.5);
}

TEST(Robustness, AnExceptionInATrialReachesTheCaller) {
  EXPECT_THROW(EstimateFraction(
                   [](RandomStream&, int i) -> bool {
                     if (i == 5) throw std::runtime_error("trial 5");
                     return true;
                   },
                   10, 1, 1, 2),
               std::runtime_error);
  EXPECT_THROW(EstimateFraction([](RandomStream&, int) { return true; }, 0, 1, 1), std::invalid_argument);
}

TEST(Robustness, RandomUnitVectorsAreUnitAndIsotropic) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero(), squares = Eigen::Vector3d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    RandomStream rng(5, 0, Purpose::kAnalysis, static_cast<std::uint64_t>(i));
    const Eigen::VectorXd u = RandomUnitVector(3, rng);
    ASSERT_NEAR(u.norm(), 1, 1e-15);
    mean += u;
    squares += u.cwiseProduct(u);
  }
  // Each coordinate has mean 0 and variance 1/3 (standard error of the mean sqrt(1/3/n) = 0.004).
  for (int d = 0; d < 3; ++d) {
    EXPECT_NEAR(mean[d] / n, 0, 0.02) << d;
    EXPECT_NEAR(squares[d] / n, 1.0 / 3, 0.02) << d;
  }
}

}  // namespace
}  // namespace pdw
