#include "sim/trajectory.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "core/input_error.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

std::string Record(const Config& c) {
  std::ostringstream out;
  TrajectoryWriter w(out, c.simulation.record_fps);
  Simulate(testing_support::ReferenceSpec(), c, &w);
  return out.str();
}

TEST(Trajectory, RoundTripsFramesOnASimulatedTimeSchedule) {
  Config c = testing_support::ReferenceConfig();
  c.simulation.max_time = 1.0;
  c.simulation.record_fps = 50;
  std::istringstream in(Record(c));
  const Trajectory t = ReadTrajectory(in, "mem");
  ASSERT_GE(t.frames.size(), 2u);
  EXPECT_EQ(t.frames.front().time, 0.0);
  EXPECT_EQ(t.geoms.size(), 9u);  // torso, 2 x (thigh, arm, shank, foot)
  for (std::size_t i = 1; i + 1 < t.frames.size(); ++i) {
    EXPECT_NEAR(t.frames[i].time - t.frames[i - 1].time, 0.02, 1e-9) << "frame " << i;
  }
  EXPECT_EQ(t.frames.back().poses.size(), static_cast<std::size_t>(kPartCount));
  ASSERT_TRUE(t.result.contains("lifetime"));
  EXPECT_DOUBLE_EQ(t.frames.back().time, t.result["lifetime"].get<double>());
}

TEST(Trajectory, IsBitwiseIdenticalRunAfterRun) {
  Config c = testing_support::ReferenceConfig();
  c.simulation.max_time = 2.0;
  EXPECT_EQ(Record(c), Record(c));
}

TEST(Trajectory, RejectsCorruptFilesWithTheLine) {
  Config c = testing_support::ReferenceConfig();
  c.simulation.max_time = 0.2;
  std::string text = Record(c);
  const auto second = text.find('\n') + 1;
  std::string corrupt = text.substr(0, second) + "{\"t\": 0.5, \"pose\": [1,2]}\n";
  std::istringstream in(corrupt);
  try {
    ReadTrajectory(in, "walk.jsonl");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("walk.jsonl:2: "), std::string::npos) << e.what();
  }
  std::istringstream junk("not json\n");
  EXPECT_THROW(ReadTrajectory(junk, "junk.jsonl"), InputError);
  std::istringstream other("{\"format\": \"something-else\"}\n");
  EXPECT_THROW(ReadTrajectory(other, "other.jsonl"), InputError);
}

}  // namespace
}  // namespace pdw
