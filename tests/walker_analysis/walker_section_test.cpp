// The section's reduced coordinates against the simulated body: Reduce and Lift invert each other,
// a lifted state satisfies the joints (ODE sees no constraint to correct), and the coordinates are
// what they claim to be (the joint angles and rates ODE itself reports).

#include <gtest/gtest.h>

#include <cmath>

#include "sim/body_layout.hpp"
#include "sim/ode_walker.hpp"
#include "sim/simulation.hpp"
#include "sim/sim_fixtures.hpp"
#include "walker_analysis/walker_section.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceSpec;

// The reference walker a little into its life, mid-stride, with every joint moving.
struct MidStride {
  WalkerSpec spec = ReferenceSpec();
  Simulation sim{spec, ReferenceConfig().simulation};
  MidStride() {
    for (int i = 0; i < 1234; ++i) sim.Step();
  }
};

double MaxDifference(const OdeBodiesState& a, const OdeBodiesState& b, bool velocities) {
  double d = 0;
  for (int i = 0; i < kPartCount; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (velocities) {
        d = std::max(d, std::abs(a.bodies[i].linear_velocity[k] - b.bodies[i].linear_velocity[k]));
        d = std::max(d, std::abs(a.bodies[i].angular_velocity[k] - b.bodies[i].angular_velocity[k]));
      } else {
        d = std::max(d, std::abs(a.bodies[i].position[k] - b.bodies[i].position[k]));
      }
    }
  }
  return d;
}

// Lift of `x` where `bodies` are: Lift puts foot A on the incline, the simulated body is where it
// is, so the lifted body is moved to its left upper leg's place along the slope and its height.
OdeBodiesState LiftWhereItIs(const WalkerSection& section, const Eigen::VectorXd& x, const OdeBodiesState& bodies) {
  const auto& leg = bodies.bodies[static_cast<int>(Part::kUpperLeft)];
  OdeBodiesState lifted = section.Lift(x, leg.position[0], leg.position[1]);
  const double dz = section.FootHeight(bodies, section.foot());
  for (auto& b : lifted.bodies) b.position[2] += dz - WalkerSection::kLiftClearance;
  return lifted;
}

TEST(WalkerSection, LiftOfReduceGivesBackTheSimulatedBodies) {
  MidStride m;
  ASSERT_TRUE(m.sim.alive());
  const OdeBodiesState bodies = m.sim.bodies();
  const WalkerSection section(m.spec, Foot::kLeft, bodies);
  const Eigen::VectorXd x = section.Reduce(bodies);
  const OdeBodiesState lifted = LiftWhereItIs(section, x, bodies);
  // What is left is ODE's joint drift, which Reduce projects away: a micrometre, and the velocity
  // ODE's error correction adds to undo it (ERP * error / dt = 0.2 * 1e-6 m / 1 ms = 2e-4 m/s).
  // A wrong anchor or axis would be off by the joint's speed times its lever, some 0.1 m/s.
  EXPECT_LT(MaxDifference(lifted, bodies, false), 2e-6);
  EXPECT_LT(MaxDifference(lifted, bodies, true), 5e-4);
  // And Reduce of a lifted state is the identity (to rounding).
  EXPECT_LT((section.Reduce(lifted) - x).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(section.FootHeight(section.Lift(x, 0, 0), Foot::kLeft), WalkerSection::kLiftClearance, 1e-15);
}

TEST(WalkerSection, CoordinatesAreTheJointAnglesAndRates) {
  MidStride m;
  const OdeBodiesState bodies = m.sim.bodies();
  const WalkerSection section(m.spec, Foot::kLeft, bodies);
  const Eigen::VectorXd x = section.Reduce(bodies);
  const double l = m.spec.LegLength(), rate = std::sqrt(m.spec.gravity / l), speed = std::sqrt(m.spec.gravity * l);
  EXPECT_NEAR(x(3), m.sim.InterLegAngle(), 1e-9);
  EXPECT_NEAR(x(12) * rate, m.sim.snapshot().inter_leg_rate, 1e-7);
  EXPECT_NEAR(x(4) * l, m.sim.snapshot().feet[0].leg_extension, 1e-9);
  EXPECT_NEAR(x(5) * l, m.sim.snapshot().feet[1].leg_extension, 1e-9);
  const auto& leg = bodies.bodies[static_cast<int>(Part::kUpperLeft)];
  EXPECT_NEAR((x.segment<3>(6) * speed - Eigen::Vector3d(leg.linear_velocity.data())).norm(), 0.0, 1e-12);
  EXPECT_NEAR((x.segment<3>(9) * rate - Eigen::Vector3d(leg.angular_velocity.data())).norm(), 0.0, 1e-12);
}

TEST(WalkerSection, ALiftedPerturbationIsAMotionTheJointsAllow) {
  // Perturb every coordinate, lift, and let ODE take steps. A lifted state that broke a joint would
  // still be broken after a step (ODE's error correction removes 20% of an error per step), so the
  // bodies would sit far from the lift of their own reduced coordinates.
  MidStride m;
  SimState state = m.sim.SaveState();
  const WalkerSection section(m.spec, Foot::kLeft, state.bodies);
  Eigen::VectorXd x = section.Reduce(state.bodies);
  for (int i = 0; i < section.size(); ++i) x(i) += 0.01 * (i % 2 == 0 ? 1 : -1);
  state.bodies = section.Lift(x, 0.3, -0.2);
  Simulation sim(m.spec, ReferenceConfig().simulation);
  sim.RestoreState(state);
  EXPECT_NEAR(sim.InterLegAngle(), x(3), 1e-12);  // as ODE measures it, before any step
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(sim.Step());
  const OdeBodiesState after = sim.bodies();
  // Lifted with this state's own torso angle and spin, which the steps changed.
  const WalkerSection here(m.spec, Foot::kLeft, after);
  const OdeBodiesState relifted = LiftWhereItIs(here, here.Reduce(after), after);
  // Measured: 4e-6 m (the perturbed stance's contact impulses load the joints); a lower leg lifted
  // 1 mm off its slider leaves 5e-4 m after the same three steps.
  EXPECT_LT(MaxDifference(relifted, after, false), 2e-5);
  // The lifted section state also put foot A exactly on the incline.
  EXPECT_NEAR(section.FootHeight(state.bodies, Foot::kLeft), WalkerSection::kLiftClearance, 1e-15);
}

// The reference walker with a bisecting hip spring and its torso's centre above the axle: the torso
// has a pitch of its own.
WalkerSpec SprungTorsoSpec() {
  WalkerSpec spec = ReferenceSpec();
  spec.torso_stiffness = 20;
  spec.torso_damping = 0.2;
  spec.torso_height = 0.1;
  return spec;
}

TEST(WalkerSection, ATorsoOnASpringHasItsAngleAndRateAsCoordinates) {
  const WalkerSpec spec = SprungTorsoSpec();
  Simulation sim(spec, ReferenceConfig().simulation);
  const OdeBodiesState launch = sim.bodies();
  for (int i = 0; i < 1234; ++i) ASSERT_TRUE(sim.Step());
  const OdeBodiesState bodies = sim.bodies();
  // The section's reference is the launch, as the analysis's is the first touchdown.
  const WalkerSection section(spec, Foot::kLeft, launch);
  ASSERT_EQ(section.size(), WalkerSection::kFullSize);
  const int angle = section.IndexOf(WalkerSection::kTorsoAngle), rate = section.IndexOf(WalkerSection::kTorsoRate);
  ASSERT_EQ(section.Names()[angle], "torso_angle");
  ASSERT_EQ(section.Names()[rate], "torso_rate");
  // The round trip of the free torso's test, now with the torso's own state. (The torso has turned
  // only 1.3e-5 rad on its hinge since the launch here; the old section's torso, lifted at the
  // launch's angle, fails the identity of Reduce, and the turn below.)
  const Eigen::VectorXd x = section.Reduce(bodies);
  const OdeBodiesState lifted = LiftWhereItIs(section, x, bodies);
  EXPECT_LT(MaxDifference(lifted, bodies, false), 2e-6);
  EXPECT_LT(MaxDifference(lifted, bodies, true), 5e-4);
  EXPECT_LT((section.Reduce(lifted) - x).cwiseAbs().maxCoeff(), 1e-12);

  // The coordinates are what the spring acts on: turning the torso by d on its hinge, the legs
  // kept, turns it by d from the legs' bisector as OdeWalker measures it (the same sign), and likewise
  // its rate.
  const BodyLayout layout = LayOutBody(spec);
  OdeWalker ode(layout, spec);
  ode.RestoreBodies(lifted);
  const double from0 = ode.TorsoFromBisector(), rate0 = ode.TorsoFromBisectorRate();
  Eigen::VectorXd turned = x;
  turned(angle) += 0.01;
  turned(rate) += 0.02;
  ode.RestoreBodies(section.Lift(turned, 0, 0));
  const double unit_rate = std::sqrt(spec.gravity / spec.LegLength());
  EXPECT_NEAR(ode.TorsoFromBisector() - from0, 0.01, 1e-9);
  EXPECT_NEAR(ode.TorsoFromBisectorRate() - rate0, 0.02 * unit_rate, 1e-9);
  // and leaves every other coordinate where it was.
  Eigen::VectorXd back = section.Reduce(section.Lift(turned, 0, 0)) - x;
  back(angle) -= 0.01;
  back(rate) -= 0.02;
  EXPECT_LT(back.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(WalkerSection, ATorsoWithADamperAloneKeepsItsPitchAsASymmetry) {
  // No torque depends on the pitch of a torso on its axle with only a damper, so a coordinate for
  // it would give the stride map a multiplier of exactly 1; its rate is damped and is kept.
  WalkerSpec spec = ReferenceSpec();
  spec.torso_damping = 0.2;
  Simulation sim(spec, ReferenceConfig().simulation);
  const WalkerSection section(spec, Foot::kLeft, sim.bodies());
  EXPECT_EQ(section.size(), WalkerSection::kFullSize - 1);
  EXPECT_EQ(section.IndexOf(WalkerSection::kTorsoAngle), -1);
  EXPECT_GE(section.IndexOf(WalkerSection::kTorsoRate), 0);
}

}  // namespace
}  // namespace pdw
