#include "sim/limit_cycle.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace pdw {
namespace {

SectionState State(double a, double b) { return {1.0 + a, 0.3 + b, 0.4, -0.1, 0.02 * a, b}; }

TEST(LimitCycle, APeriodOneGaitIsPeriodOne) {
  std::vector<SectionState> s;
  for (int k = 0; k < 20; ++k) s.push_back(State(0.3 * std::exp(-0.8 * k), 0.0));  // converging onto it
  const LimitCycle c = AnalyzeLimitCycle(s, 0.01);
  EXPECT_TRUE(c.periodic);
  EXPECT_EQ(c.period, 1);
  EXPECT_LT(c.return_error[0], 0.01);
}

TEST(LimitCycle, APeriodDoubledGaitIsPeriodTwo) {
  std::vector<SectionState> s;
  for (int k = 0; k < 20; ++k) s.push_back(State(k % 2 ? 0.1 : -0.1, k % 2 ? 0.05 : 0.0));  // a limp
  const LimitCycle c = AnalyzeLimitCycle(s, 0.01);
  EXPECT_TRUE(c.periodic);
  EXPECT_EQ(c.period, 2);
  EXPECT_GT(c.return_error[0], 0.1);
  EXPECT_NEAR(c.return_error[1], 0.0, 1e-12);
}

TEST(LimitCycle, APeriodFourGaitIsPeriodFour) {
  std::vector<SectionState> s;
  const double a[4] = {0.0, 0.1, 0.3, 0.1};
  for (int k = 0; k < 24; ++k) s.push_back(State(a[k % 4], a[(k + 1) % 4]));
  EXPECT_EQ(AnalyzeLimitCycle(s, 0.01).period, 4);
}

TEST(LimitCycle, ADriftingGaitIsNotPeriodic) {
  std::vector<SectionState> s;
  for (int k = 0; k < 20; ++k) s.push_back(State(0.05 * k, 0.0));  // falling off, a little each step
  const LimitCycle c = AnalyzeLimitCycle(s, 0.01);
  EXPECT_FALSE(c.periodic);
}

TEST(LimitCycle, TooFewCrossingsSayNothing) {
  const LimitCycle c = AnalyzeLimitCycle({State(0, 0), State(0, 0)}, 0.01);
  EXPECT_EQ(c.period, 0);
  EXPECT_FALSE(c.periodic);
  EXPECT_EQ(c.return_error[0], -1.0);
}

}  // namespace
}  // namespace pdw
