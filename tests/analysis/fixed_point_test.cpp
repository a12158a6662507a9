// Newton's method for periodic orbits, on maps whose orbits are known in closed form.

#include "analysis/fixed_point.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "known_maps.hpp"

namespace pdw {
namespace {

Eigen::VectorXd V1(double x) { return Eigen::VectorXd::Constant(1, x); }

TEST(FixedPoint, LinearMapConvergesToItsCenterInOneStep) {
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(3, 3);
  b.diagonal() << 0.5, -0.3, 1.7;  // an unstable direction too: Newton does not care
  Eigen::MatrixXd p(3, 3);
  p << 1, 0.2, 0, 0.3, 1, 0.2, 0, 0.1, 1;
  const Eigen::Vector3d center(0.3, -1.2, 2.0);
  const FixedPoint f = FindFixedPoint(known::LinearMap(known::Similar(b, p), center), Eigen::Vector3d(1, 1, 1), {});
  ASSERT_TRUE(f.converged) << f.failure;
  EXPECT_EQ(f.period, 1);
  EXPECT_EQ(f.failure, "");
  // A linear map is solved by one Newton step; central differences are exact on it but for
  // rounding (observed residual after one step 8e-11, within the default tolerance 1e-10).
  EXPECT_EQ(f.iterations, 1);
  EXPECT_LT((f.state - center).norm(), 1e-9);
  EXPECT_LE(f.residual, 1e-10);
  // A tighter tolerance costs one more step and reaches rounding level (observed 4e-16).
  NewtonOptions tight;
  tight.tolerance = 1e-14;
  const FixedPoint g = FindFixedPoint(known::LinearMap(known::Similar(b, p), center), Eigen::Vector3d(1, 1, 1), tight);
  ASSERT_TRUE(g.converged) << g.failure;
  EXPECT_EQ(g.iterations, 2);
  EXPECT_LT((g.state - center).norm(), 1e-13);
  ASSERT_EQ(f.orbit.size(), 1u);
  EXPECT_EQ(f.orbit[0], f.state);
  ASSERT_EQ(f.jacobian.rows(), 3);
  EXPECT_LT((f.jacobian - known::Similar(b, p)).norm(), 1e-8);
}

TEST(FixedPoint, LogisticFixedPointIsOneMinusOneOverR) {
  for (double r : {1.5, 2.5, 2.9, 3.3}) {
    const FixedPoint f = FindFixedPoint(known::LogisticMap(r), V1(0.5), {});
    ASSERT_TRUE(f.converged) << "r = " << r << ": " << f.failure;
    // |x - x*| <= residual / |1 - multiplier| (observed 4e-11 at r = 3.3).
    EXPECT_NEAR(f.state[0], known::LogisticFixedPoint(r), 1e-10) << "r = " << r;
    EXPECT_LE(f.residual, 1e-10);
    // DF = r (1 - 2 x*) = 2 - r; central differences on a quadratic are exact but for rounding,
    // so the error is the state's, times f'' = -2r (observed 2.5e-10 at r = 3.3).
    EXPECT_NEAR(f.jacobian(0, 0), known::LogisticMultiplier(r), 2e-9) << "r = " << r;
  }
}

TEST(FixedPoint, LogisticTwoCycleMatchesClosedForm) {
  const double r = 3.2;
  NewtonOptions o;
  o.period = 2;
  const FixedPoint f = FindFixedPoint(known::LogisticMap(r), V1(0.78), o);
  ASSERT_TRUE(f.converged) << f.failure;
  EXPECT_EQ(f.period, 2);
  const double hi = known::LogisticTwoCycle(r, +1), lo = known::LogisticTwoCycle(r, -1);
  EXPECT_NEAR(f.state[0], hi, 1e-10);
  ASSERT_EQ(f.orbit.size(), 2u);
  EXPECT_NEAR(f.orbit[1][0], lo, 1e-10);
  // The multiplier of the 2-cycle, 4 + 2r - r^2 = 0.16 at r = 3.2 (observed error 1.4e-9).
  EXPECT_NEAR(f.jacobian(0, 0), known::LogisticTwoCycleMultiplier(r), 1e-8);
}

TEST(FixedPoint, PeriodOneOrbitFoundOnTheTwoFoldMapIsReportedAsPeriodOne) {
  NewtonOptions o;
  o.period = 2;
  const FixedPoint f = FindFixedPoint(known::LogisticMap(2.8), V1(0.6), o);
  ASSERT_TRUE(f.converged);
  EXPECT_EQ(f.period, 1);
  EXPECT_NEAR(f.state[0], known::LogisticFixedPoint(2.8), 1e-10);
  // The Jacobian is that of F, not of F^2 (which would be (2 - r)^2 = 0.64).
  EXPECT_NEAR(f.jacobian(0, 0), known::LogisticMultiplier(2.8), 1e-9);
  EXPECT_EQ(f.orbit.size(), 1u);
}

TEST(FixedPoint, LogisticFourCycleMultiplierIsTheProductOfSlopesAlongTheOrbit) {
  const double r = 3.5;  // period 4 is stable for 1 + sqrt 6 < r < 3.544
  // Start near the attractor: iterate past the transient.
  Eigen::VectorXd x = V1(0.5);
  x = *Iterate(known::LogisticMap(r), x, 1000);
  NewtonOptions o;
  o.period = 4;
  const FixedPoint f = FindFixedPoint(known::LogisticMap(r), x, o);
  ASSERT_TRUE(f.converged) << f.failure;
  EXPECT_EQ(f.period, 4);
  ASSERT_EQ(f.orbit.size(), 4u);
  double chain = 1;
  for (const Eigen::VectorXd& s : f.orbit) chain *= r * (1 - 2 * s[0]);
  EXPECT_NEAR(f.jacobian(0, 0), chain, 1e-9);  // observed 9e-11
  EXPECT_LT(std::abs(chain), 1);
}

TEST(FixedPoint, RimlessWheelRollsAtTheAnalyticRate) {
  const known::RimlessWheel w;
  // The ODE test of the same wheel (tests/sim/rimless_wheel_test.cpp) starts at omega+ = 1.12499.
  EXPECT_NEAR(w.FixedRate(), 1.12499, 1e-5);
  const FixedPoint f = FindFixedPoint(w.Map(), Eigen::Vector2d(2.0, 0), {});
  ASSERT_TRUE(f.converged) << f.failure;
  // The residual tolerance 1e-10 bounds the error by 1e-10 / (1 - eta^2) = 2.2e-10 (observed 1.5e-12
  // and 2e-12: Newton's last step overshoots the tolerance); the multiplier observed to 1e-12.
  EXPECT_NEAR(f.state[0], w.FixedRate(), 3e-10);
  EXPECT_NEAR(f.state[1], w.FixedRate() / w.Eta(), 3e-10);
  EXPECT_NEAR(f.jacobian(0, 0), w.Multiplier(), 1e-10);
  EXPECT_NEAR(f.jacobian(0, 1), 0, 1e-8);  // the map forgets omega-
}

TEST(FixedPoint, DampingRescuesNewtonWhereFullStepsDiverge) {
  // F(x) = x - atan(x - 1): undamped Newton on atan diverges from |x - 1| > 1.39.
  const StrideMap map = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return V1(x[0] - std::atan(x[0] - 1));
  };
  const FixedPoint f = FindFixedPoint(map, V1(7.0), {});
  ASSERT_TRUE(f.converged) << f.failure;
  EXPECT_NEAR(f.state[0], 1.0, 1e-10);
  EXPECT_GT(f.iterations, 2);
}

TEST(FixedPoint, NoFixedPointIsReportedNotConverged) {
  const StrideMap drift = [](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return V1(x[0] + 1 + 0.5 * std::sin(x[0]));
  };
  const FixedPoint f = FindFixedPoint(drift, V1(0.0), {});
  EXPECT_FALSE(f.converged);
  EXPECT_NE(f.failure, "");
  EXPECT_GT(f.residual, 0.4);
  EXPECT_TRUE(f.jacobian.size() == 0 && f.orbit.empty());
}

TEST(FixedPoint, GuessFromWhichTheBodyFallsIsMapFailed) {
  const known::RimlessWheel w;
  const FixedPoint f = FindFixedPoint(w.Map(), Eigen::Vector2d(0.5 * w.VaultRate(), 0), {});
  EXPECT_FALSE(f.converged);
  EXPECT_EQ(f.failure, "map_failed");
  EXPECT_TRUE(std::isinf(f.residual));
  EXPECT_EQ(f.iterations, 0);
}

TEST(FixedPoint, JacobianFallsBackToOneSidedDifferencesBesideAFall) {
  // The logistic map at r = 2.5 "falls" just above its fixed point 0.6: the + side of the central
  // difference fails, the - side must carry the derivative.
  const double r = 2.5, edge = known::LogisticFixedPoint(r) + 1e-7;
  const StrideMap map = [r, edge](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    if (x[0] > edge) return std::nullopt;
    return V1(r * x[0] * (1 - x[0]));
  };
  const Eigen::VectorXd x = V1(known::LogisticFixedPoint(r));
  const std::optional<Eigen::MatrixXd> j = FiniteDifferenceJacobian(map, x, *map(x), 1, {});
  ASSERT_TRUE(j.has_value());
  // One-sided: error of order r h = 2.5 * 3.6e-6 (observed 1.5e-5).
  EXPECT_NEAR((*j)(0, 0), known::LogisticMultiplier(r), 1e-4);
  const StrideMap never = [](const Eigen::VectorXd&) -> std::optional<Eigen::VectorXd> { return std::nullopt; };
  EXPECT_FALSE(FiniteDifferenceJacobian(never, x, x, 1, {}).has_value());
}

TEST(FixedPoint, ScaleMakesTheResidualRelative) {
  NewtonOptions o;
  o.scale = Eigen::VectorXd::Constant(1, 1e-3);
  o.max_iterations = 1;
  const FixedPoint f = FindFixedPoint(known::LogisticMap(2.5), V1(0.5), o);
  NewtonOptions unscaled = o;
  unscaled.scale.resize(0);
  const FixedPoint g = FindFixedPoint(known::LogisticMap(2.5), V1(0.5), unscaled);
  EXPECT_NEAR(f.residual, 1e3 * g.residual, 1e-9 * f.residual);
}

TEST(FixedPoint, RejectsOptionsOutOfRange) {
  const StrideMap map = known::LogisticMap(2.5);
  auto message = [&](NewtonOptions o) {
    try {
      FindFixedPoint(map, V1(0.5), o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  NewtonOptions o;
  o.period = 0;
  EXPECT_NE(message(o).find("NewtonOptions.period = 0"), std::string::npos) << message(o);
  o = {};
  o.tolerance = 0;
  EXPECT_NE(message(o).find("NewtonOptions.tolerance"), std::string::npos);
  o = {};
  o.relative_step = 1;
  EXPECT_NE(message(o).find("relative_step = 1.0"), std::string::npos) << message(o);
  o = {};
  o.scale = Eigen::Vector2d(1, 1);
  EXPECT_NE(message(o).find("scale size"), std::string::npos);
  o = {};
  o.scale = Eigen::VectorXd::Constant(1, -1);
  EXPECT_NE(message(o).find("scale entry"), std::string::npos);
  o = {};
  o.threads = 0;
  EXPECT_NE(message(o).find("NewtonOptions.threads = 0"), std::string::npos) << message(o);
}

// The Hénon map (a = 1.4, b = 0.3), a 2-D map with a closed-form fixed point: x* solves
// a x^2 + (1 - b) x - 1 = 0, y* = b x*; its Jacobian there is [[-2 a x*, 1], [b, 0]].
StrideMap Henon(double a, double b) {
  return [a, b](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::Vector2d(1 - a * x[0] * x[0] + x[1], b * x[0]);
  };
}

// NewtonOptions::threads: the Jacobians' returns on several threads give the same bits as on one.
// Would fail were the returns assembled out of order (a column from another coordinate's probe), a
// probe shared between threads, or the evaluation count changed by the threads.
TEST(FixedPoint, ThreadsChangeNoBitOfTheOrbit) {
  const double a = 1.4, b = 0.3;
  const double xs = (-(1 - b) + std::sqrt((1 - b) * (1 - b) + 4 * a)) / (2 * a);
  NewtonOptions one;
  const FixedPoint f1 = FindFixedPoint(Henon(a, b), Eigen::Vector2d(0.5, 0.2), one);
  ASSERT_TRUE(f1.converged) << f1.failure;
  EXPECT_NEAR(f1.state[0], xs, 1e-9);
  EXPECT_NEAR(f1.state[1], b * xs, 1e-9);
  EXPECT_NEAR(f1.jacobian(0, 0), -2 * a * xs, 1e-8);
  EXPECT_NEAR(f1.jacobian(1, 0), b, 1e-8);
  for (int threads : {2, 3, 8}) {
    NewtonOptions many = one;
    many.threads = threads;
    const FixedPoint f = FindFixedPoint(Henon(a, b), Eigen::Vector2d(0.5, 0.2), many);
    EXPECT_EQ(f.state, f1.state) << threads << " threads";
    EXPECT_EQ(f.jacobian, f1.jacobian) << threads << " threads";
    EXPECT_EQ(f.residual, f1.residual);
    EXPECT_EQ(f.iterations, f1.iterations);
    EXPECT_EQ(f.map_evaluations, f1.map_evaluations);
  }
}

// The returns really go to the threads asked for: the map below blocks each call (up to 2 s) until
// two different threads have called it. Would fail (after 8 s) were NewtonOptions::threads ignored.
TEST(FixedPoint, AJacobiansReturnsRunOnTheThreadsAskedFor) {
  std::mutex m;
  std::condition_variable cv;
  std::set<std::thread::id> callers;
  const StrideMap map = [&](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    std::unique_lock lock(m);
    callers.insert(std::this_thread::get_id());
    cv.notify_all();
    cv.wait_for(lock, std::chrono::seconds(2), [&] { return callers.size() >= 2; });
    return Eigen::VectorXd(0.5 * x);
  };
  NewtonOptions o;
  o.threads = 2;
  const Eigen::Vector2d x(0.1, 0.2);
  const std::optional<Eigen::MatrixXd> j = FiniteDifferenceJacobian(map, x, Eigen::VectorXd(0.5 * x), 1, o);
  ASSERT_TRUE(j.has_value());
  EXPECT_EQ(callers.size(), 2u);
  EXPECT_LT((*j - 0.5 * Eigen::Matrix2d::Identity()).norm(), 1e-9);
}

}  // namespace
}  // namespace pdw
