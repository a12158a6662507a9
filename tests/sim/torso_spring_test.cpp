// The bisecting hip spring (body.torso_spring_*) against physics: in free fall the torso and the
// legs' common pitch form one linear oscillator with a closed-form period; the spring's internal
// torques conserve angular momentum; its energy is the walker's elastic energy; and a stiff spring
// on a light torso stays stable where an explicit torque would blow up.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "sim/body_layout.hpp"
#include "sim/ode_walker.hpp"
#include "sim/sim_fixtures.hpp"
#include "sim/simulation.hpp"
#include "support/signals.hpp"

namespace pdw {
namespace {

/// A plain body floating free of the incline, no gravity: torso cube on the axle, two straight rigid
/// legs side by side (no split), no feet, no arms, no hip spring (the legs' split is not excited).
WalkerSpec FloatingSpec(double torso_stiffness, double torso_height) {
  WalkerSpec s;
  s.gravity = 0.0;
  s.time_step = 0.001;
  s.contact_stiffness = 2e5;
  s.contact_damping = 1e3;
  s.torso_mass = 4.0;
  s.torso_side = 0.15;
  s.hip_width = 0.2;
  s.upper = {0.02, 0.4, 1.0};
  s.lower = {0.015, 0.35, 0.6};
  s.arm = {0.02, 0.3, 0.0};
  s.feet = false;
  s.rigid_legs = true;
  s.drop_height = 1.0;
  s.torso_stiffness = torso_stiffness;
  s.torso_height = torso_height;
  return s;
}

/// The launch layout with the torso turning at `rate` (unit: rad s^-1) about the hip axis and the
/// legs still: the spring then trades that motion between the torso and the legs.
BodyLayout SpinningTorso(const WalkerSpec& spec, double rate) {
  BodyLayout layout = LayOutBody(spec);
  PartLayout& torso = layout.parts[static_cast<int>(Part::kTorso)];
  torso.angular_velocity = layout.hip_axis * rate;
  // A torso centre off the axle moves with the turn.
  torso.velocity += torso.angular_velocity.cross(torso.Com() - torso.origin);
  return layout;
}

using testing_support::MeasuredPeriod;

/// The whole body's angular momentum about its centre of mass (unit: kg m^2 s^-1).
Eigen::Vector3d AngularMomentum(const OdeWalker& ode, const BodyLayout& layout) {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (int i = 0; i < kPartCount; ++i) {
    mass += layout.parts[i].mass;
    com += layout.parts[i].mass * ode.pose(static_cast<Part>(i)).position;
  }
  com /= mass;
  Eigen::Vector3d l = Eigen::Vector3d::Zero();
  for (int i = 0; i < kPartCount; ++i) {
    const PartLayout& p = layout.parts[i];
    const Pose pose = ode.pose(static_cast<Part>(i));
    const Eigen::Matrix3d r = pose.rotation.toRotationMatrix();
    l += p.mass * (pose.position - com).cross(ode.linear_velocity(static_cast<Part>(i))) +
         r * p.inertia * r.transpose() * ode.angular_velocity(static_cast<Part>(i));
  }
  return l;
}

struct Flight {
  std::vector<double> from_bisector;  // TorsoFromBisector, every step
  double energy_error = 0;            // largest |E(t) - E(0)| over E(0)'s kinetic part
  double momentum_error = 0;          // largest |L(t) - L(0)| over |L(0)|
  double kinetic0 = 0;                // the launch's kinetic energy (unit: J)
};

Flight Fly(const WalkerSpec& spec, double rate, double seconds) {
  const BodyLayout layout = SpinningTorso(spec, rate);
  OdeWalker ode(layout, spec);
  ode.Collide();
  const double e0 = ode.Energy().Total(), k0 = ode.Energy().kinetic;
  const Eigen::Vector3d l0 = AngularMomentum(ode, layout);
  Flight f;
  f.kinetic0 = k0;
  for (int i = 0; i < static_cast<int>(seconds / spec.time_step); ++i) {
    EXPECT_FALSE(ode.Collide().any);
    ode.Step();
    f.from_bisector.push_back(ode.TorsoFromBisector());
    f.energy_error = std::max(f.energy_error, std::abs(ode.Energy().Total() - e0) / k0);
    f.momentum_error = std::max(f.momentum_error, (AngularMomentum(ode, layout) - l0).norm() / l0.norm());
  }
  return f;
}

/// Each part's inertia about the hip axis through the hip (unit: kg m^2), from the layout.
double AboutHipAxis(const BodyLayout& layout, Part part) {
  const PartLayout& p = layout.part(part);
  const Eigen::Vector3d& a = layout.hip_axis;
  return a.dot(p.frame * p.inertia * p.frame.transpose() * a) +
         p.mass * a.cross(p.Com() - layout.hip_point[0]).squaredNorm();
}

/// 1 / I of the torso-against-legs mode in free fall (unit: kg^-1 m^-2): the torso (inertia I_t
/// about its centre, on the axle) against the legs (mass m_L, centre r below the hip), whose hip
/// moves so that the body's centre of mass stays put: the legs turn with the reduced inertia
/// I_L' = I_L,hip - m_L^2 r^2 / (M + m_L). The motion in the difference of the two angles is
/// exactly linear.
double FreeModeInverseInertia(const WalkerSpec& spec) {
  const BodyLayout layout = LayOutBody(spec);
  const double i_t = AboutHipAxis(layout, Part::kTorso);
  double i_legs = 0, m_legs = 0;
  Eigen::Vector3d legs_com = Eigen::Vector3d::Zero();
  for (Part p : {Part::kUpperLeft, Part::kLowerLeft, Part::kUpperRight, Part::kLowerRight}) {
    i_legs += AboutHipAxis(layout, p);
    m_legs += layout.part(p).mass;
    legs_com += layout.part(p).mass * layout.part(p).Com();
  }
  legs_com /= m_legs;
  const double r2 = layout.hip_axis.cross(legs_com - layout.hip_point[0]).squaredNorm();
  const double reduced = i_legs - m_legs * m_legs * r2 / (spec.torso_mass + m_legs);
  return 1 / i_t + 1 / reduced;
}

TEST(TorsoSpring, InFreeFallTheTorsoAndTheLegsOscillateAtTheTwoBodyFrequency) {
  // omega^2 = k / I of the mode (FreeModeInverseInertia).
  const double k = 20.0;
  const WalkerSpec spec = FloatingSpec(k, 0.0);
  const double expected = 2 * std::numbers::pi / std::sqrt(k * FreeModeInverseInertia(spec));
  const Flight f = Fly(spec, 0.5, 3.0);
  const double period = MeasuredPeriod(f.from_bisector, spec.time_step);
  // omega h = 0.037: symplectic Euler's period error is of order (omega h)^2 / 24 = 6e-5.
  EXPECT_NEAR(period / expected, 1.0, 2e-3) << "period " << period << " s, closed form " << expected << " s";
}

TEST(TorsoSpring, ItsDamperDecaysTheModeAtCOverTwoI) {
  // The damper c on the same mode: the amplitude decays as exp(-c t / (2 I)). Would fail were the
  // damper left out, of the wrong sign, or taken on the torso's own spin.
  WalkerSpec spec = FloatingSpec(20.0, 0.0);
  spec.torso_damping = 0.05;
  const Flight f = Fly(spec, 0.5, 3.0);
  std::vector<std::pair<double, double>> peaks;  // (time, |d|) at each local maximum of |d|
  for (std::size_t i = 1; i + 1 < f.from_bisector.size(); ++i) {
    const double a = std::abs(f.from_bisector[i - 1]), b = std::abs(f.from_bisector[i]), c = std::abs(f.from_bisector[i + 1]);
    if (b > a && b >= c) peaks.emplace_back((i + 1) * spec.time_step, b);
  }
  ASSERT_GE(peaks.size(), 10u);
  const double rate = std::log(peaks.front().second / peaks.back().second) / (peaks.back().first - peaks.front().first);
  const double expected = spec.torso_damping * FreeModeInverseInertia(spec) / 2;
  // Peaks are sampled at the step: 1 ms in a 0.17 s period, a few parts in 1e4 of each peak.
  EXPECT_NEAR(rate / expected, 1.0, 0.02) << "decay " << rate << " s^-1, closed form " << expected << " s^-1";
}

TEST(TorsoSpring, ItsTorquesAreInternalAndItsEnergyIsCounted) {
  // The torso 0.1 m above the axle, so that the torso's turn moves its centre too.
  const Flight f = Fly(FloatingSpec(20.0, 0.1), 0.5, 3.0);
  double amplitude = 0;
  for (double d : f.from_bisector) amplitude = std::max(amplitude, std::abs(d));
  EXPECT_GT(amplitude, 0.01);  // the spring was worked
  // Torques of -tau/2 on each leg against tau on the torso sum to zero: torques that do not (-tau
  // on each leg, say) turn the body by the spring's impulse, of the order of the momentum itself.
  // Measured 4.7e-8, where the same flight without the spring gives 1.5e-8: ODE's own step.
  EXPECT_LT(f.momentum_error, 1e-6);
  // The kinetic energy that goes into the spring comes back: symplectic Euler's energy error is
  // bounded, of order omega h = 0.02 of the oscillation's energy, not a drift (measured 0.0052).
  // An uncounted spring energy would show the whole exchange; a torque of the wrong sign, or the
  // implicit form's damping of 2 pi omega h a period (measured 0.28 with theta = 1), would not
  // return it.
  EXPECT_LT(f.energy_error, 0.05);
}

TEST(TorsoSpring, LegsScissoringAboutTheTorsoLeaveItAlone) {
  // The legs split symmetrically about a still torso: their bisector does not move, so the spring
  // is never worked and the torso does not turn. Would fail were the split's half in
  // TorsoFromBisector of the wrong sign or size, which these legs' antiphase alone would show.
  WalkerSpec spec = FloatingSpec(20.0, 0.0);
  spec.split_rate0 = 2.0;
  const Flight f = Fly(spec, 0.0, 1.0);
  for (double d : f.from_bisector) ASSERT_LT(std::abs(d), 1e-9);
}

TEST(TorsoSpring, AStiffSpringOnALightTorsoStaysStable) {
  // A 1 kg cube of 3 cm: k h^2 / I = 7 in the spring's mode, past an explicit torque's limit of 4
  // (omega h = 2), where the explicit torque grows the deflection about 4.5-fold a step. Held, the
  // spring can store no more than the launch's kinetic energy: k d^2 / 2 <= E_kin.
  WalkerSpec spec = FloatingSpec(1000.0, 0.0);
  spec.torso_mass = 1.0;
  spec.torso_side = 0.03;
  const Flight f = Fly(spec, 0.5, 1.0);
  const double bound = std::sqrt(2 * f.kinetic0 / spec.torso_stiffness);
  for (double d : f.from_bisector) ASSERT_LT(std::abs(d), bound);
  EXPECT_LT(f.momentum_error, 1e-6);
}

TEST(TorsoSpring, TheTorsoHeightLiftsTheTorsosCentreAlongTheTorso) {
  const WalkerSpec flat = FloatingSpec(0.0, 0.0);
  const WalkerSpec raised = FloatingSpec(0.0, 0.12);
  const BodyLayout a = LayOutBody(flat), b = LayOutBody(raised);
  // Upright, the legs set the lowest point, so the hip stays where it was and the torso rises.
  EXPECT_NEAR((b.part(Part::kTorso).Com() - b.hip_point[0]).z() - (a.part(Part::kTorso).Com() - a.hip_point[0]).z(),
              0.12, 1e-12);
  EXPECT_NEAR(b.hip_point[0].z(), a.hip_point[0].z(), 1e-12);
  // Point masses put the torso's mass there too.
  WalkerSpec point = raised;
  point.point_masses = true;
  const BodyLayout c = LayOutBody(point);
  EXPECT_NEAR((c.part(Part::kTorso).Com() - c.hip_point[0]).z(), (b.part(Part::kTorso).Com() - b.hip_point[0]).z(),
              1e-12);
}

TEST(TorsoSpring, TheWalkersPositionIsItsHipNotItsRaisedTorso) {
  // The snapshot's hip, which the distance, the hip height, the gait's speed and the leg-above-torso
  // rule read, is where the legs turn: the midpoint of the two upper legs' hip points, each found
  // from its own leg's pose. The torso's centre, 0.15 m above, would be off by that.
  WalkerSpec spec = testing_support::ReferenceSpec();
  spec.torso_stiffness = 30;
  spec.torso_height = 0.15;
  const BodyLayout layout = LayOutBody(spec);
  Simulation sim(spec, testing_support::ReferenceConfig().simulation);
  for (int i = 0; i < 700 && sim.alive(); ++i) sim.Step();
  ASSERT_GT(sim.time(), 0.5);
  Eigen::Vector3d hip = Eigen::Vector3d::Zero(), velocity = Eigen::Vector3d::Zero();
  const OdeBodiesState bodies = sim.bodies();
  for (int f = 0; f < 2; ++f) {
    const Part leg = f == 0 ? Part::kUpperLeft : Part::kUpperRight;
    const PartLayout& at_launch = layout.part(leg);
    const Eigen::Vector3d local = at_launch.frame.transpose() * (layout.hip_point[f] - at_launch.Com());
    const auto& b = bodies.bodies[static_cast<int>(leg)];
    const Eigen::Quaterniond q(b.quaternion[0], b.quaternion[1], b.quaternion[2], b.quaternion[3]);
    const Eigen::Vector3d arm = q.normalized() * local;
    hip += 0.5 * (Eigen::Vector3d(b.position.data()) + arm);
    velocity += 0.5 * (Eigen::Vector3d(b.linear_velocity.data()) + Eigen::Vector3d(b.angular_velocity.data()).cross(arm));
  }
  // ODE's joint drift: micrometres, and the velocity its error correction adds.
  EXPECT_LT((sim.snapshot().hip - hip).norm(), 1e-5);
  EXPECT_LT((sim.snapshot().hip_velocity - velocity).norm(), 1e-3);
  EXPECT_GT((sim.snapshot().torso.position - hip).norm(), 0.14);
  // The bisecting spring's energy is the snapshot's too (spring_energy_share reads it), and a part
  // of the elastic energy beside the leg and hip springs' (the rest is the contacts').
  const StepSnapshot& s = sim.snapshot();
  EXPECT_GT(s.torso_spring_energy, 1e-6);
  EXPECT_LE(s.leg_spring_energy + s.hip_spring_energy + s.torso_spring_energy, s.energy.elastic + 1e-12);
}

}  // namespace
}  // namespace pdw
