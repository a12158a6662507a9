// The implicit spring-dampers against their closed forms: a mass on the leg spring and a rod on the
// hip spring oscillate at sqrt(k/m) and sqrt(kappa/I).

#include "sim/springs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "sim/ode_support.hpp"
#include "support/signals.hpp"

namespace pdw {
namespace {

constexpr double kStep = 0.001;

using testing_support::MeasuredPeriod;

struct World {
  OdeWorld world;
  World() {
    EnsureOdeForThisThread();
    dWorldSetGravity(world.get(), 0, 0, 0);
    dWorldSetCFM(world.get(), 1e-10);
  }
};

double LegSpringPeriod(double k, double m, double x0, double compression_max, std::vector<double>* trace) {
  World w;
  dBodyID b = dBodyCreate(w.world.get());
  dMass mass;
  dMassSetSphereTotal(&mass, m, 0.05);
  dBodySetMass(b, &mass);
  dJointID j = dJointCreateSlider(w.world.get(), nullptr);
  dJointAttach(j, b, nullptr);
  dJointSetSliderAxis(j, 0, 0, 1);
  SliderSpring spring(j, k, 0.0, compression_max, 0.01, kStep);
  dBodySetPosition(b, 0, 0, x0);  // displaced from the rest length
  std::vector<double> x;
  for (int i = 0; i < 3000; ++i) {
    spring.BeforeStep();
    dWorldStep(w.world.get(), kStep);
    x.push_back(spring.Extension());
  }
  if (trace) *trace = x;
  return MeasuredPeriod(x, kStep);
}

TEST(SliderSpring, OscillatesAtSqrtKOverM) {
  // Residual observed: 0.03% (k = 2000 N/m, m = 0.5 kg, omega h = 0.063). Tolerance: the 2%.
  const double k = 2000.0, m = 0.5;
  const double expected = 2 * std::numbers::pi / std::sqrt(k / m);
  const double period = LegSpringPeriod(k, m, -0.02, 0.1, nullptr);
  EXPECT_NEAR(period / expected, 1.0, 0.02) << "period " << period << " s, expected " << expected << " s";
}

TEST(SliderSpring, StaysStableWhenStiffForTheStep) {
  // k h^2 / m = 2: an explicit spring force at this step would diverge; the implicit one must not.
  std::vector<double> x;
  LegSpringPeriod(1.0e6, 0.5, -0.01, 0.1, &x);
  for (double v : x) ASSERT_LE(std::abs(v), 0.0101);
}

TEST(SliderSpring, TravelIsLimited) {
  // Released from far beyond the compression limit, the stop pushes it back inside and holds it there.
  std::vector<double> x;
  LegSpringPeriod(100.0, 1.0, -0.2, 0.05, &x);
  for (std::size_t i = 200; i < x.size(); ++i) ASSERT_GE(x[i], -0.0501) << "at step " << i;
}

TEST(HingeSpring, OscillatesAtSqrtKappaOverI) {
  // Residual observed: under 0.1%. Tolerance 2%.
  World w;
  dBodyID rod = dBodyCreate(w.world.get());
  dMass mass;
  dMassSetCapsuleTotal(&mass, 1.0, 3, 0.02, 0.8);  // a 0.8 m leg of 1 kg, turning about its centre
  dBodySetMass(rod, &mass);
  const double inertia = mass.I[4 * 1 + 1];
  dJointID hinge = dJointCreateHinge(w.world.get(), nullptr);
  dJointAttach(hinge, rod, nullptr);
  dJointSetHingeAnchor(hinge, 0, 0, 0);
  dJointSetHingeAxis(hinge, 0, 1, 0);
  const double kappa = 5.0;  // N m/rad
  SetHingeSpring(hinge, kappa, 0.0, 0.0, kStep);
  dMatrix3 r;
  dRFromAxisAndAngle(r, 0, 1, 0, 0.3);
  dBodySetRotation(rod, r);
  std::vector<double> a;
  for (int i = 0; i < 5000; ++i) {
    dWorldStep(w.world.get(), kStep);
    a.push_back(dJointGetHingeAngle(hinge));
  }
  const double expected = 2 * std::numbers::pi / std::sqrt(kappa / inertia);
  EXPECT_NEAR(MeasuredPeriod(a, kStep) / expected, 1.0, 0.02);
  // Symmetric about the rest angle: the swing reaches -0.3 rad on the other side (to the implicit
  // integrator's small numerical damping).
  double lowest = 0;
  for (double v : a) lowest = std::min(lowest, v);
  EXPECT_NEAR(lowest, -0.3, 0.01);
}

}  // namespace
}  // namespace pdw
