#include "sim/foot_sensor.hpp"

#include <gtest/gtest.h>

namespace pdw {
namespace {

constexpr double kDt = 0.001;

TEST(TouchDetector, NeedsLoadHeldForTheMinimumTime) {
  TouchDetector t(/*force*/ 5.0, /*min_time*/ 0.02, /*clearance*/ 0.005, /*starts_down*/ false);
  int touchdowns = 0;
  for (int i = 0; i < 19; ++i) touchdowns += t.Update(kDt, 10.0, 0.0);
  EXPECT_EQ(touchdowns, 0);
  EXPECT_TRUE(t.Update(kDt, 10.0, 0.0));  // the 20th millisecond of load
  EXPECT_TRUE(t.down());
}

TEST(TouchDetector, AScuffIsNotATouch) {
  TouchDetector t(5.0, 0.02, 0.005, false);
  int touchdowns = 0;
  for (int k = 0; k < 10; ++k) {
    for (int i = 0; i < 5; ++i) touchdowns += t.Update(kDt, 50.0, 0.0);   // 5 ms of load
    for (int i = 0; i < 5; ++i) touchdowns += t.Update(kDt, 0.0, 0.001);  // skims just above
  }
  EXPECT_EQ(touchdowns, 0);
}

TEST(TouchDetector, ABounceBelowTheClearanceIsOneTouch) {
  TouchDetector t(5.0, 0.02, 0.005, false);
  int touchdowns = 0;
  for (int i = 0; i < 30; ++i) touchdowns += t.Update(kDt, 20.0, 0.0);
  for (int i = 0; i < 30; ++i) touchdowns += t.Update(kDt, 0.0, 0.003);  // bounces 3 mm
  for (int i = 0; i < 30; ++i) touchdowns += t.Update(kDt, 20.0, 0.0);
  EXPECT_EQ(touchdowns, 1);
  for (int i = 0; i < 30; ++i) touchdowns += t.Update(kDt, 0.0, 0.05);   // a real lift
  for (int i = 0; i < 30; ++i) touchdowns += t.Update(kDt, 20.0, 0.0);
  EXPECT_EQ(touchdowns, 2);
}

TEST(TouchDetector, FlailingInTheAirNeverTouches) {
  TouchDetector t(5.0, 0.02, 0.005, false);
  int touchdowns = 0;
  for (int i = 0; i < 1000; ++i) touchdowns += t.Update(kDt, 0.0, 0.01 + 0.1 * (i % 7));
  EXPECT_EQ(touchdowns, 0);
}

TEST(PassDetector, ReportsAFlipOnlyBeyondTheMargin) {
  PassDetector p(0.01);
  EXPECT_FALSE(p.Update(0.1, 0.0));          // left ahead: the initial order, not a pass
  EXPECT_FALSE(p.Update(0.0, 0.005));        // right ahead by less than the margin
  EXPECT_FALSE(p.Update(0.0, -0.005));
  auto flip = p.Update(0.0, 0.02);           // right clearly ahead
  ASSERT_TRUE(flip);
  EXPECT_EQ(*flip, Foot::kRight);
  EXPECT_FALSE(p.Update(0.0, 0.02));
  flip = p.Update(0.05, 0.02);
  ASSERT_TRUE(flip);
  EXPECT_EQ(*flip, Foot::kLeft);
}

}  // namespace
}  // namespace pdw
