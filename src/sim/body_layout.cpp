#include "sim/body_layout.hpp"

#include <algorithm>
#include <limits>

#include <ode/mass.h>

#include "sim/ode_support.hpp"

namespace pdw {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d RotX(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitX()).toRotationMatrix(); }
Matrix3d RotY(double a) { return Eigen::AngleAxisd(a, Vector3d::UnitY()).toRotationMatrix(); }

// A quarter turn about x that takes local z onto y (and y onto -z), exact where RotX(pi/2) would
// leave rounding in its zeros.
const Matrix3d kZOntoY = (Matrix3d() << 1, 0, 0, 0, 0, 1, 0, -1, 0).finished();

Vector3d CentreOfMass(const std::vector<PieceLayout>& pieces) {
  Vector3d c = Vector3d::Zero();
  double m = 0;
  for (const auto& p : pieces) {
    c += p.mass * p.centre;
    m += p.mass;
  }
  return m > 0 ? Vector3d(c / m) : Vector3d::Zero();
}

/// Mass and inertia about `com` of a part's pieces, with ODE's formulas for each solid.
void MassProperties(PartLayout& part) {
  dMass total;
  dMassSetZero(&total);
  for (const auto& piece : part.pieces) {
    dMass m;
    switch (piece.shape) {
      case GeomInfo::Shape::kBox: dMassSetBoxTotal(&m, piece.mass, piece.size.x(), piece.size.y(), piece.size.z()); break;
      case GeomInfo::Shape::kCapsule: dMassSetCapsuleTotal(&m, piece.mass, 3, piece.size.x(), piece.size.y()); break;
      case GeomInfo::Shape::kSphere: dMassSetSphereTotal(&m, piece.mass, piece.size.x()); break;
    }
    if (!piece.rotation.isIdentity(0.0)) {
      dMatrix3 r;
      ToOde(piece.rotation, r);
      dMassRotate(&m, r);
    }
    const Vector3d off = piece.centre - part.com_local;
    dMassTranslate(&m, off.x(), off.y(), off.z());
    dMassAdd(&total, &m);
  }
  // NOTE: dMassAdd leaves the centre at ~0 up to rounding; ODE requires it exactly at the body's
  // origin, and moving it there adjusts the inertia by the parallel-axis term of that rounding.
  dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
  part.mass = total.mass;
  part.inertia = Matrix3FromOde(total.I);
}

}  // namespace

double LowestPointOf(GeomInfo::Shape shape, const Vector3d& size, const Vector3d& centre, const Matrix3d& rot) {
  switch (shape) {
    case GeomInfo::Shape::kSphere: return centre.z() - size.x();
    case GeomInfo::Shape::kCapsule: {
      const Vector3d half = rot.col(2) * (0.5 * size.y());
      return std::min(centre.z() + half.z(), centre.z() - half.z()) - size.x();
    }
    case GeomInfo::Shape::kBox: {
      double lowest = std::numeric_limits<double>::infinity();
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

double BodyLayout::LowestPoint() const {
  double lowest = std::numeric_limits<double>::infinity();
  for (const PartLayout& p : parts) {
    for (const PieceLayout& piece : p.pieces) {
      lowest = std::min(lowest, LowestPointOf(piece.shape, piece.size, p.origin + p.frame * piece.centre,
                                              p.frame * piece.rotation));
    }
  }
  return lowest;
}

BodyLayout LayOutBody(const WalkerSpec& s) {
  BodyLayout body;
  // The whole body before it is lowered onto the incline: the hip centre at the origin, rolled
  // about the slope's x axis (positive tilts to the right) and pitched about y (positive leans downhill).
  const Matrix3d body_rot = RotX(-s.roll0) * RotY(s.pitch0);
  body.leg_frame = {body_rot * RotY(-0.5 * s.split0), body_rot * RotY(0.5 * s.split0)};
  body.hip_point = {body_rot * Vector3d(0, 0.5 * s.hip_width, 0), body_rot * Vector3d(0, -0.5 * s.hip_width, 0)};
  body.hip_axis = body_rot.col(1);

  PartLayout& torso = body.parts[static_cast<int>(Part::kTorso)];
  torso.origin = Vector3d::Zero();
  torso.frame = body_rot;
  torso.pieces.push_back({GeomInfo::Shape::kBox, GeomRole::kTorso, Side::kCentre, Vector3d::Constant(s.torso_side),
                          Vector3d(0, 0, s.torso_height), s.torso_mass});
  for (int leg = 0; leg < 2; ++leg) {
    const Side side = leg == 0 ? Side::kLeft : Side::kRight;
    const Side opposite = leg == 0 ? Side::kRight : Side::kLeft;
    PartLayout& up = body.parts[static_cast<int>(leg == 0 ? Part::kUpperLeft : Part::kUpperRight)];
    PartLayout& low = body.parts[static_cast<int>(leg == 0 ? Part::kLowerLeft : Part::kLowerRight)];
    up.origin = low.origin = body.hip_point[leg];
    up.frame = low.frame = body.leg_frame[leg];
    up.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kUpperLeg, side, Vector3d(s.upper.radius, s.upper.length, 0),
                         Vector3d(0, 0, -0.5 * s.upper.length), s.upper.mass});
    // The arm on the opposite side is fixed to this leg: it swings with it, against its own-side leg.
    if (s.arm.mass > 0 && s.arm.length >= 0) {
      const double y = (leg == 0 ? -1.0 : 1.0) * (s.arm_offset + 0.5 * s.hip_width);
      up.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kArm, opposite, Vector3d(s.arm.radius, s.arm.length, 0),
                           Vector3d(0, y, -0.5 * s.arm.length), s.arm.mass});
    }
    low.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kLowerLeg, side, Vector3d(s.lower.radius, s.lower.length, 0),
                          Vector3d(0, 0, -s.upper.length - 0.5 * s.lower.length), s.lower.mass});
    if (s.feet) {
      const Vector3d centre(s.foot_forward, 0, -s.upper.length - s.lower.length - s.foot_drop);
      if (s.foot_width > 0) {
        // A wide foot: its capsule's axis (local z) turned onto the leg frame's y, the hip axis.
        low.pieces.push_back({GeomInfo::Shape::kCapsule, GeomRole::kFoot, side, Vector3d(s.foot_radius, s.foot_width, 0),
                              centre, s.foot_mass, kZOntoY});
      } else {
        low.pieces.push_back({GeomInfo::Shape::kSphere, GeomRole::kFoot, side, Vector3d(s.foot_radius, 0, 0), centre,
                              s.foot_mass});
      }
    }
  }

  // Lower the body until its lowest point is drop_height above the incline: resting, not dropped.
  body.lift = s.drop_height - body.LowestPoint();
  const Vector3d lift(0, 0, body.lift);
  for (PartLayout& p : body.parts) p.origin += lift;
  for (Vector3d& hp : body.hip_point) hp += lift;

  // Point masses (the 2D literature's compass gait): the hip's mass at the hip centre, each leg's
  // at leg_mass_position of the leg length below the hip. A leg is two ODE bodies (upper, lower) held
  // rigid by its locked slider; both get their own share at the same point, so the rigid leg is one
  // point mass whatever the split.
  const Vector3d leg_point(0, 0, -s.leg_mass_position * s.LegLength());
  for (int i = 0; i < kPartCount; ++i) {
    PartLayout& p = body.parts[i];
    if (s.point_masses) {
      p.com_local = i == static_cast<int>(Part::kTorso) ? Vector3d(0, 0, s.torso_height) : leg_point;
      p.mass = 0;
      for (const PieceLayout& piece : p.pieces) p.mass += piece.mass;
      // NOTE: a point has no inertia about itself, but ODE needs a positive-definite one.
      p.inertia = Matrix3d::Identity() * s.point_inertia;
    } else {
      p.com_local = CentreOfMass(p.pieces);
      MassProperties(p);
    }
    // Launch state (optional genes): the whole body moves down the slope, the legs scissor apart
    // about the hip axis (the left leg's angle is -split/2, the right's +split/2).
    p.velocity = Vector3d(s.speed0, 0, 0);
    if (i != static_cast<int>(Part::kTorso)) {
      const bool left = i <= static_cast<int>(Part::kLowerLeft);
      p.angular_velocity = body_rot.col(1) * ((left ? -0.5 : 0.5) * s.split_rate0);
      p.velocity += p.angular_velocity.cross(p.Com() - p.origin);
    }
  }
  return body;
}

}  // namespace pdw
