// The body's layout against numbers computed by hand from its spec: no ODE world involved.

#include "sim/body_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pdw {
namespace {

constexpr double kPi = std::numbers::pi;

/// A plain body: torso cube 0.1 m of 2 kg, legs 0.4 + 0.3 m, hip 0.2 m wide, no feet, no arms.
WalkerSpec PlainSpec() {
  WalkerSpec s;
  s.torso_mass = 2.0;
  s.torso_side = 0.1;
  s.hip_width = 0.2;
  s.upper = {0.02, 0.4, 1.0};
  s.lower = {0.015, 0.3, 0.5};
  s.arm = {0.02, 0.3, 0.0};
  s.feet = false;
  return s;
}

TEST(BodyLayout, UprightBodyRestsOnItsShanksEndCaps) {
  const BodyLayout b = LayOutBody(PlainSpec());
  // The lowest points are the lower legs' end caps: 0.4 + 0.3 below the hip, less the cap radius.
  const double hip_z = 0.4 + 0.3 + 0.015;
  EXPECT_NEAR(b.LowestPoint(), 0.0, 1e-15);
  EXPECT_NEAR(b.hip_point[0].z(), hip_z, 1e-15);
  EXPECT_NEAR(b.hip_point[0].y(), 0.1, 1e-15);
  EXPECT_NEAR(b.hip_point[1].y(), -0.1, 1e-15);
  EXPECT_NEAR(b.part(Part::kTorso).Com().z(), hip_z, 1e-15);
  EXPECT_NEAR(b.part(Part::kUpperLeft).Com().z(), hip_z - 0.2, 1e-15);
  EXPECT_NEAR(b.part(Part::kLowerRight).Com().z(), hip_z - 0.4 - 0.15, 1e-15);
  EXPECT_NEAR(b.hip_axis.y(), 1.0, 1e-15);
}

TEST(BodyLayout, MassesAndInertiasMatchTheSolidsClosedForms) {
  const BodyLayout b = LayOutBody(PlainSpec());
  const PartLayout& torso = b.part(Part::kTorso);
  EXPECT_DOUBLE_EQ(torso.mass, 2.0);
  // A cube of side a and mass m: I = m a^2 / 6 about every axis through its centre.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(torso.inertia(i, i), 2.0 * 0.01 / 6.0, 1e-15);
  EXPECT_NEAR(torso.inertia(0, 1), 0.0, 1e-18);

  // A capsule of radius r and cylinder length l: the mass splits by volume between the cylinder
  // and the two hemispheres; about its axis I = m_c r^2/2 + (2/5) m_s r^2.
  const double r = 0.02, l = 0.4, m = 1.0;
  const double vc = kPi * r * r * l, vs = 4.0 / 3.0 * kPi * r * r * r;
  const double mc = m * vc / (vc + vs), ms = m * vs / (vc + vs);
  const PartLayout& upper = b.part(Part::kUpperLeft);
  EXPECT_DOUBLE_EQ(upper.mass, 1.0);
  EXPECT_NEAR(upper.inertia(2, 2), mc * r * r / 2.0 + 0.4 * ms * r * r, 1e-12);
  // Across the axis: the cylinder m_c (3r^2 + l^2)/12; each hemisphere (83/320) (m_s/2) r^2 about
  // its own centre, which sits l/2 + 3r/8 from the middle: in all m_s (2/5 r^2 + l^2/4 + 3 r l/8).
  const double across = mc * (3 * r * r + l * l) / 12.0 + ms * (0.4 * r * r + 0.25 * l * l + 0.375 * r * l);
  EXPECT_NEAR(upper.inertia(0, 0), across, 1e-9);
}

TEST(BodyLayout, SplitPutsTheLeftLegForwardAndRaisesTheHip) {
  WalkerSpec s = PlainSpec();
  const double split = 20.0 * kPi / 180.0, half = 0.5 * split;
  s.split0 = split;
  const BodyLayout b = LayOutBody(s);
  // Each leg is half the split off the normal, so the hip rests lower by cos(half).
  const double hip_z = 0.7 * std::cos(half) + 0.015;
  EXPECT_NEAR(b.hip_point[0].z(), hip_z, 1e-14);
  // The left shank's centre is ahead (down the slope, +x), the right's behind, symmetrically.
  const double d = 0.4 + 0.15;
  EXPECT_NEAR(b.part(Part::kLowerLeft).Com().x(), d * std::sin(half), 1e-14);
  EXPECT_NEAR(b.part(Part::kLowerRight).Com().x(), -d * std::sin(half), 1e-14);
}

TEST(BodyLayout, RollLowersOneHipAndLiftsTheOtherFoot) {
  WalkerSpec s = PlainSpec();
  const double roll = 3.0 * kPi / 180.0;
  s.roll0 = roll;
  const BodyLayout b = LayOutBody(s);
  // NOTE: roll0 turns the body by -roll0 about the slope's x axis: the left side goes down.
  EXPECT_NEAR(b.hip_point[0].z() - b.hip_point[1].z(), -0.2 * std::sin(roll), 1e-14);
  EXPECT_NEAR(b.part(Part::kTorso).Com().z(), 0.1 * std::sin(roll) + 0.7 * std::cos(roll) + 0.015, 1e-14);
}

TEST(BodyLayout, FeetHangBelowTheShankAndAheadOfIt) {
  WalkerSpec s = PlainSpec();
  s.feet = true;
  s.foot_radius = 0.08;
  s.foot_mass = 0.3;
  s.foot_drop = 0.02;
  s.foot_forward = 0.05;
  const BodyLayout b = LayOutBody(s);
  // The feet are now the lowest points: foot centre 0.72 below the hip, less its radius.
  EXPECT_NEAR(b.hip_point[0].z(), 0.7 + 0.02 + 0.08, 1e-15);
  const PartLayout& low = b.part(Part::kLowerLeft);
  ASSERT_EQ(low.pieces.size(), 2u);
  EXPECT_EQ(low.pieces[1].role, GeomRole::kFoot);
  EXPECT_NEAR(low.pieces[1].centre.x(), 0.05, 1e-15);
  EXPECT_NEAR(low.mass, 0.8, 1e-15);
  // The part's centre of mass is the mass-weighted mean of shank and foot.
  EXPECT_NEAR(low.com_local.z(), (0.5 * -0.55 + 0.3 * -0.72) / 0.8, 1e-14);
  // The leg length of the Froude number reaches the bottom of the foot.
  EXPECT_NEAR(s.LegLength(), 0.7 + 0.02 + 0.08, 1e-15);
}

TEST(BodyLayout, LaunchStateMovesEveryPartAndScissorsTheLegs) {
  WalkerSpec s = PlainSpec();
  s.speed0 = 0.5;
  s.split_rate0 = 1.0;  // rad/s
  const BodyLayout b = LayOutBody(s);
  EXPECT_DOUBLE_EQ(b.part(Part::kTorso).velocity.x(), 0.5);
  EXPECT_DOUBLE_EQ(b.part(Part::kUpperLeft).angular_velocity.y(), -0.5);
  EXPECT_DOUBLE_EQ(b.part(Part::kUpperRight).angular_velocity.y(), 0.5);
  // A leg turning at -0.5 rad/s about +y swings its centre of mass, 0.2 m below the hip, forward.
  EXPECT_NEAR(b.part(Part::kUpperLeft).velocity.x(), 0.5 + 0.5 * 0.2, 1e-15);
  EXPECT_NEAR(b.part(Part::kUpperRight).velocity.x(), 0.5 - 0.5 * 0.2, 1e-15);
}

TEST(BodyLayout, ADropHeightLiftsTheLowestPoint) {
  WalkerSpec s = PlainSpec();
  s.drop_height = 0.25;
  EXPECT_NEAR(LayOutBody(s).LowestPoint(), 0.25, 1e-15);
}

}  // namespace
}  // namespace pdw
