#pragma once
// The thin ODE side of a walker: builds the ODE world, bodies, geoms and joints from a BodyLayout one
// to one, collides the shapes with the incline, steps, and reads the raw state back. No sensing,
// metrics or death rules (sim/simulation.* does those). Not thread-safe; one per Simulation.

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ode/ode.h>

#include "sim/body_layout.hpp"
#include "sim/ode_support.hpp"
#include "sim/springs.hpp"
#include "sim/step_counter.hpp"
#include "sim/walker_spec.hpp"

namespace pdw {

/// The incline contacts of one collision pass.
struct ContactPass {
  bool any = false;                 ///< any shape touches the incline
  bool forbidden = false;           ///< the torso, an upper leg or an arm touches it
  GeomRole forbidden_role = GeomRole::kTorso;  ///< the first forbidden shape found
  std::array<int, 2> foot_contacts{};          ///< contact points on each lower leg, by Foot
  std::array<double, 2> foot_slip_sum{};       ///< summed tangential speed at those points (unit: m s^-1)
  std::vector<Eigen::Vector3d> points;         ///< every contact point (unit: m)
  std::vector<std::uint8_t> geom_touches;      ///< per shape (OdeWalker::geoms() order): 1 if it touches
  /// Contact points that did not fit the buffers and were dropped (a shape can make at most
  /// kMaxContactsPerShape, the body kMaxContacts). Should be 0; counted so it is never silent.
  int dropped = 0;
};

/// The dynamic state of the ODE bodies, exactly: ODE keeps nothing else between steps (joint stops
/// and contacts are recomputed from positions every step).
struct OdeBodiesState {
  struct Body {
    std::array<double, 3> position;
    std::array<double, 4> quaternion;  ///< (w, x, y, z), as ODE keeps it
    std::array<double, 3> linear_velocity;
    std::array<double, 3> angular_velocity;
    bool operator==(const Body&) const = default;
  };
  std::array<Body, kPartCount> bodies;
  /// body.ignore_scuffing: each foot (by Foot) is swinging, its contacts ignored (see OdeWalker::Collide).
  std::array<bool, 2> swinging{};
  bool operator==(const OdeBodiesState&) const = default;
};

class OdeWalker {
 public:
  /// Most contact points ODE may report for one shape against the plane in one pass.
  static constexpr int kMaxContactsPerShape = 8;
  /// Most contact joints for the whole body in one step (feedback buffers are this long).
  static constexpr int kMaxContacts = 96;

  OdeWalker(const BodyLayout& layout, const WalkerSpec& spec);
  ~OdeWalker();
  OdeWalker(const OdeWalker&) = delete;
  OdeWalker& operator=(const OdeWalker&) = delete;

  /// The shapes, in build order; parallel to the ODE geoms.
  const std::vector<GeomInfo>& geoms() const { return geoms_; }

  /// Collides every shape with the incline and makes this step's contact joints. With
  /// spec.ignore_scuffing, a foot is *swinging* from the moment the other foot touches the incline
  /// while this one is behind it (along the slope) until it is ahead of the other foot and clear of
  /// the incline; a swinging foot's lower leg makes no contacts (docs/validation.md).
  const ContactPass& Collide();
  /// Whether each foot (by Foot) is swinging (always false without spec.ignore_scuffing).
  const std::array<bool, 2>& swinging() const { return swinging_; }
  /// As Collide, with the soft contacts set for a step of `time_step` (unit: s) instead of the
  /// spec's (for StepBy).
  const ContactPass& Collide(double time_step);
  const ContactPass& contacts() const { return pass_; }
  /// Springs, then one dWorldStep of spec.time_step; then reads the feet's loads from the contacts.
  void Step();
  /// As Step, over `h` (unit: s, > 0) instead of the spec's time step, the springs set for it; the
  /// contacts must have been made for it (Collide(h)). For event-aligned stepping (Simulation).
  void StepBy(double h);
  /// Normal force the incline put on each lower leg during the last Step() (unit: N), by Foot.
  const std::array<double, 2>& foot_load() const { return foot_load_; }

  Pose pose(Part p) const;
  Eigen::Vector3d linear_velocity(Part p) const;
  Eigen::Vector3d angular_velocity(Part p) const;
  /// Angle between the legs, left leg forward positive (unit: rad), and its rate (unit: rad s^-1).
  double InterLegAngle() const;
  double InterLegRate() const;
  /// Each leg spring's extension from rest (unit: m; negative is compression).
  double LegExtension(Foot f) const { return knee_[static_cast<int>(f)].Extension(); }
  double LegSpringEnergy() const { return knee_[0].Energy() + knee_[1].Energy(); }
  /// The torso's angle from the legs' bisector about the hip axis, 0 at launch (unit: rad), and its
  /// rate (unit: rad s^-1): what the bisecting hip spring (spec.torso_stiffness) acts on.
  double TorsoFromBisector() const;
  double TorsoFromBisectorRate() const;
  /// Foot reference point: sphere centre, or the lower leg's end cap centre (unit: m).
  Eigen::Vector3d FootPoint(Foot f) const;
  /// Height of a leg's lowest point above the incline (unit: m).
  double FootHeight(Foot f) const;
  /// Height of shape `geom`'s lowest point above the incline (unit: m; geoms() order).
  double GeomHeight(std::size_t geom) const;
  /// Energy of the current state (contact springs as of the last Collide()).
  EnergyTerms Energy() const;
  /// The largest linear speed of any rigid body (unit: m s^-1).
  double FastestLinear() const;

  /// The bodies' state as it is now.
  OdeBodiesState ReadBodies() const;
  /// Reads the bodies' state for a later restore. NOTE: setting a quaternion makes ODE renormalise it, which may move
  /// its last bit; so Save first sets the saved quaternions back on this very world. After Save,
  /// this world and any world restored from the saved state continue bitwise alike.
  OdeBodiesState SaveBodies();
  /// spec.planar: the largest correction the last Step() made to hold the bodies in their planes,
  /// over every body: sideways position (m), sideways speed (m s^-1), roll or yaw rate (rad s^-1) and
  /// the quaternion's roll and yaw components. The motors keep these at rounding level; a large
  /// value would mean the plane is held by the projection alone (docs/validation.md). 0 otherwise.
  double plane_correction() const { return plane_correction_; }
  /// Sets every body's state; the caller then collides again before stepping.
  void RestoreBodies(const OdeBodiesState& state);

 private:
  void SetSpringsFor(double h);
  void AddTorsoSpringTorques(double h);

  const WalkerSpec& spec_;
  std::unique_ptr<OdeWorld> world_;
  JointGroupPtr contact_group_;
  GeomPtr plane_;
  std::array<dBodyID, kPartCount> bodies_{};
  std::vector<GeomPtr> ode_geoms_;  // parallel to geoms_
  std::vector<GeomInfo> geoms_;
  dJointID hip_torso_ = nullptr;  // torso - upper left, free
  dJointID hip_split_ = nullptr;  // upper left - upper right, carries the hip spring
  std::array<SliderSpring, 2> knee_{};  // upper - lower sliders, carry the leg springs (locked: rigid_legs)
  dJointID plane_slide_ = nullptr;  // planar: torso to world, no speed along y
  dJointID plane_turn_ = nullptr;   // planar: torso to world, no turning about x or z
  std::array<double, kPartCount> plane_y_{};  // planar: each body's y, held (unit: m)
  std::array<bool, 2> swinging_{};  // ignore_scuffing: by Foot
  double plane_correction_ = 0;
  std::vector<dContactGeom> hits_;   // Collide: kMaxContactsPerShape per shape
  std::vector<int> hit_count_;       // Collide: per shape
  double hip_angle_offset_ = 0;  // InterLegAngle = offset - hinge angle
  // The bisecting spring's mode (torso against the legs' mean) has inertia I with 1/I = 1/I_torso +
  // 1/(4 I_left) + 1/(4 I_right) about the hip axis, with the legs free (unit: kg^-1 m^-2).
  double torso_mode_inverse_inertia_ = 0;
  void HoldPlane();
  void UpdateSwinging(const std::array<bool, 2>& touching);
  dSurfaceParameters surface_{};
  std::array<dJointFeedback, kMaxContacts> feedback_{};
  struct Made { int foot; double depth; };  // per contact joint: lower leg (Foot) or -1, depth
  std::vector<Made> made_;
  ContactPass pass_;
  std::array<double, 2> foot_load_{};
};

}  // namespace pdw
