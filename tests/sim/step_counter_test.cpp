#include "sim/step_counter.hpp"

#include <gtest/gtest.h>

namespace pdw {
namespace {

constexpr Foot L = Foot::kLeft;
constexpr Foot R = Foot::kRight;

TEST(StepCounter, CountsOneStepForTheFourTransitionsInOrder) {
  StepCounter c;
  c.OnTouchdown(L);  // A = left touches
  c.OnPass(R);       // B passes A
  c.OnTouchdown(R);  // B touches
  EXPECT_EQ(c.steps(), 0);
  c.OnPass(L);       // A passes B again
  EXPECT_EQ(c.steps(), 1);
  EXPECT_EQ(c.foot_a(), L);
}

TEST(StepCounter, KeepsCountingAlongAGait) {
  StepCounter c;
  for (int i = 0; i < 5; ++i) {
    c.OnTouchdown(R);
    c.OnPass(L);
    c.OnTouchdown(L);
    c.OnPass(R);
  }
  EXPECT_EQ(c.steps(), 5);
  EXPECT_EQ(c.foot_a(), R);
}

TEST(StepCounter, IgnoresOutOfOrderTouchdowns) {
  StepCounter c;
  c.OnTouchdown(L);
  c.OnTouchdown(R);  // B lands before passing A: a shuffle, not a step
  c.OnTouchdown(L);
  c.OnPass(L);       // A passing before B did: ignored
  EXPECT_EQ(c.state(), StepCounter::State::kWaitBPassesA);
  c.OnPass(R);
  c.OnPass(L);       // B fell back behind A before landing: undoes its pass
  EXPECT_EQ(c.state(), StepCounter::State::kWaitBPassesA);
  c.OnTouchdown(R);  // so this touchdown is out of order
  c.OnPass(L);
  EXPECT_EQ(c.steps(), 0);
}

TEST(StepCounter, SlidingWithoutPassingEarnsNothing) {
  StepCounter c;
  for (int i = 0; i < 100; ++i) {
    c.OnTouchdown(i % 2 ? L : R);
  }
  EXPECT_EQ(c.steps(), 0);
}

TEST(StepCounter, SwingingBackAndForthAfterAStepDoesNotCountAgain) {
  StepCounter c;
  c.OnTouchdown(L);
  c.OnPass(R);
  c.OnTouchdown(R);
  c.OnPass(L);
  ASSERT_EQ(c.steps(), 1);
  for (int i = 0; i < 10; ++i) {  // A flails in the air, passing B back and forth
    c.OnPass(R);
    c.OnPass(L);
  }
  EXPECT_EQ(c.steps(), 1);
  EXPECT_EQ(c.state(), StepCounter::State::kWaitATouch);
}

}  // namespace
}  // namespace pdw
