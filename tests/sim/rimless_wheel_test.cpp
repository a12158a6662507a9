// The contact model, with the settings the walker uses, on McGeer's rimless wheel. With N spokes of
// length l, alpha = pi/N, slope gamma and a hub of radius of gyration rho l:
//   eta = (cos 2 alpha + rho^2)/(1 + rho^2), k' = 4 (g/l) sin(alpha) sin(gamma)/(1 + rho^2),
//   omega+ = eta sqrt(k'/(1 - eta^2)), stride multiplier eta^2.
// For N = 8, gamma = 0.08 rad, l = 1 m, rho = 0.3: omega+ = 1.12499 rad/s, mean speed 0.83443 m/s.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/config.hpp"
#include "sim/ode_support.hpp"

namespace pdw {
namespace {

struct RimlessWheel {
  static constexpr int kSpokes = 8;
  static constexpr double kLength = 1.0, kRho = 0.3, kSlope = 0.08, kTip = 0.001;
  double mean_speed = 0;
};

RimlessWheel Roll(double seconds) {
  EnsureOdeForThisThread();
  const WorldDef world;  // the walker's contact settings
  const double g = world.gravity;
  OdeWorld w;
  // The wheel rolls in the x-y plane on the line y = 0 (a plane with normal +y); Plane2D keeps it there.
  dWorldSetGravity(w.get(), g * std::sin(RimlessWheel::kSlope), -g * std::cos(RimlessWheel::kSlope), 0);
  dWorldSetCFM(w.get(), 1e-10);
  GeomPtr ground(dCreatePlane(nullptr, 0, 1, 0, 0));
  JointGroupPtr contacts(dJointGroupCreate(0));
  dBodyID hub = dBodyCreate(w.get());
  dMass m;
  const double mass = 1.0, inertia = mass * std::pow(RimlessWheel::kRho * RimlessWheel::kLength, 2);
  dMassSetParameters(&m, mass, 0, 0, 0, inertia, inertia, inertia, 0, 0, 0);
  dBodySetMass(hub, &m);
  const double alpha = std::numbers::pi / RimlessWheel::kSpokes;
  // Start just after an impact: the stance spoke's tip is ahead of the hub by alpha, and the hub
  // turns at the analytic fixed point omega+ about that tip.
  const double h0 = RimlessWheel::kLength * std::cos(alpha) + RimlessWheel::kTip;
  dBodySetPosition(hub, 0, h0, 0);
  dJointID planar = dJointCreatePlane2D(w.get(), nullptr);
  dJointAttach(planar, hub, nullptr);
  std::vector<GeomPtr> tips;
  for (int i = 0; i < RimlessWheel::kSpokes; ++i) {
    const double a = -std::numbers::pi / 2 + alpha + 2 * alpha * i;  // spoke 0 points down, ahead by alpha
    GeomPtr tip(dCreateSphere(nullptr, RimlessWheel::kTip));
    dGeomSetBody(tip.get(), hub);
    dGeomSetOffsetPosition(tip.get(), RimlessWheel::kLength * std::cos(a),
                           RimlessWheel::kLength * std::sin(a), 0);
    tips.push_back(std::move(tip));
  }
  const double omega_plus = 1.12499;
  // Rolling forward (+x) is a clockwise turn about +z.
  dBodySetAngularVel(hub, 0, 0, -omega_plus);
  const double l = RimlessWheel::kLength;
  dBodySetLinearVel(hub, omega_plus * l * std::cos(alpha), omega_plus * l * std::sin(alpha), 0);
  dSurfaceParameters surface = MakeSurface({world.friction, world.contact_stiffness, world.contact_damping, world.time_step});

  RimlessWheel r;
  const double h = world.time_step;
  const int n = static_cast<int>(seconds / h);
  const int settle = n / 4;
  double x_start = 0;
  for (int i = 0; i < n; ++i) {
    if (i == settle) x_start = dBodyGetPosition(hub)[0];
    dJointGroupEmpty(contacts.get());
    for (auto& tip : tips) {
      dContactGeom c[2];
      const int k = dCollide(tip.get(), ground.get(), 2, c, sizeof(dContactGeom));
      for (int j = 0; j < k; ++j) {
        dContact ct{};
        ct.surface = surface;
        ct.geom = c[j];
        dJointAttach(dJointCreateContact(w.get(), contacts.get(), &ct), hub, nullptr);
      }
    }
    dWorldStep(w.get(), h);
  }
  r.mean_speed = (dBodyGetPosition(hub)[0] - x_start) / ((n - settle) * h);
  return r;
}

TEST(RimlessWheel, ClosedFormFixedPointMatchesMcGeer) {
  const double alpha = std::numbers::pi / 8, rho2 = 0.09, gamma = 0.08, g = 9.81;
  const double eta = (std::cos(2 * alpha) + rho2) / (1 + rho2);
  const double k = 4 * g * std::sin(alpha) * std::sin(gamma) / (1 + rho2);
  EXPECT_NEAR(eta * std::sqrt(k / (1 - eta * eta)), 1.12499, 1e-4);
  EXPECT_NEAR(eta * eta, 0.5348, 1e-4);
}

// Observed: 0.8385 m/s, +0.5% (tip 1 mm; a 10 mm tip rolls and adds 4%). Tolerance 2%.
TEST(RimlessWheel, OdeReachesMcGeersMeanSpeed) {
  const RimlessWheel r = Roll(40.0);
  EXPECT_NEAR(r.mean_speed / 0.83443, 1.0, 0.02) << "mean speed " << r.mean_speed << " m/s";
}

}  // namespace
}  // namespace pdw
