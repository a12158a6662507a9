#include "sim/evaluate.hpp"
#include "sim/simulation.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <thread>

#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::RandomGenome;
using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;
using testing_support::ReferenceSpec;

/// A free-floating body: no gravity, no dampers; the legs scissor apart on the hip spring.
WalkerSpec FreeScissor() {
  WalkerSpec s = ReferenceSpec();
  s.gravity = 0.0;
  s.leg_damping = 0.0;
  s.hip_damping = 0.0;
  s.split0 = 0.0;
  s.pitch0 = 0.0;
  s.roll0 = 0.0;
  s.split_rate0 = 1.5;  // rad/s
  s.drop_height = 0.5;   // well clear of the incline
  return s;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The reference body without its launch: it starts at rest, as the paper's bodies do.
WalkerSpec AtRest() {
  WalkerSpec s = ReferenceSpec();
  s.speed0 = 0.0;
  s.split_rate0 = 0.0;
  return s;
}

TEST(Simulation, BodyStartsRestingOnTheIncline) {
  // Resting, not dropped and not sunk in: it starts still, and over the first 20 ms (while it begins
  // to tip) its feet settle into the soft contact by about weight / stiffness and never bounce off.
  const WalkerSpec spec = AtRest();
  Simulation sim(spec, ReferenceConfig().simulation);
  EXPECT_NEAR(sim.InterLegAngle(), spec.split0, 1e-12);
  EXPECT_EQ(sim.energy().kinetic, 0.0);
  const double sink = spec.TotalMass() * spec.gravity / spec.contact_stiffness;
  for (int i = 0; i < 20 && sim.Step(); ++i) {
    const double lowest = std::min(sim.FootHeight(Foot::kLeft), sim.FootHeight(Foot::kRight));
    EXPECT_LT(lowest, 1e-4) << "lifted off at t=" << sim.time();
    EXPECT_GT(lowest, -3.0 * sink) << "sank in at t=" << sim.time();
  }
}

TEST(Simulation, FreeBodyWithoutDampersKeepsItsEnergy) {
  SimulationDef def;
  def.max_time = 2.0;
  def.stall_time = 0;
  Simulation sim(FreeScissor(), def);
  const double e0 = sim.energy().Total();
  ASSERT_GT(e0, 0.1);
  double lowest = 1e9, highest = -1e9;
  while (sim.Step()) {
    ASSERT_TRUE(sim.contacts().empty()) << "touched the incline at t=" << sim.time();
    const double e = sim.energy().Total();
    lowest = std::min(lowest, e);
    highest = std::max(highest, e);
  }
  // The implicit springs lose a little energy per cycle (numerical damping ~ omega h); observed
  // drift: 0.7% of e0 over 2 s. Tolerance 5%. It must never rise.
  EXPECT_GT(lowest, 0.95 * e0) << "e0 " << e0;
  EXPECT_LT(highest, e0 * (1 + 1e-9));
}

TEST(Simulation, HipSpringSwingsThroughItsRestAngle) {
  // Released from a split of 0.4 rad with no launch, the legs swing to about -0.4 rad.
  WalkerSpec s = FreeScissor();
  s.split0 = 0.4;
  s.split_rate0 = 0.0;
  SimulationDef def;
  def.max_time = 3.0;
  def.stall_time = 0;
  Simulation sim(s, def);
  double lowest = 1.0;
  while (sim.Step()) lowest = std::min(lowest, sim.InterLegAngle());
  EXPECT_LT(lowest, -0.36);
  EXPECT_GT(lowest, -0.41);
}

TEST(Simulation, PassiveBodyNeverGainsEnergy) {
  const Config c = ReferenceConfig();
  Config quick = c;
  quick.simulation.max_time = 4.0;
  std::vector<Genome> bodies = {ReferenceGenome(c)};
  for (std::uint64_t seed = 1; seed <= 12; ++seed) bodies.push_back(RandomGenome(c, seed));
  for (const Genome& g : bodies) {
    const WalkerSpec spec = MakeWalkerSpec(g, quick);
    const Evaluation r = Simulate(spec, quick);
    const double scale = spec.TotalMass() * spec.gravity * spec.LegLength();
    // Observed max rise: below 1e-3 of m g l for all of these bodies. Tolerance 1e-2 m g l.
    EXPECT_LT(r.energy.max_rise, 1e-2 * scale) << "genome " << g.Hash() << " died " << ToString(r.death);
    EXPECT_LE(r.energy.final, r.energy.initial + 1e-2 * scale);
    EXPECT_EQ(r.engine_messages, 0);
  }
}

TEST(Simulation, MirroredStartGivesMirroredMotion) {
  const Config c = ReferenceConfig();
  WalkerSpec a = AtRest();
  a.roll0 = 0.03;
  WalkerSpec b = a;
  b.roll0 = -a.roll0;
  b.split0 = -a.split0;  // right leg forward
  b.split_rate0 = -a.split_rate0;
  SimulationDef def = c.simulation;
  def.max_time = 1.0;
  Simulation sa(a, def), sb(b, def);
  double worst = 0;
  auto mirrored = [](Eigen::Vector3d p) { return Eigen::Vector3d(p.x(), -p.y(), p.z()); };
  while (true) {
    const bool ra = sa.Step(), rb = sb.Step();
    ASSERT_EQ(ra, rb);
    if (!ra) break;
    const std::pair<Part, Part> pairs[] = {{Part::kTorso, Part::kTorso},
                                           {Part::kUpperLeft, Part::kUpperRight},
                                           {Part::kLowerLeft, Part::kLowerRight}};
    for (auto [pa, pb] : pairs) {
      worst = std::max(worst, (mirrored(sa.pose(pa).position) - sb.pose(pb).position).norm());
    }
  }
  EXPECT_EQ(sa.death(), sb.death());
  // Observed: 2.0e-5 m after 1 s (2.5e-8 m at 50 ms, growing about linearly), for a body 0.3 m tall.
  // That is above rounding and does not change with the world CFM; the joint topology is not mirror
  // symmetric (the torso hangs from the left leg, the right leg from the left), which is the likely
  // source. Tolerance: ten times the observed. A real asymmetry (arms on the wrong side, a sign
  // error in roll) moves parts by millimetres within 0.1 s.
  EXPECT_LT(worst, 2e-4);
}

TEST(Simulation, SameInputGivesBitwiseIdenticalResult) {
  const Config c = ReferenceConfig();
  const WalkerSpec spec = ReferenceSpec();
  const Evaluation a = Simulate(spec, c), b = Simulate(spec, c);
  EXPECT_TRUE(SameBits(a.fitness, b.fitness));
  EXPECT_TRUE(SameBits(a.distance, b.distance));
  EXPECT_TRUE(SameBits(a.energy.max_rise, b.energy.max_rise));
  EXPECT_EQ(a.steps, b.steps);
}

TEST(Simulation, ResultDoesNotDependOnOtherThreads) {
  const Config c = ReferenceConfig();
  const Evaluation alone = Simulate(ReferenceSpec(), c);
  std::vector<Evaluation> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      // Other threads run other bodies at the same time, interleaved with this one.
      const Genome other = RandomGenome(c, 100 + t);
      Simulate(MakeWalkerSpec(other, c), c);
      results[t] = Simulate(ReferenceSpec(), c);
      Simulate(MakeWalkerSpec(other, c), c);
    });
  }
  for (auto& th : threads) th.join();
  for (const Evaluation& r : results) {
    EXPECT_TRUE(SameBits(r.fitness, alone.fitness));
    EXPECT_TRUE(SameBits(r.lifetime, alone.lifetime));
    EXPECT_EQ(r.steps, alone.steps);
  }
}

TEST(Simulation, SlidingDownWithoutSteppingEarnsNoSteps) {
  // Nearly frictionless: the body slides down the slope on its feet; they never pass each other.
  WalkerSpec s = AtRest();
  s.slope = 0.3;
  s.roll0 = s.pitch0 = 0.0;
  s.split0 = 0.0;  // side by side on its wide stance
  s.friction = 1e-3;
  SimulationDef def;
  def.max_time = 1.5;
  Simulation sim(s, def);
  sim.Run();
  const Evaluation r = sim.Result(FitnessDef{});
  EXPECT_GT(r.distance, 1.0) << "it should have slid; died " << ToString(r.death) << " at " << r.lifetime;
  EXPECT_EQ(r.steps, 0);
}

// --- The two evolved reference bodies: a guard on the whole model ---

TEST(ReferenceBodies, TheWalkerWalksOnAPeriodOneLimitCycle) {
  const Config c = ReferenceConfig();
  const Evaluation r = Simulate(ReferenceSpec(), c);
  EXPECT_EQ(r.death, DeathReason::kTimeout) << "it should still be walking at " << c.simulation.max_time << " s";
  EXPECT_GE(r.steps, 30);
  EXPECT_LT(r.flight_time, 0.01 * r.lifetime);  // walking: a foot is always down
  EXPECT_LT(r.froude, 0.5);
  EXPECT_LT(r.avg_roll, 0.1);
  EXPECT_TRUE(r.limit_cycle.periodic);
  EXPECT_EQ(r.limit_cycle.period, 1);
  EXPECT_LT(r.limit_cycle.return_error[0], 1e-3);  // observed 7e-5
  EXPECT_EQ(r.energy.max_rise, 0.0);
}

TEST(ReferenceBodies, TheRunnerRunsWithFlightPhases) {
  const Config c = testing_support::RunnerConfig();
  const Evaluation r = Simulate(testing_support::RunnerSpec(), c);
  EXPECT_EQ(r.death, DeathReason::kTimeout);
  EXPECT_GE(r.steps, 20);
  EXPECT_GT(r.flight_time, 0.25 * r.lifetime);  // observed 62%
  EXPECT_GT(r.froude, 1.0);                     // a running gait by the Froude number
}

// --- Death rules, each triggered on purpose ---

DeathReason DeathOf(const WalkerSpec& spec, SimulationDef def = {}) {
  Simulation sim(spec, def);
  sim.Run();
  return sim.death();
}

TEST(DeathRules, TorsoTouchingTheSlope) {
  WalkerSpec s = ReferenceSpec();
  s.torso_side = 3.0 * s.LegLength();  // the box reaches below the feet
  EXPECT_EQ(DeathOf(s), DeathReason::kTorsoContact);
}

TEST(DeathRules, UpperLegTouchingTheSlope) {
  WalkerSpec s = ReferenceSpec();
  s.upper.radius = s.lower.length + s.lower.radius + 0.05;  // the thigh reaches below the shank
  s.feet = false;
  EXPECT_EQ(DeathOf(s), DeathReason::kUpperLegContact);
}

TEST(DeathRules, ArmTouchingTheSlope) {
  WalkerSpec s = ReferenceSpec();
  s.arm.radius = 0.3;
  s.arm.length = s.LegLength();
  EXPECT_EQ(DeathOf(s), DeathReason::kArmContact);
}

TEST(DeathRules, LegRisingAboveTheTorso) {
  WalkerSpec s = AtRest();
  s.feet = false;
  s.upper.length = s.lower.length = 0.4;
  s.split0 = 0.0;
  s.split_rate0 = 40.0;  // the legs fly apart and up
  s.hip_stiffness = 0.0;
  s.hip_damping = 0.0;
  EXPECT_EQ(DeathOf(s), DeathReason::kLegAboveTorso);
}

TEST(DeathRules, AtRestTooLong) {
  WalkerSpec s = AtRest();
  s.gravity = 0.0;  // nothing moves it: no weight, no stretched hip spring
  s.hip_stiffness = 0.0;
  SimulationDef def;
  def.stall_time = 0.5;
  EXPECT_EQ(DeathOf(s, def), DeathReason::kStalled);
}

TEST(DeathRules, TimerRunsOut) {
  SimulationDef def;
  def.max_time = 0.05;
  Simulation sim(ReferenceSpec(), def);
  sim.Run();
  EXPECT_EQ(sim.death(), DeathReason::kTimeout);
  EXPECT_NEAR(sim.time(), 0.05, 1e-12);
}

TEST(DeathRules, SpeedBoundMeansExplodedNotAWalk) {
  SimulationDef def;
  def.speed_limit = 1e-3;
  const WalkerSpec s = ReferenceSpec();
  Simulation sim(s, def);
  sim.Run();
  EXPECT_EQ(sim.death(), DeathReason::kExploded);
  FitnessDef f;
  EXPECT_EQ(sim.Result(f).fitness, 0.0);
}

TEST(DeathRules, NonFiniteStateIsItsOwnReason) {
  WalkerSpec s = ReferenceSpec();
  s.speed0 = std::numeric_limits<double>::quiet_NaN();
  Simulation sim(s, SimulationDef{});
  sim.Run();
  EXPECT_EQ(sim.death(), DeathReason::kNonFinite);
  EXPECT_EQ(sim.Result(FitnessDef{}).fitness, 0.0);
}

// --- Fitness ---

/// A life with round numbers, for checking the fitness formulas by hand.
Evaluation SampleEvaluation() {
  Evaluation e;
  e.distance = 2.0;
  e.steps = 3;
  e.avg_hip = 0.8;
  e.avg_roll = 0.05;
  e.lifetime = 4.0;
  return e;
}

TEST(Fitness, EquationOneAndTwo) {
  Evaluation e = SampleEvaluation();
  e.froude = 0.3;
  FitnessDef f;
  f.epsilon = 0.1;
  const double eq1 = 2.0 * 3.1 * (1 / 0.8) * std::log(1 + 1 / 0.05) * std::log(1 + 4.0);
  EXPECT_NEAR(Fitness(e, f), eq1, 1e-12);
  f.function = FitnessFunction::kRunning;
  f.froude_target = 0.5;
  EXPECT_NEAR(Fitness(e, f), eq1 * std::log(1 + 1 / 0.2), 1e-12);
}

TEST(Fitness, CycleRewardsAGaitOnALimitCycle) {
  Evaluation e = SampleEvaluation();
  FitnessDef f;
  const double eq1 = Fitness(e, f);
  f.function = FitnessFunction::kCycle;
  EXPECT_DOUBLE_EQ(Fitness(e, f), eq1);  // no touchdowns to judge: no reward
  e.limit_cycle.period = 1;
  e.limit_cycle.return_error = {f.cycle_scale, 0.5, 0.5};
  EXPECT_NEAR(Fitness(e, f), eq1 * (1 + std::log(2.0)), 1e-12);
  const double at_scale = Fitness(e, f);
  e.limit_cycle.return_error[0] = 0.1 * f.cycle_scale;
  EXPECT_GT(Fitness(e, f), at_scale);  // closer to the cycle, more reward
  e.limit_cycle.period = 2;  // the same error as a period-2 gait is worth half as much
  e.limit_cycle.return_error[1] = 0.1 * f.cycle_scale;
  EXPECT_NEAR(Fitness(e, f), eq1 * (1 + std::log(11.0) / 2), 1e-12);
}

TEST(Fitness, GuardsZeroRollAndUphillTravel) {
  Evaluation e;
  e.distance = 1.0;
  e.avg_hip = 0.5;
  e.avg_roll = 0.0;
  e.lifetime = 1.0;
  FitnessDef f;
  EXPECT_TRUE(std::isfinite(Fitness(e, f)));
  EXPECT_NEAR(Fitness(e, f), 1.0 * 0.1 * 2.0 * std::log(1 + 1 / f.roll_floor) * std::log(2.0), 1e-9);
  e.distance = -1.0;
  EXPECT_LT(Fitness(e, f), 0.0);  // kept negative; selection counts it as zero
}

TEST(Simulation, HalvingTheTimeStepShrinksTheEnergyError) {
  // The free scissoring body of FreeBodyWithoutDampersKeepsItsEnergy loses energy only to the
  // integrator (the implicit springs' numerical damping is of order omega h): at h, h/2 and h/4 the
  // loss after 1 s must shrink about linearly. Observed ratios: about 0.5 each; required below 0.7.
  std::array<double, 3> loss{};
  for (int k = 0; k < 3; ++k) {
    WalkerSpec s = FreeScissor();
    s.time_step = 0.001 / (1 << k);
    SimulationDef def;
    def.max_time = 1.0;
    def.stall_time = 0;
    Simulation sim(s, def);
    const double e0 = sim.energy().Total();
    sim.Run();
    ASSERT_EQ(sim.death(), DeathReason::kTimeout);
    loss[k] = e0 - sim.energy().Total();
    ASSERT_GT(loss[k], 0.0) << "h = " << s.time_step;
  }
  EXPECT_LT(loss[1], 0.7 * loss[0]) << loss[0] << " " << loss[1];
  EXPECT_LT(loss[2], 0.7 * loss[1]) << loss[1] << " " << loss[2];
}

}  // namespace
}  // namespace pdw
