#pragma once
// The walker's body laid out from its spec, before any physics: its five rigid parts, the shapes
// (pieces) of each, their centres of mass and inertias, the joints' anchors and axes, and the start
// pose lowered onto the incline with the launch velocities. Pure geometry and mass: no ODE world.
// sim/ode_walker.cpp turns a layout into ODE bodies, geoms and joints one to one.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "sim/body_model.hpp"
#include "sim/walker_spec.hpp"

namespace pdw {

/// One shape of a part, with its share of the part's mass.
struct PieceLayout {
  GeomInfo::Shape shape;
  GeomRole role;
  Side side;
  Eigen::Vector3d size;    ///< as GeomInfo::size (unit: m)
  Eigen::Vector3d centre;  ///< in the part's reference frame (unit: m)
  double mass;             ///< (unit: kg)
  /// Orientation in the part's reference frame (a capsule's axis is its local z): the identity for
  /// every piece but a wide foot (body.foot_width), whose axis is the hip axis.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// One rigid body. Its reference frame has its origin at the part's reference point (the hip centre
/// for the torso, the leg's hip point for a leg part) and the part's orientation.
struct PartLayout {
  std::vector<PieceLayout> pieces;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< reference point, slope frame (unit: m)
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  ///< reference frame to slope frame
  Eigen::Vector3d com_local = Eigen::Vector3d::Zero();  ///< centre of mass in the reference frame (unit: m)
  double mass = 0;                                      ///< (unit: kg)
  /// Inertia about the centre of mass, in the part's frame (unit: kg m^2). Computed with ODE's
  /// mass formulas (pure functions) so that the simulated body has these exact bits.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();          ///< of the centre of mass at launch (unit: m s^-1)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< at launch (unit: rad s^-1)

  /// The centre of mass in the slope frame (unit: m).
  Eigen::Vector3d Com() const { return origin + frame * com_local; }
};

struct BodyLayout {
  std::array<PartLayout, kPartCount> parts;  ///< indexed by Part
  std::array<Eigen::Vector3d, 2> hip_point;  ///< where each leg meets the hip axis, slope frame (unit: m); [0] left
  Eigen::Vector3d hip_axis = Eigen::Vector3d::UnitY();  ///< the one hip axis, slope frame (unit vector)
  std::array<Eigen::Matrix3d, 2> leg_frame;  ///< each leg's frame; its z points from the foot to the hip
  double lift = 0;                           ///< how far the body was raised to rest on the incline (unit: m)

  const PartLayout& part(Part p) const { return parts[static_cast<int>(p)]; }
  /// The lowest point of the whole body above the incline (unit: m): spec.drop_height after layout.
  double LowestPoint() const;
};

/// Lays out the body of `spec` at its start: rolled by roll0, pitched by pitch0, legs split by split0
/// (left leg forward), lowered until its lowest point is drop_height above the incline (0: resting on
/// it), moving at speed0 down the slope with the legs scissoring at split_rate0.
BodyLayout LayOutBody(const WalkerSpec& spec);

/// The lowest point (smallest z) of one shape placed at `centre` with orientation `rot` (unit: m).
double LowestPointOf(GeomInfo::Shape shape, const Eigen::Vector3d& size, const Eigen::Vector3d& centre,
                     const Eigen::Matrix3d& rot);

}  // namespace pdw
