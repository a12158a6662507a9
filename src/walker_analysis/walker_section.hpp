#pragma once
// The walker's state at the Poincaré section in reduced coordinates, and back (docs/analysis.md,
// "The walker's stride map"). ODE keeps the walker as five free rigid bodies held together by joints
// (30 positions and velocities); the body itself has 10 degrees of freedom: the torso's position and
// orientation, the hip's two hinges and the two leg sliders. Reduce reads those generalised
// coordinates off the bodies; Lift builds the bodies from them by forward kinematics, so a lifted
// state satisfies every joint exactly and a perturbation of a coordinate is a motion the body can make.
//
// The coordinates are those of the left upper leg (the root of the joint tree), the split hinge and
// the two sliders. Dropped, because the dynamics do not depend on them:
//   - the position along the slope and across it (the incline is an infinite plane);
//   - the height (fixed by the section: foot A's lowest point touches the incline);
//   - the torso's angle about the hip axis and its spin about it, when the torso is free on its
//     axle. NOTE: the paper's torso is a cube centred on the hip axis on a frictionless hinge: its
//     inertia is isotropic and gravity acts on the axis, so no torque turns it about the axis: its
//     pitch is a symmetry (a multiplier of 1) and its spin about the axis is conserved (a second 1,
//     in a Jordan block with the first). Kept in the coordinates, the pitch drifts with any spin and
//     no gait is a fixed point (measured on the reference walker: 1e-3 rad a stride). Both are held
//     at the base state's values. A torso with a bisecting hip spring or off its axle
//     (body.torso_spring_stiffness, torso_height) has a pitch of its own: its hinge angle and rate
//     are coordinates 15 and 16; a damper alone keeps the pitch a symmetry but not the spin, so
//     only the rate is kept.
// Kept: the heading. NOTE: the heading is not a symmetry: gravity pulls down the slope, so a walker
// turned about the slope's normal is on another path.
//
// A constrained body moves in fewer coordinates, and the section keeps only those (size() of the
// 17, in their order; docs/analysis.md, "Planar bodies"; a torso with a pitch of its own adds its
// 2 to each):
//   - body.planar: the torso is held in the sagittal plane, so the left upper leg's rotation about
//     the slope's x and z axes, its sideways speed and its roll and yaw rates are zero in every
//     state: 10 coordinates are left (pitch, split, extensions, vx, vz, pitch rate, split rate,
//     extension rates);
//   - planar with rigid legs (body.point_masses or rigid_legs: the compass gait, the simplest
//     walker): a *pinned* section of 3: the split, the left leg's pitch rate and the split's rate.
//     At foot A's touchdown both feet are on the incline, so the split fixes the legs' pitch (Lift
//     solves for it: foot A kLiftClearance up, foot B, the stance foot, as deep in the incline as
//     in the reference state), and the stance foot does not move, so the rates fix the hip's
//     velocity (Lift sets the root's velocity so that foot B's contact point is at rest).
//     NOTE: measured on the simplest walker (docs/validation.md), the 6 coordinates before (pitch,
//     split, root velocity, rates) made a map whose second differences at a spacing of 1e-5 were
//     4.6e-3 in the pitch and the split: moved alone, either lifts the stance foot off the incline
//     or presses it 2 micrometres in (200 N on its 10 g), and the root's velocity moved the pinned
//     foot; Newton found a spurious period-2 and multipliers outside the circle.
// A coordinate left out keeps the reference state's value in Lift (0 in the plane; the locked
// slider's length), except the pinned section's pitch and root velocity (above). NOTE: a
// constrained coordinate kept in would give the Jacobian a row of rounding noise and the Newton
// step a direction the body cannot move in, and costs 2 strides per Jacobian each.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/body_layout.hpp"
#include "sim/ode_walker.hpp"
#include "sim/simulation.hpp"
#include "sim/step_counter.hpp"
#include "sim/walker_spec.hpp"

namespace pdw {

/// Builds and reads the section state of one body (its layout fixes the joints' frames).
class WalkerSection {
 public:
  /// Number of reduced coordinates of an unconstrained body: the left upper leg's orientation 3,
  /// the split and the two leg springs 3, the left upper leg's velocity 3 and angular velocity 3,
  /// the joints' rates 3, and the torso's hinge angle and rate 2 (kept only for a torso that is
  /// not free on its axle). Indices below 17 ("full indices") name these.
  static constexpr int kFullSize = 17;
  /// Full indices of the coordinates a push moves and the step's size is read from.
  static constexpr int kInterLegAngle = 3, kLegVx = 6, kLegVy = 7;
  /// Full indices of the torso's hinge angle (torso relative to the left upper leg, from the
  /// layout's zero) and its rate.
  static constexpr int kTorsoAngle = 15, kTorsoRate = 16;

  /// `foot` is the foot whose touchdown is the section. `reference` is a state whose left upper
  /// leg's orientation the orientation coordinates are measured from (the first crossing's, so they
  /// stay small) and whose torso angle and spin about the hip axis every lifted state gets when
  /// they are not coordinates.
  WalkerSection(const WalkerSpec& spec, Foot foot, const OdeBodiesState& reference);

  /// The kept reduced coordinates of `bodies` (size(); any state; its joints may be violated by
  /// ODE's drift, which this projects away). Dimensionless: angles in rad, lengths / l, speeds / sqrt(g l),
  /// rates / sqrt(g / l).
  Eigen::VectorXd Reduce(const OdeBodiesState& bodies) const;

  /// How far above the incline a lifted foot A is (unit: m): touching, to within rounding that is
  /// always on the same side (see Lift).
  static constexpr double kLiftClearance = Simulation::kAlignedTouchHeight;

  /// The bodies of reduced state `kept` (size() kept coordinates), with the left upper leg's centre of mass at `x0`, `y0` along and across
  /// the slope and the whole body lowered or raised until foot A's lowest point is kLiftClearance
  /// above the incline.
  OdeBodiesState Lift(const Eigen::VectorXd& kept, double x0, double y0) const;

  /// Height of `foot`'s lowest point above the incline in `bodies` (unit: m).
  double FootHeight(const OdeBodiesState& bodies, Foot foot) const;
  /// The lowest point of `foot`'s shapes in `bodies` (slope frame, unit: m) and the velocity of the
  /// lower leg's material there (unit: m s^-1; zero for a foot that rolls or stands).
  void FootPoint(const OdeBodiesState& bodies, Foot foot, Eigen::Vector3d* point, Eigen::Vector3d* velocity) const;

  /// The names of all 17 coordinates, by full index ("leg_rot_x", ..., "torso_rate").
  /// Coordinate 3 is the inter-leg angle (left leg forward positive, as Simulation::InterLegAngle),
  /// 4 and 5 the leg springs' extensions (as OdeWalker::LegExtension).
  static const std::array<std::string, kFullSize>& CoordinateNames();

  /// Number of coordinates this body's section keeps: 15, 10 (planar) or 3 (planar, rigid legs:
  /// pinned()), plus the torso's 2 (or its rate alone) for a torso not free on its axle.
  int size() const { return static_cast<int>(kept_.size()); }
  /// True for the pinned section of a planar rigid-legged body (see the header): the legs' pitch and
  /// the root's velocity are not coordinates but follow from the stance foot's contact.
  bool pinned() const { return pinned_; }
  /// The change of the kept coordinates that a push down the slope (unit: sqrt(g l) of speed)
  /// makes: a change of the root's velocity along x, or for a pinned section (whose stance foot a
  /// push cannot move) the same change of the hip's speed perpendicular to the stance leg, as a
  /// change of the stance leg's rate with the swing leg's own rate kept. `full` is kLegVx or
  /// kLegVy; empty when the section has no such motion (kLegVy of a planar body).
  Eigen::VectorXd PushDirection(int full) const;
  /// The full index of each kept coordinate, ascending.
  const std::vector<int>& kept() const { return kept_; }
  /// The position of full index `full` among the kept coordinates; -1 when it is left out.
  int IndexOf(int full) const;
  /// The kept coordinates' names, in order.
  std::vector<std::string> Names() const;

  Foot foot() const { return foot_; }

 private:
  struct Hinge {
    int parent, child;            // Part indices
    Eigen::Vector3d anchor;       // in the parent's body frame, from its centre of mass
    Eigen::Vector3d axis;         // in the parent's body frame, unit
    Eigen::Matrix3d rotation;     // child's orientation in the parent's frame at joint zero
    Eigen::Vector3d offset;       // child's centre of mass in the parent's frame at joint zero
  };
  struct Slider {
    int parent, child;
    Eigen::Vector3d axis;         // in the parent's frame, unit: extension positive
    Eigen::Matrix3d rotation;
    Eigen::Vector3d offset;
  };
  struct Piece {
    GeomInfo::Shape shape;
    Eigen::Vector3d size;
    Eigen::Vector3d centre;       // in the body frame, from the centre of mass
    Eigen::Matrix3d rotation;     // in the body frame (a wide foot's capsule lies along the hip axis)
  };

  /// All 17 coordinates of `bodies`.
  Eigen::VectorXd ReduceFull(const OdeBodiesState& bodies) const;
  /// The bodies of all 17 coordinates `x`, the root's centre of mass at (x0, y0, 0) (not yet onto the section).
  OdeBodiesState Place(const Eigen::VectorXd& x, double x0, double y0) const;

  WalkerSpec spec_;
  Foot foot_;
  std::vector<int> kept_;         // full indices kept (see the header)
  Eigen::VectorXd fixed_;         // all 17 of the reference state: the values of those left out
  bool pinned_ = false;           // the pinned section (see the header)
  double stance_depth_ = 0;       // pinned: foot B's height minus foot A's in the reference state (m)
  Eigen::Matrix3d reference_;     // the left upper leg's orientation the rotation vector is from
  double torso_spin_ = 0;         // the torso's angular velocity about the hip axis (rad s^-1)
  bool torso_angle_kept_ = false, torso_rate_kept_ = false;  // see the header
  double length_ = 1, speed_ = 1, rate_ = 1;  // l, sqrt(g l), sqrt(g / l)
  Hinge hip_;                     // upper left -> torso
  Hinge split_;                   // upper left -> upper right
  std::array<Slider, 2> sliders_;  // by Foot: upper - lower
  std::array<std::vector<Piece>, 2> foot_pieces_;  // the lower legs' shapes, by Foot
};

}  // namespace pdw
