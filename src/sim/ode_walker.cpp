#include "sim/ode_walker.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

namespace pdw {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

// Joint error correction: ERP 0.2 is ODE's default; a tiny CFM keeps the direct solver regular.
constexpr double kJointErp = 0.2;
constexpr double kJointCfm = 1e-10;

}  // namespace

OdeWalker::OdeWalker(const BodyLayout& layout, const WalkerSpec& s) : spec_(s) {
  world_ = std::make_unique<OdeWorld>();
  dWorldID w = world_->get();
  dWorldSetGravity(w, s.gravity * std::sin(s.slope), 0.0, -s.gravity * std::cos(s.slope));
  dWorldSetERP(w, kJointErp);
  dWorldSetCFM(w, kJointCfm);
  contact_group_.reset(dJointGroupCreate(0));
  plane_.reset(dCreatePlane(nullptr, 0, 0, 1, 0));
  surface_ = MakeSurface({s.friction, s.contact_stiffness, s.contact_damping, s.time_step});

  // Bodies: ODE wants the body origin at the centre of mass, so each part's shapes are offset from it.
  for (int i = 0; i < kPartCount; ++i) {
    const PartLayout& p = layout.parts[i];
    dBodyID b = dBodyCreate(w);
    bodies_[i] = b;
    dMass mass;
    dMassSetZero(&mass);
    mass.mass = p.mass;
    ToOde(p.inertia, mass.I);
    dBodySetMass(b, &mass);
    const Vector3d pos = p.Com();
    dBodySetPosition(b, pos.x(), pos.y(), pos.z());
    dMatrix3 r;
    ToOde(p.frame, r);
    dBodySetRotation(b, r);

    for (const PieceLayout& piece : p.pieces) {
      dGeomID g = nullptr;
      switch (piece.shape) {
        case GeomInfo::Shape::kBox: g = dCreateBox(nullptr, piece.size.x(), piece.size.y(), piece.size.z()); break;
        case GeomInfo::Shape::kCapsule: g = dCreateCapsule(nullptr, piece.size.x(), piece.size.y()); break;
        case GeomInfo::Shape::kSphere: g = dCreateSphere(nullptr, piece.size.x()); break;
      }
      dGeomSetBody(g, b);
      const Vector3d off = piece.centre - p.com_local;
      dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
      if (!piece.rotation.isIdentity(0.0)) {
        dMatrix3 pr;
        ToOde(piece.rotation, pr);
        dGeomSetOffsetRotation(g, pr);
      }
      ode_geoms_.emplace_back(g);
      geoms_.push_back({piece.shape, piece.role, piece.side, static_cast<Part>(i), piece.size, off,
                        piece.rotation.isIdentity(0.0) ? Quaterniond::Identity() : Quaterniond(piece.rotation)});
    }
    dBodySetLinearVel(b, p.velocity.x(), p.velocity.y(), p.velocity.z());
    dBodySetAngularVel(b, p.angular_velocity.x(), p.angular_velocity.y(), p.angular_velocity.z());
  }

  const Vector3d& axis = layout.hip_axis;
  dBodyID torso = bodies_[static_cast<int>(Part::kTorso)];
  dBodyID ul = bodies_[static_cast<int>(Part::kUpperLeft)], ll = bodies_[static_cast<int>(Part::kLowerLeft)];
  dBodyID ur = bodies_[static_cast<int>(Part::kUpperRight)], lr = bodies_[static_cast<int>(Part::kLowerRight)];
  hip_torso_ = dJointCreateHinge(w, nullptr);
  dJointAttach(hip_torso_, ul, torso);
  dJointSetHingeAnchor(hip_torso_, layout.hip_point[0].x(), layout.hip_point[0].y(), layout.hip_point[0].z());
  dJointSetHingeAxis(hip_torso_, axis.x(), axis.y(), axis.z());
  // NOTE: the right leg hangs from the left leg, not from the torso. Both legs still turn about the
  // one hip axis, but the angle between them is now one joint's angle, whose stop carries the hip
  // spring implicitly. Two hinges to the torso plus a spring would need an explicit torque.
  hip_split_ = dJointCreateHinge(w, nullptr);
  dJointAttach(hip_split_, ul, ur);
  dJointSetHingeAnchor(hip_split_, layout.hip_point[1].x(), layout.hip_point[1].y(), layout.hip_point[1].z());
  dJointSetHingeAxis(hip_split_, axis.x(), axis.y(), axis.z());
  // The hinge reads 0 now, and grows as the left leg turns positively about +y relative to the
  // right, which closes the split: InterLegAngle = split0 - hinge angle.
  hip_angle_offset_ = s.split0;
  SetHingeSpring(hip_split_, s.hip_stiffness, s.hip_damping, hip_angle_offset_ - s.hip_rest, s.time_step);

  if (s.torso_stiffness > 0 || s.torso_damping > 0) {
    // Each part's inertia about the hip axis, as laid out (the leg springs' travel is ignored).
    const auto about_axis = [&](Part part) {
      const PartLayout& p = layout.part(part);
      const Vector3d r = p.Com() - layout.hip_point[0];
      return axis.dot(p.frame * p.inertia * p.frame.transpose() * axis) + p.mass * axis.cross(r).squaredNorm();
    };
    const double torso_i = about_axis(Part::kTorso);
    const double left_i = about_axis(Part::kUpperLeft) + about_axis(Part::kLowerLeft);
    const double right_i = about_axis(Part::kUpperRight) + about_axis(Part::kLowerRight);
    torso_mode_inverse_inertia_ = 1.0 / torso_i + 0.25 / left_i + 0.25 / right_i;
  }

  for (int leg = 0; leg < 2; ++leg) {
    dJointID j = dJointCreateSlider(w, nullptr);
    dJointAttach(j, leg == 0 ? ul : ur, leg == 0 ? ll : lr);
    const Vector3d up = layout.leg_frame[leg].col(2);  // from foot to hip: extension is positive
    dJointSetSliderAxis(j, up.x(), up.y(), up.z());
    knee_[leg] = SliderSpring(j, s.leg_stiffness, s.leg_damping, s.leg_compression_max, s.leg_extension_max, s.time_step);
    if (s.rigid_legs) {
      // Locked at the rest length: equal stops make a bilateral constraint, hard like the joints.
      dJointSetSliderParam(j, dParamLoStop, 0.0);
      dJointSetSliderParam(j, dParamHiStop, 0.0);
      dJointSetSliderParam(j, dParamStopERP, kJointErp);
      dJointSetSliderParam(j, dParamStopCFM, kJointCfm);
    }
  }

  if (s.planar) {
    // NOTE: ODE's dJointCreatePlane2D holds a body in the world's z = 0 plane, which here is the
    // incline, not the sagittal plane y = const. So the torso is held to the world by velocity
    // constraints solved with everything else in each step (an LMotor on y, an AMotor on x and z,
    // zero target speed, unbounded force): the out-of-plane forces are the constraint's, as in the
    // planar model, and no out-of-plane motion is integrated. A velocity constraint leaves only the
    // solver's rounding to drift; HoldPlane() sets that back after every step (plane_correction()).
    // The legs follow the torso through the hip hinges.
    plane_slide_ = dJointCreateLMotor(w, nullptr);
    dJointAttach(plane_slide_, torso, nullptr);
    dJointSetLMotorNumAxes(plane_slide_, 1);
    dJointSetLMotorAxis(plane_slide_, 0, 0, 0.0, 1.0, 0.0);
    dJointSetLMotorParam(plane_slide_, dParamVel, 0.0);
    dJointSetLMotorParam(plane_slide_, dParamFMax, dInfinity);
    plane_turn_ = dJointCreateAMotor(w, nullptr);
    dJointAttach(plane_turn_, torso, nullptr);
    dJointSetAMotorMode(plane_turn_, dAMotorUser);
    dJointSetAMotorNumAxes(plane_turn_, 2);
    dJointSetAMotorAxis(plane_turn_, 0, 0, 1.0, 0.0, 0.0);
    dJointSetAMotorAxis(plane_turn_, 1, 0, 0.0, 0.0, 1.0);
    dJointSetAMotorParam(plane_turn_, dParamVel, 0.0);
    dJointSetAMotorParam(plane_turn_, dParamFMax, dInfinity);
    dJointSetAMotorParam(plane_turn_, dParamVel2, 0.0);
    dJointSetAMotorParam(plane_turn_, dParamFMax2, dInfinity);
    for (int i = 0; i < kPartCount; ++i) plane_y_[i] = layout.parts[i].Com().y();
  }
  hits_.resize(ode_geoms_.size() * kMaxContactsPerShape);
  hit_count_.resize(ode_geoms_.size());
}

void OdeWalker::HoldPlane() {
  double worst = 0;
  for (int i = 0; i < kPartCount; ++i) {
    dBodyID b = bodies_[i];
    const Vector3d p = ToEigen(dBodyGetPosition(b)), v = ToEigen(dBodyGetLinearVel(b)),
                   w = ToEigen(dBodyGetAngularVel(b));
    const dReal* q = dBodyGetQuaternion(b);  // (w, x, y, z)
    worst = std::max({worst, std::abs(p.y() - plane_y_[i]), std::abs(v.y()), std::abs(w.x()), std::abs(w.z()),
                      std::abs(q[1]), std::abs(q[3])});
    // The nearest pure turn about y: the angle of the body's z axis in the x-z plane.
    const Matrix3d r = RotationOf(b);
    const double turn = std::atan2(r(0, 2), r(2, 2));
    const dQuaternion held = {std::cos(0.5 * turn), 0.0, std::sin(0.5 * turn), 0.0};
    dBodySetPosition(b, p.x(), plane_y_[i], p.z());
    dBodySetLinearVel(b, v.x(), 0.0, v.z());
    dBodySetAngularVel(b, 0.0, w.y(), 0.0);
    dBodySetQuaternion(b, held);
  }
  plane_correction_ = worst;
}

void OdeWalker::UpdateSwinging(const std::array<bool, 2>& touching) {
  const std::array<double, 2> x = {FootPoint(Foot::kLeft).x(), FootPoint(Foot::kRight).x()};
  for (int f = 0; f < 2; ++f) {
    // Free again once it has passed the stance foot and come up through the incline.
    if (swinging_[f] && x[f] > x[1 - f] && FootHeight(static_cast<Foot>(f)) > 0.0) swinging_[f] = false;
  }
  for (int f = 0; f < 2; ++f) {
    const int g = 1 - f;
    // The other foot touched down ahead of this one: this one is now the swing foot.
    if (!swinging_[f] && !swinging_[g] && touching[g] && x[f] < x[g]) swinging_[f] = true;
  }
}

OdeWalker::~OdeWalker() {
  // Joints and bodies belong to the world; geoms must go before it (they hold body pointers).
  ode_geoms_.clear();
  plane_.reset();
  contact_group_.reset();
  world_.reset();
}

const ContactPass& OdeWalker::Collide() { return Collide(spec_.time_step); }

const ContactPass& OdeWalker::Collide(double time_step) {
  // The soft contact's ERP and CFM depend on the step they will be integrated over.
  const dSurfaceParameters surface =
      time_step == spec_.time_step
          ? surface_
          : MakeSurface({spec_.friction, spec_.contact_stiffness, spec_.contact_damping, time_step});
  dJointGroupEmpty(contact_group_.get());
  made_.clear();
  pass_ = ContactPass{};
  pass_.geom_touches.assign(ode_geoms_.size(), 0);
  // Every shape first, then the joints: the swing rule needs to know which feet touch.
  std::array<bool, 2> touching{};
  for (std::size_t gi = 0; gi < ode_geoms_.size(); ++gi) {
    hit_count_[gi] = dCollide(ode_geoms_[gi].get(), plane_.get(), kMaxContactsPerShape,
                              &hits_[gi * kMaxContactsPerShape], sizeof(dContactGeom));
    const GeomRole role = geoms_[gi].role;
    if (hit_count_[gi] > 0 && (role == GeomRole::kLowerLeg || role == GeomRole::kFoot)) {
      touching[geoms_[gi].part == Part::kLowerLeft ? 0 : 1] = true;
    }
  }
  if (spec_.ignore_scuffing) UpdateSwinging(touching);
  for (std::size_t gi = 0; gi < ode_geoms_.size(); ++gi) {
    const int n = hit_count_[gi];
    if (n == 0) continue;
    const dContactGeom* buf = &hits_[gi * kMaxContactsPerShape];
    const GeomInfo& info = geoms_[gi];
    const int foot = (info.role == GeomRole::kLowerLeg || info.role == GeomRole::kFoot)
                         ? (info.part == Part::kLowerLeft ? 0 : 1)
                         : -1;
    if (foot >= 0 && swinging_[foot]) continue;  // passes through the incline (ignore_scuffing)
    pass_.geom_touches[gi] = 1;
    pass_.any = true;
    if (info.role == GeomRole::kTorso || info.role == GeomRole::kUpperLeg || info.role == GeomRole::kArm) {
      if (!pass_.forbidden) pass_.forbidden_role = info.role;
      pass_.forbidden = true;
    }
    // NOTE: ODE's primitive-plane colliders report at most their own number of points (a box 4, a
    // capsule 2, a sphere 1) so the per-shape buffer cannot overflow; the body's buffer can.
    for (int k = 0; k < n; ++k) {
      if (static_cast<int>(made_.size()) >= kMaxContacts) {
        ++pass_.dropped;
        continue;
      }
      dContact c{};
      c.surface = surface;
      c.geom = buf[k];
      dJointID j = dJointCreateContact(world_->get(), contact_group_.get(), &c);
      dJointAttach(j, dGeomGetBody(buf[k].g1), dGeomGetBody(buf[k].g2));
      dJointSetFeedback(j, &feedback_[made_.size()]);
      made_.push_back({foot, buf[k].depth});
      pass_.points.push_back(ToEigen(buf[k].pos));
      if (foot >= 0) {
        dVector3 v;
        dBodyGetPointVel(dGeomGetBody(buf[k].g1), buf[k].pos[0], buf[k].pos[1], buf[k].pos[2], v);
        pass_.foot_slip_sum[foot] += std::hypot(v[0], v[1]);
        ++pass_.foot_contacts[foot];
      }
    }
  }
  return pass_;
}

void OdeWalker::Step() { StepBy(spec_.time_step); }

void OdeWalker::StepBy(double h) {
  const bool other = h != spec_.time_step;
  // The implicit springs' ERP and CFM depend on the step, like the contacts' (see Collide).
  if (other) SetSpringsFor(h);
  if (!spec_.rigid_legs) {
    for (SliderSpring& k : knee_) k.BeforeStep();
  }
  if (torso_mode_inverse_inertia_ > 0) AddTorsoSpringTorques(h);
  dWorldStep(world_->get(), h);
  if (other) SetSpringsFor(spec_.time_step);
  if (spec_.planar) HoldPlane();
  foot_load_ = {0.0, 0.0};
  for (std::size_t k = 0; k < made_.size(); ++k) {
    if (made_[k].foot < 0) continue;
    // The contact normal is the plane's +z; f1 is the force on the foot's body.
    foot_load_[made_[k].foot] += std::max(0.0, feedback_[k].f1[2]);
  }
}

void OdeWalker::SetSpringsFor(double h) {
  SetHingeSpring(hip_split_, spec_.hip_stiffness, spec_.hip_damping, hip_angle_offset_ - spec_.hip_rest, h);
  // NOTE: locked legs (rigid_legs) keep their hard stops: no spring to re-time.
  if (!spec_.rigid_legs) {
    for (SliderSpring& k : knee_) k.SetTimeStep(h);
  }
}

// The torso's pitch relative to the left leg is minus hip_torso_'s angle (it grows as the left leg
// turns positively relative to the torso); the legs' bisector is half the split from the left leg.
double OdeWalker::TorsoFromBisector() const {
  return -dJointGetHingeAngle(hip_torso_) + 0.5 * dJointGetHingeAngle(hip_split_);
}
double OdeWalker::TorsoFromBisectorRate() const {
  return -dJointGetHingeAngleRate(hip_torso_) + 0.5 * dJointGetHingeAngleRate(hip_split_);
}

void OdeWalker::AddTorsoSpringTorques(double h) {
  // The bisecting spring couples three bodies, so no ODE joint stop can carry it as the hip and leg
  // springs are carried: it is a torque tau on the torso and -tau/2 on each leg. In its own mode
  // (inertia I, the legs free), with Omega = k h^2 / I and theta = max(0, 1 - 1/Omega),
  //   tau = -k (d + theta h v) - c v, with v the rate d' at the end of the step (v = d' + h tau / I:
  //   ODE's step is symplectic Euler), so
  //   tau = -(k d + (c + theta k h) d') / (1 + (c h + theta k h^2) / I).
  // For Omega <= 1 (theta = 0) the spring is symplectic Euler's, whose energy error stays bounded,
  // where an implicit spring (theta = 1, as ODE's ERP/CFM make the hip and leg springs) would damp
  // the mode by about 2 pi omega h a period. A stiffer spring on a light torso gets theta > 0 and
  // stays stable (|eigenvalue|^2 = 1/Omega) where an explicit one would blow up at omega h = 2.
  // The damper is always taken at the end of the step, so it cannot overshoot.
  const double k = spec_.torso_stiffness, c = spec_.torso_damping, inv_i = torso_mode_inverse_inertia_;
  const double omega2 = k * h * h * inv_i;
  const double theta = omega2 > 1.0 ? 1.0 - 1.0 / omega2 : 0.0;
  const double d = TorsoFromBisector(), rate = TorsoFromBisectorRate();
  const double tau = -(k * d + (c + theta * k * h) * rate) / (1.0 + (c * h + theta * k * h * h) * inv_i);
  dVector3 a;
  dJointGetHingeAxis(hip_torso_, a);
  dBodyAddTorque(bodies_[static_cast<int>(Part::kTorso)], tau * a[0], tau * a[1], tau * a[2]);
  for (Part leg : {Part::kUpperLeft, Part::kUpperRight}) {
    dBodyAddTorque(bodies_[static_cast<int>(leg)], -0.5 * tau * a[0], -0.5 * tau * a[1], -0.5 * tau * a[2]);
  }
}

Pose OdeWalker::pose(Part p) const {
  dBodyID b = bodies_[static_cast<int>(p)];
  return {ToEigen(dBodyGetPosition(b)), QuaternionOf(b)};
}
Vector3d OdeWalker::linear_velocity(Part p) const { return ToEigen(dBodyGetLinearVel(bodies_[static_cast<int>(p)])); }
Vector3d OdeWalker::angular_velocity(Part p) const { return ToEigen(dBodyGetAngularVel(bodies_[static_cast<int>(p)])); }

double OdeWalker::InterLegAngle() const { return hip_angle_offset_ - dJointGetHingeAngle(hip_split_); }
// NOTE: the hinge angle grows as the split closes (see the constructor), hence the minus sign.
double OdeWalker::InterLegRate() const { return -dJointGetHingeAngleRate(hip_split_); }

Vector3d OdeWalker::FootPoint(Foot f) const {
  const Part part = f == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight;
  dBodyID b = bodies_[static_cast<int>(part)];
  // The foot geom (when present) follows the lower capsule in geoms_, for the same part.
  for (std::size_t gi = 0; gi < geoms_.size(); ++gi) {
    const GeomInfo& g = geoms_[gi];
    if (g.part != part) continue;
    if (spec_.feet && g.role == GeomRole::kFoot) return ToEigen(dGeomGetPosition(ode_geoms_[gi].get()));
    if (!spec_.feet && g.role == GeomRole::kLowerLeg) {
      const Vector3d axis = RotationOf(b).col(2);
      return ToEigen(dGeomGetPosition(ode_geoms_[gi].get())) - axis * (0.5 * spec_.lower.length);
    }
  }
  assert(false && "every lower leg has a ground geom");
  return Vector3d::Zero();
}

double OdeWalker::GeomHeight(std::size_t gi) const {
  const GeomInfo& g = geoms_[gi];
  dGeomID geom = ode_geoms_[gi].get();
  return LowestPointOf(g.shape, g.size, ToEigen(dGeomGetPosition(geom)), Matrix3FromOde(dGeomGetRotation(geom)));
}

double OdeWalker::FootHeight(Foot f) const {
  const Part part = f == Foot::kLeft ? Part::kLowerLeft : Part::kLowerRight;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t gi = 0; gi < geoms_.size(); ++gi) {
    const GeomInfo& g = geoms_[gi];
    if (g.part != part) continue;
    dGeomID geom = ode_geoms_[gi].get();
    lowest = std::min(lowest, LowestPointOf(g.shape, g.size, ToEigen(dGeomGetPosition(geom)),
                                            Matrix3FromOde(dGeomGetRotation(geom))));
  }
  return lowest;
}

EnergyTerms OdeWalker::Energy() const {
  EnergyTerms e;
  dVector3 grav;
  dWorldGetGravity(world_->get(), grav);
  const Vector3d gv = ToEigen(grav);
  for (dBodyID b : bodies_) {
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
  for (const SliderSpring& k : knee_) e.elastic += k.Energy();
  const double dtheta = InterLegAngle() - spec_.hip_rest;
  e.elastic += 0.5 * spec_.hip_stiffness * dtheta * dtheta;
  const double dtorso = TorsoFromBisector();
  e.elastic += 0.5 * spec_.torso_stiffness * dtorso * dtorso;
  for (const Made& c : made_) e.elastic += 0.5 * spec_.contact_stiffness * c.depth * c.depth;
  return e;
}

double OdeWalker::FastestLinear() const {
  double fastest = 0.0;
  for (dBodyID b : bodies_) fastest = std::max(fastest, ToEigen(dBodyGetLinearVel(b)).norm());
  return fastest;
}

OdeBodiesState OdeWalker::ReadBodies() const {
  OdeBodiesState s;
  for (int i = 0; i < kPartCount; ++i) {
    dBodyID b = bodies_[i];
    OdeBodiesState::Body& out = s.bodies[i];
    std::memcpy(out.position.data(), dBodyGetPosition(b), sizeof(double) * 3);
    std::memcpy(out.quaternion.data(), dBodyGetQuaternion(b), sizeof(double) * 4);
    std::memcpy(out.linear_velocity.data(), dBodyGetLinearVel(b), sizeof(double) * 3);
    std::memcpy(out.angular_velocity.data(), dBodyGetAngularVel(b), sizeof(double) * 3);
  }
  s.swinging = swinging_;
  return s;
}

OdeBodiesState OdeWalker::SaveBodies() {
  const OdeBodiesState s = ReadBodies();
  RestoreBodies(s);  // see the NOTE in the header: this world now is exactly what a restore gives
  return s;
}

void OdeWalker::RestoreBodies(const OdeBodiesState& s) {
  for (int i = 0; i < kPartCount; ++i) {
    dBodyID b = bodies_[i];
    const OdeBodiesState::Body& in = s.bodies[i];
    dBodySetPosition(b, in.position[0], in.position[1], in.position[2]);
    dBodySetQuaternion(b, in.quaternion.data());
    dBodySetLinearVel(b, in.linear_velocity[0], in.linear_velocity[1], in.linear_velocity[2]);
    dBodySetAngularVel(b, in.angular_velocity[0], in.angular_velocity[1], in.angular_velocity[2]);
  }
  swinging_ = s.swinging;
}

}  // namespace pdw
