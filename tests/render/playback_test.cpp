// Frames scheduled by simulated time (render/playback.hpp).

#include <gtest/gtest.h>

#include "render/playback.hpp"
#include "render/reference_scene.hpp"

namespace pdw::render {
namespace {

TEST(PosesAt, InterpolatesBetweenRecordedFrames) {
  const Trajectory walk = ReferenceWalk(1.0, 10.0);
  const auto torso = static_cast<std::size_t>(Part::kTorso);
  const Eigen::Vector3d a = walk.frames[2].poses[torso].position, b = walk.frames[3].poses[torso].position;
  const auto mid = PosesAt(walk, 0.25);
  EXPECT_NEAR((mid[torso].position - (a + b) / 2).norm(), 0.0, 1e-12);
}

TEST(PosesAt, ClampsToTheRecordedLife) {
  const Trajectory walk = ReferenceWalk(1.0, 10.0);
  const auto torso = static_cast<std::size_t>(Part::kTorso);
  EXPECT_EQ(PosesAt(walk, -5)[torso].position, walk.frames.front().poses[torso].position);
  EXPECT_EQ(PosesAt(walk, 99)[torso].position, walk.frames.back().poses[torso].position);
}

TEST(FrameTimes, DependOnVideoRateNotOnRecordRate) {
  // The same 2-second life recorded at 60 and at 250 frames per second gives the same video frames.
  const auto a = FrameTimes(ReferenceWalk(2.0, 60.0), 30);
  const auto b = FrameTimes(ReferenceWalk(2.0, 250.0), 30);
  ASSERT_EQ(a.size(), 61u);
  EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(a[30], 1.0);
  EXPECT_DOUBLE_EQ(a.back(), 2.0);
}

TEST(FrameTimes, LastFrameShowsTheMomentOfDeathThenHolds) {
  Trajectory walk = ReferenceWalk(1.0, 100.0);
  walk.frames.resize(96);  // dies at t = 0.95 s, between two video frames
  const auto times = FrameTimes(walk, 10, 0.5);
  ASSERT_EQ(times.size(), 11u + 5u);
  EXPECT_DOUBLE_EQ(times[9], 0.9);
  for (std::size_t i = 10; i < times.size(); ++i) EXPECT_DOUBLE_EQ(times[i], 0.95);
}

}  // namespace
}  // namespace pdw::render
