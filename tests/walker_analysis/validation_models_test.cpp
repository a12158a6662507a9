// `pdw analyze`'s library on the two published passive walkers (configs/validation/,
// docs/validation.md): the planar section has the coordinates the planar body moves in, and the
// analysis finds the compass gait's period-1 gait at 3 degrees and the simplest walker's at 0.009
// rad. NOTE: their multipliers (Garcia's -0.191 +- 0.556i) are not held yet: the map's Jacobian is
// not to be trusted (docs/validation.md, "pdw analyze").

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "sim/sim_fixtures.hpp"
#include "validation/published_values.hpp"
#include "validation/reference_models.hpp"
#include "walker_analysis/walker_analysis.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace pdw {
namespace {

struct Model {
  Config config;
  Genome genome;
};

/// A validation model, with a shorter life unless `max_time` is 0: the gait has settled long before (the simplest walker in
/// about ten steps, 12 s), and every second of life is simulated three times by the analysis.
Model LoadModel(const std::string& name, double max_time) {
  Model m;
  m.config = LoadConfig(testing_support::SourcePath("configs/validation/" + name + ".yaml"));
  m.genome = LoadGenome(testing_support::SourcePath("configs/validation/" + name + ".json"), m.config);
  if (max_time > 0) m.config.simulation.max_time = max_time;
  return m;
}

/// The options the validation target uses (docs/validation.md, "pdw analyze"): the soft heel
/// strike's rebound makes these maps noisy at 2e-5 (Newton's line search stalled at a residual of
/// 1.8e-5 on the compass), so the orbit is found to 1e-4 with a 1e-2 step.
WalkerAnalysisOptions ValidationOptions() {
  WalkerAnalysisOptions o;
  o.robustness = false;
  o.periods = {1};
  o.tolerance = 1e-4;
  o.relative_step = 1e-2;
  o.fallback_steps = {};
  return o;
}

TEST(WalkerSection, APlanarRigidLeggedBodyHasAPinnedSectionOfThree) {
  const Model m = LoadModel("compass_gait", 6);
  const auto map = WalkerStrideMap::FromLife(SpecFor(m.genome, m.config), m.config.simulation, -2);
  ASSERT_TRUE(map);
  const WalkerSection& s = map->section();
  // The split and the two rates; not the out-of-plane rotation and speed, not the locked sliders,
  // and not the pitch and the root's velocity, which the stance foot's contact fixes.
  EXPECT_TRUE(s.pinned());
  EXPECT_EQ(s.Names(), (std::vector<std::string>{"inter_leg_angle", "leg_wy", "inter_leg_rate"}));
  EXPECT_EQ(s.IndexOf(WalkerSection::kInterLegAngle), 0);
  EXPECT_EQ(s.IndexOf(WalkerSection::kLegVy), -1);
  EXPECT_EQ(s.IndexOf(WalkerSection::kLegVx), -1);
  const Foot a = s.foot(), b = Other(a);
  const Eigen::VectorXd x = map->base_state();
  const OdeBodiesState lifted = s.Lift(x, 0.0, 0.0);
  // Lift and Reduce invert each other on the kept coordinates, and the lifted body is in the plane.
  EXPECT_LT((s.Reduce(lifted) - x).cwiseAbs().maxCoeff(), 1e-12);
  for (const auto& body : lifted.bodies) {
    EXPECT_NEAR(body.linear_velocity[1], 0.0, 1e-12);
    EXPECT_NEAR(body.angular_velocity[0], 0.0, 1e-12);
    EXPECT_NEAR(body.angular_velocity[2], 0.0, 1e-12);
  }
  // Whatever the split and the rates: foot A a nanometre up, the stance foot B as deep as at the
  // first crossing (a fixed pitch would lift it 5 mm or press it in for a split 0.02 wider), and
  // B's contact point at rest (the root's velocity kept, it would move at the rates' change).
  Eigen::VectorXd wide = x;
  wide(0) += 0.02;
  wide(1) += 0.05;
  wide(2) -= 0.05;
  const OdeBodiesState moved = s.Lift(wide, 0.0, 0.0);
  EXPECT_LT((s.Reduce(moved) - wide).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(s.FootHeight(moved, a), WalkerSection::kLiftClearance, 1e-12);
  EXPECT_NEAR(s.FootHeight(moved, b) - s.FootHeight(moved, a), s.FootHeight(lifted, b) - s.FootHeight(lifted, a), 1e-13);
  EXPECT_LT(std::abs(s.FootHeight(lifted, b)), 1e-4);
  for (const OdeBodiesState* state : {&lifted, &moved}) {
    Eigen::Vector3d point, velocity;
    s.FootPoint(*state, b, &point, &velocity);
    EXPECT_LT(velocity.norm(), 1e-12);
  }
  // A push down the slope at the section raises the stance leg's rate and keeps the swing leg's.
  const Eigen::VectorXd push = s.PushDirection(WalkerSection::kLegVx);
  ASSERT_EQ(push.size(), 3);
  const OdeBodiesState pushed = s.Lift(x + 0.01 * push, 0.0, 0.0);
  const int swing_lower = static_cast<int>(a == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight);
  const int stance_lower = static_cast<int>(b == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight);
  const WalkerSpec spec = SpecFor(m.genome, m.config);
  const double rate = std::sqrt(spec.gravity / spec.LegLength());
  EXPECT_NEAR(pushed.bodies[stance_lower].angular_velocity[1] - lifted.bodies[stance_lower].angular_velocity[1],
              0.01 * rate, 1e-12);
  EXPECT_NEAR(pushed.bodies[swing_lower].angular_velocity[1], lifted.bodies[swing_lower].angular_velocity[1], 1e-12);
  EXPECT_EQ(s.PushDirection(WalkerSection::kLegVy).size(), 0);
}

TEST(WalkerSection, TheReferenceWalkerKeepsAllButTheTorsosSymmetry) {
  const auto map =
      WalkerStrideMap::FromLife(testing_support::ReferenceSpec(), testing_support::ReferenceConfig().simulation, 1);
  ASSERT_TRUE(map);
  // Its torso is free on its axle: the torso's hinge angle and rate are the two left out.
  EXPECT_EQ(map->section().size(), WalkerSection::kFullSize - 2);
  EXPECT_EQ(map->section().IndexOf(WalkerSection::kTorsoAngle), -1);
  EXPECT_EQ(map->section().IndexOf(WalkerSection::kTorsoRate), -1);
  EXPECT_EQ(map->section().IndexOf(WalkerSection::kInterLegAngle), WalkerSection::kInterLegAngle);
}

TEST(WalkerSection, APushOnAPinnedSectionKeepsTheSprungTorsosSpin) {
  // The compass with its torso on a bisecting spring (as below): a push at the section turns the
  // stance leg faster; the torso, whose rate is a coordinate relative to the left leg, keeps its
  // own spin whichever leg stands.
  Model m = LoadModel("compass_gait", 6);
  m.config.body.torso_spring_stiffness = 1;
  m.config.body.torso_spring_damping = 2e-3;
  const WalkerSpec spec = SpecFor(m.genome, m.config);
  const auto map = WalkerStrideMap::FromLife(spec, m.config.simulation, -2);
  ASSERT_TRUE(map);
  const OdeBodiesState reference = map->section().Lift(map->base_state(), 0.0, 0.0);
  const double rate = std::sqrt(spec.gravity / spec.LegLength());
  const int torso = static_cast<int>(Part::kTorso);
  for (Foot a : {Foot::kLeft, Foot::kRight}) {
    const WalkerSection s(spec, a, reference);
    ASSERT_EQ(s.size(), 5);
    const Eigen::VectorXd x = s.Reduce(reference);
    const OdeBodiesState lifted = s.Lift(x, 0.0, 0.0);
    const OdeBodiesState pushed = s.Lift(x + 0.01 * s.PushDirection(WalkerSection::kLegVx), 0.0, 0.0);
    const int stance_lower = static_cast<int>(a == Foot::kLeft ? Part::kLowerRight : Part::kLowerLeft);
    EXPECT_NEAR(pushed.bodies[stance_lower].angular_velocity[1] - lifted.bodies[stance_lower].angular_velocity[1],
                0.01 * rate, 1e-12);
    EXPECT_NEAR(pushed.bodies[torso].angular_velocity[1], lifted.bodies[torso].angular_velocity[1], 1e-12);
  }
}

TEST(ValidationModels, TheCompassGaitHasAPeriodOneGaitAtThreeDegrees) {
  // NOTE: the config's own life (30 s), as `pdw analyze` and the validation target run it: from the
  // base touchdown of a 16-s life Newton's line search stalled at 1.5e-4, above the tolerance (the
  // map's noise, docs/validation.md).
  const Model m = LoadModel("compass_gait", 0);
  const WalkerAnalysis a = AnalyzeWalker(m.genome, m.config, ValidationOptions());
  ASSERT_TRUE(a.fixed_point.converged) << a.verdict;
  EXPECT_EQ(a.fixed_point.period, 1);
  EXPECT_LE(a.fixed_point.residual, 1e-4);
  // Goswami et al.'s gait at 3 degrees: the legs 0.2187 + 0.3234 = 0.5421 rad apart at the strike.
  // Measured 0.54265 (the 1 mm round foot's roll, docs/validation.md); bound ten times the difference.
  EXPECT_NEAR(std::abs(a.fixed_point.state(a.stride_variable)), 0.2187 + 0.3234, 5e-3);
  EXPECT_EQ(a.evaluation.gait.gait, GaitClass::kWalk);
  // NOTE: not held: its multipliers (docs/validation.md, "pdw analyze": they change with the
  // difference step; the map is noisy at 1e-5).
}

TEST(ValidationModels, ACompassWithItsTorsoOnTheLegsBisectorWalksTheCompassGait) {
  // The compass's hip mass is its torso, a point on the axle; a bisecting hip spring (1 N m/rad,
  // critically damped on its 1e-6 kg m^2: 2 sqrt(k I) = 2e-3 N m s/rad) holds it at the legs' mean
  // angle. It has no inertia to speak of, so the legs walk Goswami et al.'s gait, and the torso
  // rides on the bisector: the section's torso coordinates are half the split's. Its own mode
  // decays at c / (2 I) = 1000 s^-1, gone within a step: multipliers near 0.
  Model m = LoadModel("compass_gait", 6);
  m.config.body.torso_spring_stiffness = 1;
  m.config.body.torso_spring_damping = 2e-3;
  const WalkerAnalysis a = AnalyzeWalker(m.genome, m.config, ValidationOptions());
  ASSERT_TRUE(a.fixed_point.converged) << a.verdict;
  EXPECT_EQ(a.fixed_point.period, 1);
  const auto names = a.coordinates;
  ASSERT_EQ(names, (std::vector<std::string>{"inter_leg_angle", "leg_wy", "inter_leg_rate", "torso_angle", "torso_rate"}));
  const Eigen::VectorXd& x = a.fixed_point.state;
  // As the free compass above (measured 0.54272, the free compass's 0.54273).
  EXPECT_NEAR(std::abs(x(0)), 0.2187 + 0.3234, 5e-3);
  // The torso's hinge angle is measured from the launch, at which the split was split0; measured
  // -0.53317 against -0.53318, and 0.049470 against 0.049455.
  const double split0 = SpecFor(m.genome, m.config).split0;
  EXPECT_NEAR(x(3), 0.5 * (x(0) - split0), 1e-4);
  EXPECT_NEAR(x(4), 0.5 * x(2), 1e-4);
  // The legs' multipliers are the compass's (not held, as above); the torso's are far inside.
  ASSERT_EQ(a.floquet.multipliers.size(), 5u);
  EXPECT_TRUE(a.floquet.stable);
  EXPECT_LT(a.floquet.max_abs, 1.0);
  std::vector<double> sizes;
  for (const auto& mu : a.floquet.multipliers) sizes.push_back(std::abs(mu));
  std::sort(sizes.begin(), sizes.end());
  EXPECT_LT(sizes[1], 1e-3);  // measured 1.4e-11 and 5.8e-8
  EXPECT_GT(sizes[2], 1e-2);  // the compass's smallest, 0.02
  EXPECT_EQ(a.evaluation.gait.gait, GaitClass::kWalk);
}

TEST(ValidationModels, TheSimplestWalkerHasAPeriodOneGait) {
  // The pinned section finds Garcia et al.'s period-1 gait at 0.009 rad; the 6-coordinate section
  // before found a "period-2" orbit (split 0.4011) with a multiplier of -1.84.
  const Model m = LoadModel("simplest_walker", 0);
  WalkerAnalysisOptions o = ValidationOptions();
  o.periods = {1, 2};
  o.relative_step = 1e-3;
  const WalkerAnalysis a = AnalyzeWalker(m.genome, m.config, o);
  ASSERT_TRUE(a.fixed_point.converged) << a.verdict;
  EXPECT_EQ(a.fixed_point.period, 1);
  EXPECT_LE(a.fixed_point.residual, 1e-4);
  // 2 theta* = 0.40062 rad (Garcia et al. 1998, Table 1); measured 0.40110 (the 1 mm foot's roll);
  // bound ten times the difference.
  EXPECT_NEAR(std::abs(a.fixed_point.state(a.stride_variable)), 2 * 0.20031090049483, 5e-3);
  EXPECT_EQ(a.evaluation.gait.gait, GaitClass::kWalk);
  // NOTE: not held: Garcia's multipliers -0.191 +- 0.556i; the Jacobian of this map is not yet good
  // enough to read them (docs/validation.md, "pdw analyze").
}

/// The stride (two steps) multipliers of the reference integration's simplest walker (beta = 1e-3,
/// pdw's model), at its settled gait: the squares of the step map's, computed as
/// ReferenceModels.GarciasMultipliersFromTheReferenceMap does.
std::vector<std::complex<double>> ReferenceStrideMultipliers() {
  using namespace validation;
  const CompassModel model = SimplestWalker(1e-3, kSimplestWalker.slope);
  CompassState x = SimplestWalkerState(model, kSimplestWalker);
  for (int k = 0; k < 200; ++k) x = Step(model, x)->next;
  Eigen::Matrix4d j;
  const double h = 1e-6;
  for (int c = 0; c < 4; ++c) {
    CompassState up = x, down = x;
    up[c] += h;
    down[c] -= h;
    const CompassState a = Step(model, up)->next, b = Step(model, down)->next;
    for (int r = 0; r < 4; ++r) j(r, c) = (a[r] - b[r]) / (2 * h);
  }
  const Eigen::Vector4cd ev = (j * j).eigenvalues();
  std::vector<std::complex<double>> out(ev.data(), ev.data() + 4);
  std::sort(out.begin(), out.end(), [](auto p, auto q) { return std::abs(p) > std::abs(q); });
  return out;
}

TEST(ValidationModels, TheSimplestWalkersStrideMultipliersAtATenthOfTheTimeStep) {
  // Garcia et al.'s stable gait at 0.009 rad returns with the step multipliers -0.191 +- 0.556i, so
  // the stride (foot A to foot A, two steps) with their squares, -0.2748 +- 0.2120i; the reference
  // integration of pdw's model (beta = 1e-3) gives -0.2581 +- 0.2143i. At 0.01 ms (the config
  // simplest_walker_fine.yaml) pdw's map is quiet enough to read them (docs/validation.md).
  const std::vector<std::complex<double>> reference = ReferenceStrideMultipliers();
  ASSERT_GT(std::abs(reference[0].imag()), 0.1);
  Model m;
  m.config = LoadConfig(testing_support::SourcePath("configs/validation/simplest_walker_fine.yaml"));
  m.genome = LoadGenome(testing_support::SourcePath("configs/validation/simplest_walker.json"), m.config);
  WalkerAnalysisOptions o = ValidationOptions();
  o.tolerance = 1e-5;
  o.relative_step = 3e-4;
  const WalkerAnalysis a = AnalyzeWalker(m.genome, m.config, o);
  ASSERT_TRUE(a.fixed_point.converged) << a.verdict;
  EXPECT_EQ(a.fixed_point.period, 1);
  EXPECT_NEAR(std::abs(a.fixed_point.state(a.stride_variable)), 2 * validation::kSimplestWalker.theta, 5e-3);
  ASSERT_EQ(a.floquet.multipliers.size(), 3u);
  // The dominant pair is complex, as the model's, and is the model's to kTolerance. NOTE: the
  // tolerance is the noise's, not ten times a residual: ODE's heel strike is a 1-ms soft contact
  // and the map is still noisy at about 1e-6 here, so the estimate moves with the difference step
  // (measured with a 15-s life: -0.2483 +- 0.2019i at 3e-4, -0.2550 +- 0.2581i at 1e-4).
  constexpr double kTolerance = 0.03;
  const std::complex<double> pair = a.floquet.multipliers[0];
  EXPECT_GT(std::abs(pair.imag()), 0.1);
  EXPECT_NEAR(pair.real(), reference[0].real(), kTolerance);
  EXPECT_NEAR(std::abs(pair.imag()), std::abs(reference[0].imag()), kTolerance);
  EXPECT_LT(std::abs(a.floquet.multipliers[2]), 0.05);  // the swing leg's state, overwritten at the strike
  EXPECT_TRUE(a.floquet.stable);
}

}  // namespace
}  // namespace pdw
