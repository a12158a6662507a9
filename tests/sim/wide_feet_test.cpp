// Wide feet (body.foot_width): a capsule along the hip axis in place of each sphere foot. Tested
// by what a foot's shape decides: where the body rests, its mass, and whether it can stand.
#include <gtest/gtest.h>

#include <ode/mass.h>

#include <cmath>

#include "core/config.hpp"
#include "core/input_error.hpp"
#include "sim/body_layout.hpp"
#include "sim/ode_support.hpp"
#include "sim/simulation.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using testing_support::ReferenceSpec;

WalkerSpec WithWideFeet(WalkerSpec s, double width) {
  s.foot_width = width;
  return s;
}

TEST(WideFeet, LieAlongTheHipAxisAndRestWhereTheSpheresRested) {
  WalkerSpec sphere = ReferenceSpec();
  sphere.roll0 = 0.0;  // a lean tilts a wide foot, and its lower end, not a sphere
  const WalkerSpec wide = WithWideFeet(sphere, 0.2);
  const BodyLayout a = LayOutBody(sphere), b = LayOutBody(wide);
  for (Part p : {Part::kLowerLeft, Part::kLowerRight}) {
    const PieceLayout& foot = b.part(p).pieces.back();
    ASSERT_EQ(foot.role, GeomRole::kFoot);
    EXPECT_EQ(foot.shape, GeomInfo::Shape::kCapsule);
    EXPECT_EQ(foot.size, Vector3d(sphere.foot_radius, 0.2, 0));
    // The capsule's axis, its local z, is the hip axis in the slope frame.
    const Vector3d axis = b.part(p).frame * foot.rotation * Vector3d::UnitZ();
    EXPECT_NEAR(axis.dot(b.hip_axis), 1.0, 1e-15);
  }
  // Fore and aft a wide foot is the sphere's circle, so the body rests at the same height; a foot
  // turned any other way (its axis along the leg) would lift the body by half its length.
  EXPECT_NEAR(b.hip_point[0].z(), a.hip_point[0].z(), 1e-12);
  EXPECT_NEAR(b.LowestPoint(), sphere.drop_height, 1e-15);
}

TEST(WideFeet, CarryACapsulesInertiaAboutTheHipAxis) {
  // The lower leg's inertia is the shank's plus ODE's capsule along y (direction 2), moved to the
  // part's centre of mass: built here without the layout's rotation, so a foot capsule left along
  // the leg (z) or turned onto x would differ.
  const WalkerSpec s = WithWideFeet(ReferenceSpec(), 0.25);
  const BodyLayout layout = LayOutBody(s);
  const PartLayout& low = layout.part(Part::kLowerLeft);
  dMass total, m;
  dMassSetZero(&total);
  const Vector3d shank(0, 0, -s.upper.length - 0.5 * s.lower.length);
  const Vector3d foot(s.foot_forward, 0, -s.upper.length - s.lower.length - s.foot_drop);
  dMassSetCapsuleTotal(&m, s.lower.mass, 3, s.lower.radius, s.lower.length);
  dMassTranslate(&m, shank.x() - low.com_local.x(), 0, shank.z() - low.com_local.z());
  dMassAdd(&total, &m);
  dMassSetCapsuleTotal(&m, s.foot_mass, 2, s.foot_radius, 0.25);
  dMassTranslate(&m, foot.x() - low.com_local.x(), 0, foot.z() - low.com_local.z());
  dMassAdd(&total, &m);
  const Matrix3d expected = Matrix3FromOde(total.I);
  EXPECT_NEAR(low.mass, s.lower.mass + s.foot_mass, 1e-15);
  EXPECT_LT((low.inertia - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.norm());
}

/// The body standing on a level floor with its legs split fore and aft, leaning 3 degrees to its
/// right, at rest; returns its torso's roll after 2 s (rad) and how its life ended.
std::pair<double, DeathReason> StandSplitAndLeaning(double foot_width) {
  WalkerSpec s = WithWideFeet(ReferenceSpec(), foot_width);
  s.slope = 0.0;
  s.speed0 = 0.0;
  s.split_rate0 = 0.0;
  s.pitch0 = 0.0;
  s.split0 = 0.5;
  s.roll0 = 3.0 * std::numbers::pi / 180.0;
  s.hip_stiffness = 0.0;  // nothing closes the split: the legs stand as an A-frame
  SimulationDef def;
  def.max_time = 2.0;
  def.stall_time = 0.0;
  Simulation sim(s, def);
  sim.Run();
  const Vector3d side = sim.pose(Part::kTorso).rotation * Vector3d::UnitY();
  return {std::asin(-side.z()), sim.death()};
}

TEST(WideFeet, StandWhereSphereFeetTipOver) {
  // On two sphere feet the body stands on two points, one ahead on the left and one behind on the
  // right: the line between them passes under the centre of mass, and a lean tips it over that line
  // onto its side. Wide feet as long as the hips are wide stand on two lines whose ends span twice
  // the hips, a base that the centre of mass stays over, and the lean stays small.
  const double hip = ReferenceSpec().hip_width;
  const auto [sphere_roll, sphere_end] = StandSplitAndLeaning(0.0);
  EXPECT_NE(sphere_end, DeathReason::kTimeout) << "sphere feet: roll " << sphere_roll;
  const auto [wide_roll, wide_end] = StandSplitAndLeaning(hip);
  EXPECT_EQ(wide_end, DeathReason::kTimeout) << "wide feet: roll " << wide_roll;
  EXPECT_LT(std::abs(wide_roll), 5.0 * std::numbers::pi / 180.0);
}

TEST(WideFeet, AreAKeyOfTheConfigThatNeedsFeet) {
  const auto error_of = [](const std::string& yaml) -> std::string {
    try {
      ParseConfig(yaml, "feet.yaml");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("world: {feet: false}\nbody: {foot_width: 0.2}\n"),
            "feet.yaml:2: body.foot_width: 0.2, but world.feet is false (no feet to widen); "
            "set feet to true or foot_width to 0");
  EXPECT_EQ(error_of("body: {foot_width: 1.5}\n"), "feet.yaml:1: body.foot_width: 1.5 is out of range [0, 1] m");
  // A run's config.yaml leaves the key out at its default (the runs of earlier sessions resume)
  // and keeps it when set.
  Config c = ParseConfig("body: {foot_width: 0.2}\n", "feet.yaml");
  EXPECT_EQ(ParseConfig(ToYaml(c), "resolved.yaml").body.foot_width, 0.2);
  c.body.foot_width = 0.0;
  EXPECT_EQ(ToYaml(c).find("foot_width"), std::string::npos);
}

}  // namespace
}  // namespace pdw
