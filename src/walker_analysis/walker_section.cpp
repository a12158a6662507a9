#include "walker_analysis/walker_section.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace pdw {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

constexpr int kTorso = static_cast<int>(Part::kTorso);
constexpr int kUpperLeft = static_cast<int>(Part::kUpperLeft);
constexpr int kLowerLeft = static_cast<int>(Part::kLowerLeft);
constexpr int kUpperRight = static_cast<int>(Part::kUpperRight);
constexpr int kLowerRight = static_cast<int>(Part::kLowerRight);

// A rigid body's state with Eigen types.
struct Rigid {
  Vector3d c;   // centre of mass
  Matrix3d r;   // body frame to slope frame
  Vector3d v, w;
};

Rigid FromOde(const OdeBodiesState::Body& b) {
  const Quaterniond q(b.quaternion[0], b.quaternion[1], b.quaternion[2], b.quaternion[3]);
  return {Vector3d(b.position.data()), q.normalized().toRotationMatrix(), Vector3d(b.linear_velocity.data()),
          Vector3d(b.angular_velocity.data())};
}

OdeBodiesState::Body ToOde(const Rigid& s) {
  Quaterniond q(s.r);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // one of the two quaternions of a rotation, always the same
  return {{s.c.x(), s.c.y(), s.c.z()}, {q.w(), q.x(), q.y(), q.z()}, {s.v.x(), s.v.y(), s.v.z()},
          {s.w.x(), s.w.y(), s.w.z()}};
}

// The rotation vector of a rotation (axis times angle, angle in [0, pi]).
Vector3d Log(const Matrix3d& r) {
  Quaterniond q(r);
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const double s = q.vec().norm();
  // NOTE: 2 atan2(s, w) / s tends to 2 / w as s -> 0; the limit keeps the coordinate smooth there.
  const double k = s > 1e-12 ? 2.0 * std::atan2(s, q.w()) / s : 2.0 / q.w();
  return k * q.vec();
}

Matrix3d Exp(const Vector3d& v) {
  const double angle = v.norm();
  if (angle == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

// The angle of rotation `q` about unit `axis` (the twist part of a swing-twist split).
double TwistAngle(const Matrix3d& q, const Vector3d& axis) {
  Quaterniond qq(q);
  if (qq.w() < 0) qq.coeffs() = -qq.coeffs();
  return 2.0 * std::atan2(qq.vec().dot(axis), qq.w());
}

}  // namespace

WalkerSection::WalkerSection(const WalkerSpec& spec, Foot foot, const OdeBodiesState& reference)
    : spec_(spec), foot_(foot) {
  length_ = spec.LegLength();
  speed_ = std::sqrt(spec.gravity * length_);
  rate_ = std::sqrt(spec.gravity / length_);
  const BodyLayout layout = LayOutBody(spec);
  auto com = [&](int p) { return layout.parts[p].Com(); };
  auto frame = [&](int p) -> const Matrix3d& { return layout.parts[p].frame; };
  auto hinge = [&](int parent, int child, const Vector3d& anchor) {
    const Matrix3d& fp = frame(parent);
    return Hinge{parent, child, fp.transpose() * (anchor - com(parent)), (fp.transpose() * layout.hip_axis).normalized(),
                 fp.transpose() * frame(child), fp.transpose() * (com(child) - com(parent))};
  };
  hip_ = hinge(kUpperLeft, kTorso, layout.hip_point[0]);
  split_ = hinge(kUpperLeft, kUpperRight, layout.hip_point[1]);
  for (int leg = 0; leg < 2; ++leg) {
    const int parent = leg == 0 ? kUpperLeft : kUpperRight, child = leg == 0 ? kLowerLeft : kLowerRight;
    const Matrix3d& fp = frame(parent);
    // NOTE: the axis points from the hip to the foot, so that extension is positive as in OdeWalker.
    sliders_[leg] = {parent, child, -(fp.transpose() * layout.leg_frame[leg].col(2)).normalized(),
                     fp.transpose() * frame(child), fp.transpose() * (com(child) - com(parent))};
    const PartLayout& lower = layout.parts[child];
    for (const PieceLayout& piece : lower.pieces) {
      foot_pieces_[leg].push_back({piece.shape, piece.size, piece.centre - lower.com_local, piece.rotation});
    }
  }
  const Rigid leg = FromOde(reference.bodies[kUpperLeft]);
  const Rigid torso = FromOde(reference.bodies[kTorso]);
  reference_ = leg.r;
  torso_spin_ = torso.w.dot(leg.r * hip_.axis);

  // The coordinates the body can move in (see the header). In the plane the slope frame's y is the
  // hip axis: rotations about it and velocities in x, z are all that is left of the root's.
  const bool rigid = spec.rigid_legs || spec.point_masses;
  pinned_ = spec.planar && rigid;
  // A spring or gravity off the axle turns the torso; a damper alone only slows its spin.
  torso_angle_kept_ = spec.torso_stiffness != 0 || spec.torso_height != 0;
  torso_rate_kept_ = torso_angle_kept_ || spec.torso_damping != 0;
  for (int i = 0; i < kFullSize; ++i) {
    const bool out_of_plane = i == 0 || i == 2 || i == kLegVy || i == 9 || i == 11;
    const bool slider = i == 4 || i == 5 || i == 13 || i == 14;
    const bool follows_contact = i == 1 || i == kLegVx || i == 8;  // the pitch and the root's velocity
    const bool torso_symmetry = (i == kTorsoAngle && !torso_angle_kept_) || (i == kTorsoRate && !torso_rate_kept_);
    if ((spec.planar && out_of_plane) || (rigid && slider) || (pinned_ && follows_contact) || torso_symmetry) continue;
    kept_.push_back(i);
  }
  fixed_ = ReduceFull(reference);
  if (spec.planar) {
    for (int i : {0, 2, kLegVy, 9, 11}) fixed_(i) = 0.0;
  }
  if (pinned_) stance_depth_ = FootHeight(reference, Other(foot)) - FootHeight(reference, foot);
}

Eigen::VectorXd WalkerSection::PushDirection(int full) const {
  if (!pinned_) {
    const int i = IndexOf(full);
    if (i < 0) return {};
    Eigen::VectorXd d = Eigen::VectorXd::Zero(size());
    d(i) = 1.0;
    return d;
  }
  if (full != kLegVx) return {};
  // In the plane every angular velocity is along the slope's y, and a positive rate of the stance
  // leg moves the hip (above the foot) down the slope; the hip's speed changes by l times it, so
  // in the scaled units the rate changes by the push's size. The split's rate is the right leg's
  // rate minus the left's, along the split axis (+-y).
  const double a = (reference_ * split_.axis).y() > 0 ? 1.0 : -1.0;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(size());
  if (Other(foot_) == Foot::kLeft) {
    d(IndexOf(10)) = 1.0;  // the left leg stands: its rate up, the right's kept
    d(IndexOf(12)) = -a;
    // and the torso's spin kept: its rate relative to the left leg goes down by the leg's.
    if (torso_rate_kept_) d(IndexOf(kTorsoRate)) = (reference_ * hip_.axis).y() > 0 ? -1.0 : 1.0;
  } else {
    d(IndexOf(12)) = a;  // the right leg stands: its rate up through the split's
  }
  return d;
}

int WalkerSection::IndexOf(int full) const {
  const auto it = std::find(kept_.begin(), kept_.end(), full);
  return it == kept_.end() ? -1 : static_cast<int>(it - kept_.begin());
}

std::vector<std::string> WalkerSection::Names() const {
  std::vector<std::string> names;
  for (int i : kept_) names.push_back(CoordinateNames()[i]);
  return names;
}

double WalkerSection::FootHeight(const OdeBodiesState& bodies, Foot foot) const {
  const int f = static_cast<int>(foot);
  const Rigid lower = FromOde(bodies.bodies[f == 0 ? kLowerLeft : kLowerRight]);
  double lowest = std::numeric_limits<double>::infinity();
  for (const Piece& p : foot_pieces_[f]) {
    lowest = std::min(lowest, LowestPointOf(p.shape, p.size, lower.c + lower.r * p.centre, lower.r * p.rotation));
  }
  return lowest;
}

Eigen::VectorXd WalkerSection::Reduce(const OdeBodiesState& bodies) const {
  const Eigen::VectorXd full = ReduceFull(bodies);
  Eigen::VectorXd x(size());
  for (int i = 0; i < size(); ++i) x(i) = full(kept_[i]);
  return x;
}

Eigen::VectorXd WalkerSection::ReduceFull(const OdeBodiesState& bodies) const {
  std::array<Rigid, kPartCount> b;
  for (int i = 0; i < kPartCount; ++i) b[i] = FromOde(bodies.bodies[i]);
  const Rigid& leg = b[kUpperLeft];
  Eigen::VectorXd x(kFullSize);
  x.segment<3>(0) = Log(leg.r * reference_.transpose());
  // The split hinge's angle plus the launch split is the inter-leg angle: the right leg turning
  // forward about the hip axis relative to the left closes the split.
  const Rigid& right = b[kUpperRight];
  x(3) = spec_.split0 + TwistAngle(leg.r.transpose() * right.r * split_.rotation.transpose(), split_.axis);
  x(12) = (right.w - leg.w).dot(leg.r * split_.axis) / rate_;
  for (int f = 0; f < 2; ++f) {
    const Slider& s = sliders_[f];
    const Rigid& p = b[s.parent];
    const Rigid& c = b[s.child];
    const Vector3d arm = c.c - p.c;
    x(4 + f) = (p.r.transpose() * arm - s.offset).dot(s.axis) / length_;
    x(13 + f) = (c.v - p.v - p.w.cross(arm)).dot(p.r * s.axis) / speed_;
  }
  x.segment<3>(6) = leg.v / speed_;
  x.segment<3>(9) = leg.w / rate_;
  const Rigid& torso = b[kTorso];
  const Vector3d hip_axis = leg.r * hip_.axis;
  x(kTorsoAngle) = TwistAngle(leg.r.transpose() * torso.r * hip_.rotation.transpose(), hip_.axis);
  x(kTorsoRate) = (torso.w - leg.w).dot(hip_axis) / rate_;
  return x;
}

namespace {

// The child of hinge `h` (parent `p`) at `angle` from the hinge's zero, turning at `rate` relative.
template <typename Hinge>
Rigid PlaceOnHinge(const Hinge& h, const Rigid& p, double angle, double rate) {
  const Matrix3d q = Eigen::AngleAxisd(angle, h.axis).toRotationMatrix();
  Rigid c;
  c.r = p.r * q * h.rotation;
  c.c = p.c + p.r * (h.anchor + q * (h.offset - h.anchor));
  const Vector3d axis = p.r * h.axis;
  const Vector3d anchor = p.c + p.r * h.anchor;
  c.w = p.w + rate * axis;
  c.v = p.v + p.w.cross(c.c - p.c) + rate * axis.cross(c.c - anchor);
  return c;
}

}  // namespace

void WalkerSection::FootPoint(const OdeBodiesState& bodies, Foot foot, Vector3d* point, Vector3d* velocity) const {
  const int f = static_cast<int>(foot);
  const Rigid lower = FromOde(bodies.bodies[f == 0 ? kLowerLeft : kLowerRight]);
  Vector3d lowest = Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (const Piece& p : foot_pieces_[f]) {
    const Vector3d centre = lower.c + lower.r * p.centre;
    const Matrix3d r = lower.r * p.rotation;
    Vector3d q = centre;
    switch (p.shape) {
      case GeomInfo::Shape::kSphere: q.z() -= p.size.x(); break;
      case GeomInfo::Shape::kCapsule: {
        const Vector3d half = r.col(2) * (0.5 * p.size.y());
        q = (half.z() < 0 ? Vector3d(centre + half) : Vector3d(centre - half)) - Vector3d(0, 0, p.size.x());
        break;
      }
      case GeomInfo::Shape::kBox:
        for (int i = 0; i < 8; ++i) {
          const Vector3d corner(((i & 1) ? 0.5 : -0.5) * p.size.x(), ((i & 2) ? 0.5 : -0.5) * p.size.y(),
                                ((i & 4) ? 0.5 : -0.5) * p.size.z());
          const Vector3d c = centre + r * corner;
          if (i == 0 || c.z() < q.z()) q = c;
        }
        break;
    }
    if (q.z() < lowest.z()) lowest = q;
  }
  *point = lowest;
  *velocity = lower.v + lower.w.cross(lowest - lower.c);
}

OdeBodiesState WalkerSection::Lift(const Eigen::VectorXd& kept, double x0, double y0) const {
  Eigen::VectorXd x = fixed_;
  for (int i = 0; i < size(); ++i) x(kept_[i]) = kept(i);
  if (pinned_) {
    // Both feet on the incline: the pitch at which foot B is as far below foot A as in the
    // reference state (secant iterations from the reference's pitch; the heights are smooth in it).
    const Foot b = Other(foot_);
    auto gap = [&](double pitch) {
      x(1) = pitch;
      const OdeBodiesState s = Place(x, x0, y0);
      return FootHeight(s, b) - FootHeight(s, foot_) - stance_depth_;
    };
    double p0 = fixed_(1), g0 = gap(p0), p1 = p0 + 1e-3, g1 = gap(p1);
    for (int it = 0; it < 40 && std::abs(g1) > 1e-15 && g1 != g0; ++it) {
      const double p2 = p1 - g1 * (p1 - p0) / (g1 - g0);
      p0 = p1, g0 = g1;
      p1 = p2, g1 = gap(p1);
    }
    x(1) = p1;
  }
  OdeBodiesState out = Place(x, x0, y0);
  if (pinned_) {
    // The stance foot's contact point at rest: a common velocity added to every body keeps every
    // joint, so the root's velocity is what makes it so.
    Vector3d point, v;
    FootPoint(out, Other(foot_), &point, &v);
    for (auto& body : out.bodies) {
      body.linear_velocity[0] -= v.x();
      body.linear_velocity[2] -= v.z();
    }
  }
  // Onto the section: foot A's lowest point on the incline, and a nanometre above it.
  // NOTE: exactly on it, rounding would put the foot 1e-17 m above or below, and ODE would make its
  // contact in the first step or the second: a different impact, a jump of 2e-3 in the next section
  // state between neighbouring x. A nanometre above, the contact always starts in the second step.
  const double h = FootHeight(out, foot_) - kLiftClearance;
  for (auto& body : out.bodies) body.position[2] -= h;
  return out;
}

OdeBodiesState WalkerSection::Place(const Eigen::VectorXd& x, double x0, double y0) const {
  std::array<Rigid, kPartCount> b;
  Rigid& leg = b[kUpperLeft];
  leg = {Vector3d(x0, y0, 0.0), Exp(x.segment<3>(0)) * reference_, x.segment<3>(6) * speed_, x.segment<3>(9) * rate_};
  // The torso at its coordinates, or at the reference's angle and spin about the hip axis where they
  // are a symmetry (see the header): a left-out angle is fixed_'s, the reference's; the spin is kept
  // absolute, not relative to the leg.
  const double torso_angle = x(kTorsoAngle);
  const double torso_rate = torso_rate_kept_ ? x(kTorsoRate) * rate_ : torso_spin_ - leg.w.dot(leg.r * hip_.axis);
  b[kTorso] = PlaceOnHinge(hip_, leg, torso_angle, torso_rate);
  b[kUpperRight] = PlaceOnHinge(split_, leg, x(3) - spec_.split0, x(12) * rate_);
  for (int f = 0; f < 2; ++f) {
    const Slider& s = sliders_[f];
    const Rigid& p = b[s.parent];
    Rigid& c = b[s.child];
    c.r = p.r * s.rotation;
    c.c = p.c + p.r * (s.offset + x(4 + f) * length_ * s.axis);
    c.w = p.w;
    c.v = p.v + p.w.cross(c.c - p.c) + x(13 + f) * speed_ * (p.r * s.axis);
  }
  OdeBodiesState out;
  for (int i = 0; i < kPartCount; ++i) out.bodies[i] = ToOde(b[i]);
  return out;
}

const std::array<std::string, WalkerSection::kFullSize>& WalkerSection::CoordinateNames() {
  static const std::array<std::string, kFullSize> names = {
      "leg_rot_x", "leg_rot_y", "leg_rot_z", "inter_leg_angle", "left_extension", "right_extension",
      "leg_vx",    "leg_vy",    "leg_vz",    "leg_wx",          "leg_wy",         "leg_wz",
      "inter_leg_rate", "left_extension_rate", "right_extension_rate", "torso_angle", "torso_rate"};
  return names;
}

}  // namespace pdw
