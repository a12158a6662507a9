// The paper's metrics in closed form: a body held still at a known pose, a Froude number from the
// leg length computed by hand, and the accumulator on constructed snapshots.

#include "sim/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"
#include "sim/simulation.hpp"

namespace pdw {
namespace {

constexpr double kPi = std::numbers::pi;

/// A plain body with no gravity: it rests on the incline where it was laid and never moves.
WalkerSpec StillBody(double roll) {
  WalkerSpec s;
  s.gravity = 0.0;
  s.slope = 0.1;
  s.contact_stiffness = 2e5;
  s.contact_damping = 1e3;
  s.torso_mass = 2.0;
  s.torso_side = 0.1;
  s.hip_width = 0.2;
  s.upper = {0.02, 0.4, 1.0};
  s.lower = {0.015, 0.3, 0.5};
  s.arm = {0.02, 0.3, 0.0};
  s.leg_stiffness = 5000;
  s.leg_compression_max = 0.1;
  s.leg_extension_max = 0.01;
  s.roll0 = roll;
  return s;
}

TEST(Metrics, ABodyHeldAtAKnownRollReportsItsHipHeightAndRoll) {
  const double roll = 3.0 * kPi / 180.0;
  SimulationDef def;
  def.max_time = 1.0;
  Simulation sim(StillBody(roll), def);
  sim.Run();
  const Evaluation e = sim.Result(FitnessDef{});
  ASSERT_EQ(e.death, DeathReason::kTimeout);
  // The left side is down (roll0 turns the body by -roll about x): the left shank's end cap rests on
  // the incline, the right one is 0.2 sin(roll) up. The hip's height above the LOWER foot is the
  // torso's: 0.1 sin(roll) + 0.7 cos(roll) + 0.015.
  const double hip = 0.1 * std::sin(roll) + 0.7 * std::cos(roll) + 0.015;
  EXPECT_NEAR(e.avg_hip, hip, 1e-9);
  EXPECT_NEAR(e.avg_roll, roll, 1e-9);
  EXPECT_NEAR(e.distance, 0.0, 1e-12);
}

TEST(Metrics, AnUprightBodyHasNoRoll) {
  SimulationDef def;
  def.max_time = 0.5;
  Simulation sim(StillBody(0.0), def);
  sim.Run();
  const Evaluation e = sim.Result(FitnessDef{});
  EXPECT_NEAR(e.avg_roll, 0.0, 1e-12);
  EXPECT_NEAR(e.avg_hip, 0.715, 1e-9);
}

TEST(Metrics, FroudeNumberUsesTheLegDownToTheBottomOfTheFoot) {
  // The runner's feet (h_foot + r_foot = 0.21 m) reach lower than its shank's end cap, so its
  // leg length is l_l1 + l_l2 + h_foot + r_foot, computed here from the genome by hand.
  const Config c = testing_support::RunnerConfig();
  const Genome g = LoadGenome(testing_support::SourcePath("configs/genomes/runner.json"), c);
  const double l = g[Gene::l_l1] + g[Gene::l_l2] + g[Gene::h_foot] + g[Gene::r_foot];
  ASSERT_GT(g[Gene::h_foot] + g[Gene::r_foot], g[Gene::r_l2]);
  const Evaluation e = Evaluate(g, c);
  const double v = e.distance / e.lifetime;
  EXPECT_NEAR(e.froude, v * v / (c.world.gravity * l), 1e-12 * e.froude);
}

StepSnapshot Snap(double hip_z, double left_h, double right_h) {
  StepSnapshot s;
  s.hip = Eigen::Vector3d(0, 0, hip_z);
  s.torso.rotation = Eigen::Quaterniond::Identity();
  s.feet[0].height = left_h;
  s.feet[1].height = right_h;
  return s;
}

TEST(Metrics, HipHeightIsTakenAboveTheLowerFootAndFlightIsTimed) {
  MetricsAccumulator m(Snap(1.0, 0.0, 0.0));
  StepSnapshot a = Snap(1.0, 0.2, 0.0);   // the right foot is down: 1.0 above it
  StepSnapshot b = Snap(0.9, 0.0, 0.3);   // the left foot is down: 0.9 above it
  b.airborne = true;
  m.Add(a, 0.5);
  m.Add(b, 0.5);
  Evaluation e;
  m.Fill(e, b, 1.0, 1.0, 9.81);
  EXPECT_DOUBLE_EQ(e.avg_hip, 0.95);
  EXPECT_DOUBLE_EQ(e.flight_time, 0.5);
}

}  // namespace
}  // namespace pdw
