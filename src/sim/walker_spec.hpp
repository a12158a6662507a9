#pragma once
// The immutable description of one walker in SI units and radians, made from a genome and a config.
// A Simulation is built from a const WalkerSpec&; nothing here touches ODE.
//
// Frame (the "slope frame", used everywhere in pdw): x points down the slope, y to the walker's left,
// z along the slope's normal. The incline is the plane z = 0 and gravity is tilted by the slope angle,
// g = (g sin(slope), 0, -g cos(slope)); this is the same physics as a tilted plane under vertical
// gravity, and it makes "distance along the slope" x and "height above the slope" z.

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/gait.hpp"

namespace pdw {

struct CapsuleSpec {
  double radius = 0;  ///< (unit: m)
  double length = 0;  ///< between the cap centres (unit: m)
  double mass = 0;    ///< (unit: kg)
};

struct WalkerSpec {
  // World
  double slope = 0;              ///< incline angle (unit: rad)
  double gravity = 9.81;         ///< (unit: m s^-2)
  double friction = 1.0;         ///< Coulomb coefficient
  double contact_stiffness = 0;  ///< (unit: N m^-1)
  double contact_damping = 0;    ///< (unit: N s m^-1)
  double time_step = 0.001;      ///< (unit: s)

  // Body
  double torso_mass = 0;         ///< the box on the hip axis (unit: kg)
  double torso_side = 0;         ///< the box is a cube of this side (unit: m)
  double hip_width = 0;          ///< distance between the two legs along the hip axis (unit: m)
  CapsuleSpec upper;             ///< upper leg: its top cap centre is on the hip axis
  CapsuleSpec lower;             ///< lower leg: its top cap centre is at the upper leg's bottom cap centre
  CapsuleSpec arm;               ///< one per side, fixed to the opposite leg, hanging from the hip axis
  double arm_offset = 0;         ///< |y| of an arm's axis from the body's centre plane (unit: m)
  bool feet = false;
  double foot_radius = 0;        ///< (unit: m)
  double foot_mass = 0;          ///< (unit: kg)
  double foot_drop = 0;          ///< foot centre below the lower leg's bottom cap centre, along the leg (unit: m)
  double foot_forward = 0;       ///< foot centre ahead of the leg's centre line (unit: m)
  double foot_width = 0;         ///< > 0: the foot is a capsule along the hip axis, this long between cap centres (unit: m)

  // Springs and dampers
  double leg_stiffness = 0;      ///< (unit: N m^-1)
  double leg_damping = 0;        ///< (unit: N s m^-1)
  double leg_compression_max = 0;///< travel below the rest length (unit: m)
  double leg_extension_max = 0;  ///< travel above the rest length (unit: m)
  double hip_stiffness = 0;      ///< between the legs (unit: N m rad^-1)
  double hip_damping = 0;        ///< (unit: N m s rad^-1)
  double hip_rest = 0;           ///< rest angle between the legs (unit: rad)
  double torso_stiffness = 0;    ///< bisecting hip spring: torso to the legs' mean angle (unit: N m rad^-1; 0: none)
  double torso_damping = 0;      ///< (unit: N m s rad^-1)
  double torso_height = 0;       ///< the torso's centre above the hip axis, along the torso (unit: m)

  // Model options of the 2D literature (docs/validation.md); all off for the paper's 3D body.
  bool planar = false;           ///< motion held in the sagittal plane: no sideways motion, roll or yaw
  bool point_masses = false;     ///< each part's mass is a point (torso: torso_height above the hip; legs: leg_mass_position)
  bool rigid_legs = false;       ///< the leg sliders are locked at their rest length (point_masses implies it)
  double leg_mass_position = 0.5;///< point_masses: each leg's mass this far below the hip, as a fraction of LegLength()
  double point_inertia = 1e-6;   ///< point_masses: each part's inertia about its centre, on every axis (unit: kg m^2, > 0)
  bool ignore_scuffing = false;  ///< the swing foot passes through the incline until it has passed the stance foot

  // Initial state
  double roll0 = 0;              ///< (unit: rad; positive tilts the body to its right)
  double pitch0 = 0;             ///< (unit: rad; positive leans the body downhill)
  double split0 = 0;             ///< angle between the legs, left leg forward (unit: rad)
  double speed0 = 0;             ///< initial speed down the slope (unit: m s^-1)
  double split_rate0 = 0;        ///< initial rate of the angle between the legs (unit: rad s^-1)
  double drop_height = 0;        ///< start this high above the incline (unit: m; 0 rests on it, as the paper)

  /// Hip axis to the lowest point of a straight leg at rest (unit: m): the l of the Froude number.
  double LegLength() const;
  /// Total mass (unit: kg).
  double TotalMass() const;
};

/// What the gait recorder needs of the body: its leg length and foot radius (0 when the body has no feet).
GaitBody GaitBodyOf(const WalkerSpec& spec);

/// Converts Table I units to SI once. The genome must already be valid for `config`.
WalkerSpec MakeWalkerSpec(const Genome& genome, const Config& config);

}  // namespace pdw
