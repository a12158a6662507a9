#include "sim/walker_spec.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pdw {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;  // config fields in degrees (genes use ToSi)
}

double WalkerSpec::LegLength() const {
  const double shank_end = upper.length + lower.length;
  double lowest = shank_end + lower.radius;
  if (feet) lowest = std::max(lowest, shank_end + foot_drop + foot_radius);
  return lowest;
}

double WalkerSpec::TotalMass() const {
  return torso_mass + 2.0 * (upper.mass + lower.mass + arm.mass + (feet ? foot_mass : 0.0));
}

GaitBody GaitBodyOf(const WalkerSpec& spec) { return {spec.LegLength(), spec.feet ? spec.foot_radius : 0.0}; }

WalkerSpec MakeWalkerSpec(const Genome& g, const Config& c) {
  WalkerSpec s;
  s.slope = ToSi(Gene::slope, g[Gene::slope]);
  s.gravity = c.world.gravity;
  s.friction = c.world.friction;
  s.contact_stiffness = c.world.contact_stiffness;
  s.contact_damping = c.world.contact_damping;
  s.time_step = c.world.time_step;

  s.torso_mass = g[Gene::m_h];
  s.torso_side = g[Gene::WH_torso];
  s.hip_width = g[Gene::hip_len];
  s.upper = {g[Gene::r_l1], g[Gene::l_l1], g[Gene::m_l1]};
  s.lower = {g[Gene::r_l2], g[Gene::l_l2], g[Gene::m_l2]};
  s.arm = {c.body.arm_radius_fraction * g[Gene::r_l1], c.body.arm_length_fraction * g[Gene::l_l1],
           c.body.arm_mass_fraction * g[Gene::m_l1]};
  // Arms hang just outside both the torso and the legs, so that they read as arms in pictures.
  s.arm_offset = std::max(0.5 * s.hip_width + s.upper.radius, 0.5 * s.torso_side) + s.arm.radius + 0.005;
  s.feet = c.world.feet;
  s.foot_radius = g[Gene::r_foot];
  s.foot_mass = g[Gene::m_foot];
  s.foot_drop = g[Gene::h_foot];
  s.foot_forward = g[Gene::foot_x];

  s.leg_stiffness = g[Gene::k_leg];
  s.leg_damping = g[Gene::c_leg];
  s.leg_compression_max = std::min(c.body.leg_compression_max, 0.9 * s.lower.length);
  s.leg_extension_max = c.body.leg_extension_max;
  // Table I gives the hip spring per degree: N m/deg * (180/pi) = N m/rad, and likewise the damper.
  s.hip_stiffness = ToSi(Gene::kappa_hip, g[Gene::kappa_hip]);
  s.hip_damping = ToSi(Gene::C_hip, g[Gene::C_hip]);
  s.hip_rest = c.body.hip_rest_deg * kDeg;
  s.torso_stiffness = c.body.torso_spring_stiffness;
  s.torso_damping = c.body.torso_spring_damping;
  s.torso_height = c.body.torso_height;
  s.foot_width = c.body.foot_width;

  s.planar = c.body.planar;
  s.point_masses = c.body.point_masses;
  s.rigid_legs = c.body.point_masses;
  s.leg_mass_position = c.body.leg_mass_position;
  s.point_inertia = c.body.point_inertia;
  s.ignore_scuffing = c.body.ignore_scuffing;

  // NOTE: a planar body starts upright whatever r_ini says: a roll is not a state of the plane.
  s.roll0 = c.body.planar ? 0.0 : ToSi(Gene::r_ini, g[Gene::r_ini]);
  s.pitch0 = ToSi(Gene::p_ini, g[Gene::p_ini]);
  s.split0 = ToSi(Gene::theta_ini, g[Gene::theta_ini]);
  s.speed0 = g[Gene::v_ini];
  s.split_rate0 = ToSi(Gene::omega_ini, g[Gene::omega_ini]);
  return s;
}

}  // namespace pdw
