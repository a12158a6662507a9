#include "sim/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "sim/foot_sensor.hpp"
#include "sim/ode_support.hpp"
#include "sim/springs.hpp"

namespace pdw {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr int kMaxContactsPerGeom = 8;
constexpr int kMaxContacts = 96;

Matrix3d RotX(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d RotY(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }

/// A part under construction: its shapes in a frame whose origin is the part's reference point
/// (the hip point for legs, the hip centre for the torso).
struct PartBuilder {
  struct Piece {
    GeomInfo::Shape shape;
    GeomRole role;
    Side side;
    Vector3d size;
    Vector3d centre;  // in the part's reference frame
    double mass;
  };
  std::vector<Piece> pieces;
  Vector3d origin;   // reference point, world
  Matrix3d frame;    // reference frame to world

  Vector3d CentreOfMass() const {
    Vector3d c = Vector3d::Zero();
    double m = 0;
    for (const auto& p : pieces) {
      c += p.mass * p.centre;
      m += p.mass;
    }
    return m > 0 ? Vector3d(c / m) : Vector3d::Zero();
  }
};

double LowestPoint(const GeomInfo::Shape shape, const Vector3d& size, const Vector3d& centre,
                   const Matrix3d& rot) {
  switch (shape) {
    case GeomInfo::Shape::kSphere: return centre.z() - size.x();
    case GeomInfo::Shape::kCapsule: {
      const Vector3d half = rot.col(2) * (0.5 * size.y());
      return std::min(centre.z() + half.z(), centre.z() - half.z()) - size.x();
    }
    case GeomInfo::Shape::kBox: {
      double lowest = 1e300;
      for (int i = 0; i < 8; ++i) {
        const Vector3d corner(((i & 1) ? 0.5 : -0.5) * size.x(), ((i & 2) ? 0.5 : -0.5) * size.y(),
                              ((i & 4) ? 0.5 : -0.5) * size.z());
        lowest = std::min(lowest, (centre + rot * corner).z());
      }
      return lowest;
    }
  }
  return 0.0;
}

}  // namespace

struct Simulation::Ode {
  std::unique_ptr<OdeWorld> world;
  JointGroupPtr contact_group;
  GeomPtr plane;
  std::array<dBodyID, kPartCount> bodies{};
  std::vector<GeomPtr> geoms;  // parallel to Simulation::geoms_
  dJointID hip_torso = nullptr;  // torso - upper left, free
  dJointID hip_split = nullptr;  // upper left - upper right, carries the hip spring
  std::array<SliderSpring, 2> knee{};  // upper - lower sliders, carry the leg springs
  double hip_angle_offset = 0;  // InterLegAngle = offset - hinge angle
  dSurfaceParameters surface{};
  std::array<dJointFeedback, kMaxContacts> feedback{};
  // Per contact made in the last Collide(): which foot (or -1), depth, and feedback slot.
  struct Made { int foot; double depth; };
  std::vector<Made> made;
  // Per foot, from the last Collide(): tangential speed of the material at the contacts, summed.
  std::array<double, 2> slip_sum{};
  std::array<int, 2> contact_count{};
  std::array<double, 2> foot_force{};
  std::vector<TouchDetector> touch;
  PassDetector pass{0.0};
  bool any_contact = false;
  bool forbidden_contact = false;
  DeathReason forbidden_reason = DeathReason::kTimeout;
};

Simulation::Simulation(const WalkerSpec& spec, const SimulationDef& def)
    : spec_(spec), def_(def), ode_(std::make_unique<Ode>()), gait_(GaitBodyOf(spec)) {
  EnsureOdeForThisThread();
  messages_at_start_ = OdeMessageCount();
  Build();
}

Simulation::~Simulation() {
  // Joints and bodies belong to the world; geoms must go before it (they hold body pointers).
  ode_->geoms.clear();
  ode_->plane.reset();
  ode_->contact_group.reset();
  ode_->world.reset();
}

void Simulation::Build() {
  Ode& o = *ode_;
  const WalkerSpec& s = spec_;
  o.world = std::make_unique<OdeWorld>();
  dWorldID w = o.world->get();
  dWorldSetGravity(w, s.gravity * std::sin(s.slope), 0.0, -s.gravity * std::cos(s.slope));
  // Joint error correction: ERP 0.2 is ODE's default; a tiny CFM keeps the direct solver regular.
  dWorldSetERP(w, 0.2);
  dWorldSetCFM(w, 1e-10);
  o.contact_group.reset(dJointGroupCreate(0));
  o.plane.reset(dCreatePlane(nullptr, 0, 0, 1, 0));
  o.surface = MakeSurface({s.friction, s.contact_stiffness, s.contact_damping, s.time_step});

  // Pose of the whole body before it is lowered onto the incline: the hip centre at the origin.
  const Matrix3d body_rot = RotX(-s.roll0) * RotY(s.pitch0);
  std::array<Matrix3d, 2> leg_rot = {body_rot * RotY(-0.5 * s.split0), body_rot * RotY(0.5 * s.split0)};
  std::array<Vector3d, 2> hip_point = {body_rot * Vector3d(0, 0.5 * s.hip_width, 0),
                                       body_rot * Vector3d(0, -0.5 * s.hip_width, 0)};

  std::array<PartBuilder, kPartCount> parts;
  auto& torso = parts[static_cast<int>(Part::kTorso)];
  torso.origin = Vector3d::Zero();
  torso.frame = body_rot;
  torso.pieces.push_back({GeomInfo::Shape::kBox, GeomRole::kTorso, Side::kCentre,
                          Vector3d::Constant(s.torso_side), Vector3d::Zero(), s.torso_mass});
  for (int leg = 0; leg < 2; ++leg) {
    const Side side = leg == 0 ? Side::kLeft : Side::kRight;
    const Side opposite = leg == 0 ? Side::kRight : Side::kLeft;
    auto& up = parts[leg == 0 ? 1 : 3];
    auto& low = parts[leg == 0 ? 2 : 4];
    up.origin = low.origin = hip_point[leg];
    up.frame = low.frame = leg_rot[leg];
    up.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kUpperLeg, side,
                         Vector3d(s.upper.radius, s.upper.length, 0), Vector3d(0, 0, -0.5 * s.upper.length),
                         s.upper.mass});
    // The arm on the opposite side is fixed to this leg: it swings with it, against its own-side leg.
    if (s.arm.mass > 0 && s.arm.length >= 0) {
      const double y = (leg == 0 ? -1.0 : 1.0) * (s.arm_offset + 0.5 * s.hip_width);
      up.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kArm, opposite,
                           Vector3d(s.arm.radius, s.arm.length, 0), Vector3d(0, y, -0.5 * s.arm.length), s.arm.mass});
    }
    low.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kLowerLeg, side,
                          Vector3d(s.lower.radius, s.lower.length, 0),
                          Vector3d(0, 0, -s.upper.length - 0.5 * s.lower.length), s.lower.mass});
    if (s.feet) {
      low.pieces.push_back({GeomInfo::Shape::kSphere, GeomRole::kFoot, side, Vector3d(s.foot_radius, 0, 0),
                            Vector3d(s.foot_forward, 0, -s.upper.length - s.lower.length - s.foot_drop),
                            s.foot_mass});
    }
  }

  // Lower the body until its lowest point just touches the incline (z = 0): resting, not dropped.
  double lowest = 1e300;
  for (const auto& p : parts) {
    for (const auto& piece : p.pieces) {
      lowest = std::min(lowest, LowestPoint(piece.shape, piece.size, p.origin + p.frame * piece.centre, p.frame));
    }
  }
  const Vector3d lift(0, 0, s.drop_height - lowest);
  for (auto& p : parts) p.origin += lift;
  for (auto& hp : hip_point) hp += lift;

  // Bodies: ODE wants the body origin at the centre of mass, so each part's shapes are offset from it.
  for (int i = 0; i < kPartCount; ++i) {
    PartBuilder& p = parts[i];
    const Vector3d com = p.CentreOfMass();
    dBodyID b = dBodyCreate(w);
    o.bodies[i] = b;
    dMass total;
    dMassSetZero(&total);
    for (const auto& piece : p.pieces) {
      dMass m;
      switch (piece.shape) {
        case GeomInfo::Shape::kBox: dMassSetBoxTotal(&m, piece.mass, piece.size.x(), piece.size.y(), piece.size.z()); break;
        case GeomInfo::Shape::kCapsule: dMassSetCapsuleTotal(&m, piece.mass, 3, piece.size.x(), piece.size.y()); break;
        case GeomInfo::Shape::kSphere: dMassSetSphereTotal(&m, piece.mass, piece.size.x()); break;
      }
      const Vector3d off = piece.centre - com;
      dMassTranslate(&m, off.x(), off.y(), off.z());
      dMassAdd(&total, &m);
    }
    // dMassAdd leaves the centre at ~0 up to rounding; ODE requires it exactly at the origin.
    dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
    dBodySetMass(b, &total);
    const Vector3d pos = p.origin + p.frame * com;
    dBodySetPosition(b, pos.x(), pos.y(), pos.z());
    dMatrix3 r;
    ToOde(p.frame, r);
    dBodySetRotation(b, r);

    for (const auto& piece : p.pieces) {
      dGeomID g = nullptr;
      switch (piece.shape) {
        case GeomInfo::Shape::kBox: g = dCreateBox(nullptr, piece.size.x(), piece.size.y(), piece.size.z()); break;
        case GeomInfo::Shape::kCapsule: g = dCreateCapsule(nullptr, piece.size.x(), piece.size.y()); break;
        case GeomInfo::Shape::kSphere: g = dCreateSphere(nullptr, piece.size.x()); break;
      }
      dGeomSetBody(g, b);
      const Vector3d off = piece.centre - com;
      dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
      o.geoms.emplace_back(g);
      geoms_.push_back({piece.shape, piece.role, piece.side, static_cast<Part>(i), piece.size, off,
                        Quaterniond::Identity()});
    }

    // Launch state (optional genes): the whole body moves down the slope, the legs scissor apart.
    Vector3d v(s.speed0, 0, 0);
    Vector3d omega = Vector3d::Zero();
    if (i != static_cast<int>(Part::kTorso)) {
      const bool left = i <= static_cast<int>(Part::kLowerLeft);
      // Left leg angle about the hip axis is -split/2, right is +split/2.
      omega = body_rot.col(1) * ((left ? -0.5 : 0.5) * s.split_rate0);
      v += omega.cross(pos - p.origin);
    }
    dBodySetLinearVel(b, v.x(), v.y(), v.z());
    dBodySetAngularVel(b, omega.x(), omega.y(), omega.z());
  }

  const Vector3d axis = body_rot.col(1);
  dBodyID torso_b = o.bodies[0], ul = o.bodies[1], ll = o.bodies[2], ur = o.bodies[3], lr = o.bodies[4];
  o.hip_torso = dJointCreateHinge(w, nullptr);
  dJointAttach(o.hip_torso, ul, torso_b);
  dJointSetHingeAnchor(o.hip_torso, hip_point[0].x(), hip_point[0].y(), hip_point[0].z());
  dJointSetHingeAxis(o.hip_torso, axis.x(), axis.y(), axis.z());
  // NOTE: the right leg hangs from the left leg, not from the torso. Both legs still turn about the
  // one hip axis, but the angle between them is now one joint's angle, whose stop carries the hip
  // spring implicitly. Two hinges to the torso plus a spring would need an explicit torque.
  o.hip_split = dJointCreateHinge(w, nullptr);
  dJointAttach(o.hip_split, ul, ur);
  dJointSetHingeAnchor(o.hip_split, hip_point[1].x(), hip_point[1].y(), hip_point[1].z());
  dJointSetHingeAxis(o.hip_split, axis.x(), axis.y(), axis.z());
  // The hinge reads 0 now, and grows as the left leg turns positively about +y relative to the
  // right, which closes the split: InterLegAngle = split0 - hinge angle.
  o.hip_angle_offset = s.split0;
  SetHingeSpring(o.hip_split, s.hip_stiffness, s.hip_damping, o.hip_angle_offset - s.hip_rest, s.time_step);

  for (int leg = 0; leg < 2; ++leg) {
    dJointID j = dJointCreateSlider(w, nullptr);
    dJointAttach(j, leg == 0 ? ul : ur, leg == 0 ? ll : lr);
    const Vector3d up = leg_rot[leg].col(2);  // from foot to hip: extension is positive
    dJointSetSliderAxis(j, up.x(), up.y(), up.z());
    o.knee[leg] = SliderSpring(j, s.leg_stiffness, s.leg_damping, s.leg_compression_max, s.leg_extension_max,
                               s.time_step);
  }

  const double weight = s.TotalMass() * s.gravity * std::cos(s.slope);
  for (int f = 0; f < 2; ++f) {
    o.touch.emplace_back(def_.touch_force_fraction * weight, def_.touch_min_time, def_.lift_clearance,
                         FootHeight(static_cast<Foot>(f)) <= def_.lift_clearance);
  }
  o.pass = PassDetector(def_.pass_margin);
  o.pass.Update(FootPoint(Foot::kLeft).x(), FootPoint(Foot::kRight).x());

  torso_x0_ = pose(Part::kTorso).position.x();
  Collide();
  ReadSnapshot(false);
  for (int f = 0; f < 2; ++f) snapshot_.feet[f].down = o.touch[f].down();
  initial_energy_ = last_energy_ = snapshot_.energy.Total();
  // gait: the start of the life (the lead wires the recorder among the observers).
  gait_.Add(snapshot_);
}

void Simulation::Collide() {
  Ode& o = *ode_;
  dJointGroupEmpty(o.contact_group.get());
  o.made.clear();
  contact_points_.clear();
  o.any_contact = false;
  o.forbidden_contact = false;
  o.slip_sum = {0.0, 0.0};
  o.contact_count = {0, 0};
  dContactGeom buf[kMaxContactsPerGeom];
  for (std::size_t gi = 0; gi < o.geoms.size(); ++gi) {
    const int n = dCollide(o.geoms[gi].get(), o.plane.get(), kMaxContactsPerGeom, buf, sizeof(dContactGeom));
    if (n == 0) continue;
    const GeomInfo& info = geoms_[gi];
    o.any_contact = true;
    if (info.role == GeomRole::kTorso || info.role == GeomRole::kUpperLeg || info.role == GeomRole::kArm) {
      if (!o.forbidden_contact) {
        o.forbidden_reason = info.role == GeomRole::kTorso ? DeathReason::kTorsoContact
                             : info.role == GeomRole::kUpperLeg ? DeathReason::kUpperLegContact
                                                                 : DeathReason::kArmContact;
      }
      o.forbidden_contact = true;
    }
    const int foot = (info.role == GeomRole::kLowerLeg || info.role == GeomRole::kFoot)
                         ? (info.part == Part::kLowerLeft ? 0 : 1)
                         : -1;
    for (int k = 0; k < n && static_cast<int>(o.made.size()) < kMaxContacts; ++k) {
      dContact c{};
      c.surface = o.surface;
      c.geom = buf[k];
      dJointID j = dJointCreateContact(o.world->get(), o.contact_group.get(), &c);
      dJointAttach(j, dGeomGetBody(buf[k].g1), dGeomGetBody(buf[k].g2));
      dJointSetFeedback(j, &o.feedback[o.made.size()]);
      o.made.push_back({foot, buf[k].depth});
      contact_points_.push_back(ToEigen(buf[k].pos));
      if (foot >= 0) {
        dVector3 v;
        dBodyGetPointVel(dGeomGetBody(buf[k].g1), buf[k].pos[0], buf[k].pos[1], buf[k].pos[2], v);
        o.slip_sum[foot] += std::hypot(v[0], v[1]);
        ++o.contact_count[foot];
      }
    }
  }
}

bool Simulation::Step() {
  if (!alive_) return false;
  Ode& o = *ode_;
  snapshot_.events.clear();
  if (o.forbidden_contact) {
    Die(o.forbidden_reason);
    return false;
  }
  // NOTE: checked before stepping, not only after: Debian's ODE keeps its debug assertions, and it
  // aborts on normalising a non-finite quaternion inside dWorldStep.
  if (const auto failure = NumericalFailure()) {
    Die(*failure);
    return false;
  }
  for (SliderSpring& k : o.knee) k.BeforeStep();
  dWorldStep(o.world->get(), spec_.time_step);
  o.foot_force = {0.0, 0.0};
  for (std::size_t k = 0; k < o.made.size(); ++k) {
    if (o.made[k].foot < 0) continue;
    // The contact normal is the plane's +z; f1 is the force on the foot's body.
    o.foot_force[o.made[k].foot] += std::max(0.0, o.feedback[k].f1[2]);
  }
  const bool airborne = !o.any_contact;
  ++tick_;
  time_ = tick_ * spec_.time_step;  // not a running sum: no drift over long lives
  if (const auto failure = NumericalFailure()) {
    Die(*failure);
    return false;
  }

  Collide();
  ReadSnapshot(airborne);
  const double e = snapshot_.energy.Total();
  max_rise_ = std::max(max_rise_, e - initial_energy_);
  last_energy_ = e;
  if (airborne) flight_time_ += spec_.time_step;
  Sense();
  // gait: every completed step, the last one (where a fall rule fired) included. Reads only.
  gait_.Add(snapshot_);
  if (!alive_) return false;
  if (time_ >= def_.max_time - 0.5 * spec_.time_step) Die(DeathReason::kTimeout);
  return alive_;
}

std::optional<DeathReason> Simulation::NumericalFailure() const {
  // A state that is no longer finite or is running away is a numerical failure, never a walk.
  for (dBodyID b : ode_->bodies) {
    const Vector3d p = ToEigen(dBodyGetPosition(b));
    const Vector3d v = ToEigen(dBodyGetLinearVel(b));
    const Vector3d w = ToEigen(dBodyGetAngularVel(b));
    if (!p.allFinite() || !v.allFinite() || !w.allFinite()) return DeathReason::kNonFinite;
    // The angular bound is the linear one at 5 cm from the centre.
    if (v.norm() > def_.speed_limit || w.norm() > 20.0 * def_.speed_limit) return DeathReason::kExploded;
  }
  return std::nullopt;
}

void Simulation::ReadSnapshot(bool airborne) {
  const Ode& o = *ode_;
  StepSnapshot& s = snapshot_;
  s.time = time_;
  s.torso = pose(Part::kTorso);
  s.torso_velocity = ToEigen(dBodyGetLinearVel(o.bodies[0]));
  s.torso_angular_velocity = ToEigen(dBodyGetAngularVel(o.bodies[0]));
  for (int f = 0; f < 2; ++f) {
    FootSnapshot& foot = s.feet[f];
    foot.load = o.foot_force[f];
    foot.in_contact = o.contact_count[f] > 0;
    foot.height = FootHeight(static_cast<Foot>(f));
    foot.point = FootPoint(static_cast<Foot>(f));
    foot.slip_speed = o.contact_count[f] > 0 ? o.slip_sum[f] / o.contact_count[f] : 0.0;
    foot.leg_extension = o.knee[f].Extension();
  }
  s.inter_leg_angle = InterLegAngle();
  // NOTE: the hinge angle grows as the split closes (see Build), hence the minus sign.
  s.inter_leg_rate = -dJointGetHingeAngleRate(o.hip_split);
  s.airborne = airborne;
  s.fastest_body_speed = 0.0;
  for (dBodyID b : o.bodies) s.fastest_body_speed = std::max(s.fastest_body_speed, ToEigen(dBodyGetLinearVel(b)).norm());
  s.energy = energy();
  s.leg_spring_energy = o.knee[0].Energy() + o.knee[1].Energy();
  const double dtheta = s.inter_leg_angle - spec_.hip_rest;
  s.hip_spring_energy = 0.5 * spec_.hip_stiffness * dtheta * dtheta;
}

void Simulation::Sense() {
  Ode& o = *ode_;
  const double h = spec_.time_step;
  const Pose torso = pose(Part::kTorso);
  const std::array<double, 2> height = {FootHeight(Foot::kLeft), FootHeight(Foot::kRight)};
  const double foot_l = height[0], foot_r = height[1];

  hip_integral_ += h * (torso.position.z() - std::min(foot_l, foot_r));
  // Roll: tilt of the torso's lateral axis out of the slope's plane (pitch about y leaves it alone).
  const Vector3d lateral = torso.rotation * Vector3d::UnitY();
  roll_integral_ += h * std::asin(std::clamp(std::abs(lateral.z()), 0.0, 1.0));

  for (int f = 0; f < 2; ++f) {
    const Foot foot = static_cast<Foot>(f);
    if (o.touch[f].Update(h, o.foot_force[f], height[f])) {
      snapshot_.events.push_back({SimEvent::Kind::kTouchdown, foot});
      counter_.OnTouchdown(foot);
      if (foot == counter_.foot_a()) section_.push_back(SectionNow());
    }
  }
  if (auto ahead = o.pass.Update(FootPoint(Foot::kLeft).x(), FootPoint(Foot::kRight).x())) {
    snapshot_.events.push_back({SimEvent::Kind::kPass, *ahead});
    const int before = counter_.steps();
    counter_.OnPass(*ahead);
    if (counter_.steps() != before) snapshot_.events.push_back({SimEvent::Kind::kStep, counter_.foot_a()});
  }
  snapshot_.steps = counter_.steps();
  for (int f = 0; f < 2; ++f) snapshot_.feet[f].down = o.touch[f].down();

  if (std::max(foot_l, foot_r) > torso.position.z()) {
    Die(DeathReason::kLegAboveTorso);
    return;
  }
  double fastest = 0.0;
  for (dBodyID b : o.bodies) fastest = std::max(fastest, ToEigen(dBodyGetLinearVel(b)).norm());
  stall_clock_ = fastest < def_.stall_speed ? stall_clock_ + h : 0.0;
  if (def_.stall_time > 0 && stall_clock_ >= def_.stall_time) Die(DeathReason::kStalled);
}

SectionState Simulation::SectionNow() const {
  const double l = spec_.LegLength();
  const double g = std::max(spec_.gravity, 1e-9);
  const double rate = std::sqrt(g / l);
  dBodyID torso = ode_->bodies[0];
  const Pose p = pose(Part::kTorso);
  const Vector3d lateral = p.rotation * Vector3d::UnitY();
  // NOTE: the hinge angle grows as the split closes (see Build), hence the minus sign.
  return {p.position.z() / l, dBodyGetLinearVel(torso)[0] / std::sqrt(g * l), InterLegAngle(),
          -dJointGetHingeAngleRate(ode_->hip_split) / rate, std::asin(std::clamp(lateral.z(), -1.0, 1.0)),
          dBodyGetAngularVel(torso)[0] / rate};
}

void Simulation::Die(DeathReason r) {
  alive_ = false;
  death_ = r;
}

void Simulation::StepPhysicsOnly() {
  Ode& o = *ode_;
  for (SliderSpring& k : o.knee) k.BeforeStep();
  dWorldStep(o.world->get(), spec_.time_step);
  Collide();
}

void Simulation::Run() {
  while (Step()) {
  }
}

Pose Simulation::pose(Part p) const {
  dBodyID b = ode_->bodies[static_cast<int>(p)];
  return {ToEigen(dBodyGetPosition(b)), QuaternionOf(b)};
}

double Simulation::InterLegAngle() const {
  return ode_->hip_angle_offset - dJointGetHingeAngle(ode_->hip_split);
}

Eigen::Vector3d Simulation::FootPoint(Foot f) const {
  dBodyID b = ode_->bodies[f == Foot::kLeft ? 2 : 4];
  // The foot geom (when present) follows the lower capsule in geoms_, for the same part.
  for (std::size_t gi = 0; gi < geoms_.size(); ++gi) {
    const GeomInfo& g = geoms_[gi];
    if (g.part != (f == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight)) continue;
    if (spec_.feet && g.role == GeomRole::kFoot) return ToEigen(dGeomGetPosition(ode_->geoms[gi].get()));
    if (!spec_.feet && g.role == GeomRole::kLowerLeg) {
      const Vector3d axis = RotationOf(b).col(2);
      return ToEigen(dGeomGetPosition(ode_->geoms[gi].get())) - axis * (0.5 * spec_.lower.length);
    }
  }
  assert(false && "every lower leg has a ground geom");
  return Vector3d::Zero();
}

double Simulation::FootHeight(Foot f) const {
  const Part part = f == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight;
  double lowest = 1e300;
  for (std::size_t gi = 0; gi < geoms_.size(); ++gi) {
    const GeomInfo& g = geoms_[gi];
    if (g.part != part) continue;
    dGeomID geom = ode_->geoms[gi].get();
    lowest = std::min(lowest, LowestPoint(g.shape, g.size, ToEigen(dGeomGetPosition(geom)),
                                          Matrix3FromOde(dGeomGetRotation(geom))));
  }
  return lowest;
}

EnergyTerms Simulation::energy() const {
  const Ode& o = *ode_;
  EnergyTerms e;
  dVector3 grav;
  dWorldGetGravity(o.world->get(), grav);
  const Vector3d gv = ToEigen(grav);
  for (dBodyID b : o.bodies) {
    dMass m;
    dBodyGetMass(b, &m);
    const Vector3d v = ToEigen(dBodyGetLinearVel(b));
    const Vector3d w = ToEigen(dBodyGetAngularVel(b));
    const Matrix3d r = RotationOf(b);
    const Matrix3d inertia = Matrix3FromOde(m.I);
    const Vector3d wb = r.transpose() * w;
    e.kinetic += 0.5 * m.mass * v.squaredNorm() + 0.5 * wb.dot(inertia * wb);
    e.potential -= m.mass * gv.dot(ToEigen(dBodyGetPosition(b)));
  }
  for (const SliderSpring& k : o.knee) e.elastic += k.Energy();
  const double dtheta = InterLegAngle() - spec_.hip_rest;
  e.elastic += 0.5 * spec_.hip_stiffness * dtheta * dtheta;
  for (const auto& c : o.made) e.elastic += 0.5 * spec_.contact_stiffness * c.depth * c.depth;
  return e;
}

Evaluation Simulation::Result(const FitnessDef& fitness) const {
  Evaluation r;
  r.steps = counter_.steps();
  r.distance = pose(Part::kTorso).position.x() - torso_x0_;
  r.lifetime = time_;
  r.avg_hip = time_ > 0 ? hip_integral_ / time_ : 0.0;
  r.avg_roll = time_ > 0 ? roll_integral_ / time_ : 0.0;
  const double v = time_ > 0 ? r.distance / time_ : 0.0;
  r.froude = v * v / (spec_.gravity * spec_.LegLength());
  r.flight_time = flight_time_;
  r.death = alive_ ? DeathReason::kTimeout : death_;
  r.energy = {initial_energy_, last_energy_, max_rise_};
  r.engine_messages = OdeMessageCount() - messages_at_start_;
  r.limit_cycle = AnalyzeLimitCycle(section_, def_.limit_cycle_tolerance);
  // gait: descriptors and class; a body still alive has not fallen (yet).
  r.gait = gait_.Summary(!alive_ && IsFall(death_));
  r.fitness = Fitness(r, fitness);
  return r;
}

}  // namespace pdw
