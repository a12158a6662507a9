#include "sim/trajectory_recorder.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

std::string Record(const Config& c) {
  std::ostringstream out;
  TrajectoryRecorder w(c.simulation.record_fps, out);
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
  ASSERT_TRUE(t.result.has_value());
  EXPECT_DOUBLE_EQ(t.frames.back().time, t.result->lifetime);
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

TEST(Trajectory, InMemoryRecordingIsWhatTheFileReadsBack) {
  Config c = testing_support::ReferenceConfig();
  c.simulation.max_time = 1.5;
  TrajectoryRecorder memory(c.simulation.record_fps);
  Simulate(testing_support::ReferenceSpec(), c, &memory);
  std::istringstream in(Record(c));
  const Trajectory file = ReadTrajectory(in, "mem");
  const Trajectory& mem = memory.trajectory();
  ASSERT_EQ(mem.frames.size(), file.frames.size());
  for (std::size_t i = 0; i < mem.frames.size(); ++i) {
    EXPECT_EQ(TrajectoryFrameJson(mem.frames[i]).dump(), TrajectoryFrameJson(file.frames[i]).dump()) << "frame " << i;
  }
  EXPECT_EQ(TrajectoryHeaderJson(mem).dump(), TrajectoryHeaderJson(file).dump());
  ASSERT_TRUE(mem.result && file.result);
  EXPECT_EQ(ToJson(*mem.result).dump(), ToJson(*file.result).dump());
}

/// A short recorded life, one string per line, for corrupting one line at a time.
std::vector<std::string> Lines() {
  Config c = testing_support::ReferenceConfig();
  c.simulation.max_time = 0.1;
  c.simulation.record_fps = 50;
  std::istringstream in(Record(c));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

/// Expects ReadTrajectory to refuse `text` with a message holding `line` ("t.jsonl:3:") and `what`.
void ExpectRefused(const std::string& text, const std::string& line, const std::string& what) {
  std::istringstream in(text);
  try {
    ReadTrajectory(in, "t.jsonl");
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.jsonl:" + line), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Trajectory, RefusesEachKindOfDamageNamingTheLine) {
  const std::vector<std::string> good = Lines();
  ASSERT_GE(good.size(), 4u);
  auto with = [&](std::size_t i, const std::string& from, const std::string& to) {
    std::vector<std::string> l = good;
    const auto at = l[i].find(from);
    EXPECT_NE(at, std::string::npos) << from;
    l[i].replace(at, from.size(), to);
    return Join(l);
  };
  {  // times not increasing: the third frame takes the second's time
    std::vector<std::string> l = good;
    nlohmann::json a = nlohmann::json::parse(l[2]), b = nlohmann::json::parse(l[3]);
    b["t"] = a["t"];
    l[3] = b.dump();
    ExpectRefused(Join(l), "4:", "frame times must increase");
  }
  {  // a zero quaternion
    nlohmann::json f = nlohmann::json::parse(good[1]);
    for (int k = 3; k < 7; ++k) f["pose"][0][k] = 0.0;
    std::vector<std::string> l = good;
    l[1] = f.dump();
    ExpectRefused(Join(l), "2:", "unit length");
  }
  {  // a negative geom size
    nlohmann::json h = nlohmann::json::parse(good[0]);
    h["geoms"][0]["size"][0] = -0.1;
    std::vector<std::string> l = good;
    l[0] = h.dump();
    ExpectRefused(Join(l), "1:", "sizes must be positive");
  }
  {  // record_fps 0 and an unknown version
    nlohmann::json h = nlohmann::json::parse(good[0]);
    h["record_fps"] = 0;
    std::vector<std::string> l = good;
    l[0] = h.dump();
    ExpectRefused(Join(l), "1:", "record_fps");
    h = nlohmann::json::parse(good[0]);
    h["version"] = 7;
    l[0] = h.dump();
    ExpectRefused(Join(l), "1:", "unsupported version");
  }
  {  // a final time of 1e12
    nlohmann::json f = nlohmann::json::parse(good[good.size() - 2]);
    f["t"] = 1e12;
    std::vector<std::string> l = good;
    l[l.size() - 2] = f.dump();
    ExpectRefused(Join(l), std::to_string(l.size() - 1) + ":", "out of range");
  }
  {  // the result line missing, and a line after it
    std::vector<std::string> l = good;
    l.pop_back();
    ExpectRefused(Join(l), "", "without its result line");
    l = good;
    l.push_back(good[1]);
    ExpectRefused(Join(l), std::to_string(l.size()) + ":", "nothing may follow the result line");
  }
  ExpectRefused(with(good.size() - 1, "\"death_reason\":\"", "\"death_reason\":\"x"), std::to_string(good.size()) + ":",
                "malformed result");
  ExpectRefused(std::string(2 << 20, 'x'), "1:", "line longer than");
}

}  // namespace
}  // namespace pdw
