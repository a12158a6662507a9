#include "walker_analysis/walker_stride_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace pdw {

namespace {

/// A life is long; a map's stride is not: a simulation made for the map never times out by the
/// config's evolution timer, only by the stride limit.
constexpr double kNoTimeLimit = 1e9;

/// The two time steps around the moment a foot's lowest point went through the incline.
struct Bracket {
  OdeBodiesState before, after;
  double h_before = 0, h_after = 0;  // heights of the foot (unit: m), h_before > 0 >= h_after
  double t_before = 0;
};

/// The state at the crossing, linear in time between the steps: positions and velocities linearly,
/// the orientation by normalised linear blending of the quaternions (exact to O(dt^2), like the rest).
OdeBodiesState Interpolate(const Bracket& b, double s) {
  OdeBodiesState out = b.before;  // the discrete state (body.ignore_scuffing's swinging feet) as before the crossing
  for (int i = 0; i < kPartCount; ++i) {
    const auto& p = b.before.bodies[i];
    const auto& q = b.after.bodies[i];
    auto& o = out.bodies[i];
    for (int k = 0; k < 3; ++k) {
      o.position[k] = p.position[k] + s * (q.position[k] - p.position[k]);
      o.linear_velocity[k] = p.linear_velocity[k] + s * (q.linear_velocity[k] - p.linear_velocity[k]);
      o.angular_velocity[k] = p.angular_velocity[k] + s * (q.angular_velocity[k] - p.angular_velocity[k]);
    }
    double dot = 0;
    for (int k = 0; k < 4; ++k) dot += p.quaternion[k] * q.quaternion[k];
    const double sign = dot < 0 ? -1.0 : 1.0;  // the nearer of q and -q
    double norm = 0;
    for (int k = 0; k < 4; ++k) {
      o.quaternion[k] = p.quaternion[k] + s * (sign * q.quaternion[k] - p.quaternion[k]);
      norm += o.quaternion[k] * o.quaternion[k];
    }
    norm = std::sqrt(norm);
    for (int k = 0; k < 4; ++k) o.quaternion[k] /= norm;
  }
  return out;
}

/// A touchdown found by RunToTouchdown: the interpolated bodies and time, and the foot.
struct Touchdown {
  OdeBodiesState bodies;
  double time = 0;
  Foot foot = Foot::kLeft;
};

/// How RunToTouchdown ended.
struct StrideEnd {
  enum class Kind { kTouchdown, kNoCrossing, kDied, kTooLong } kind = Kind::kDied;
  Touchdown touchdown;  ///< when kind is kTouchdown
};

/// Steps `sim` until the foot sensor reports a touchdown of a foot that `wanted` accepts (given the
/// foot and the simulation), and returns the state where that foot's lowest point first reached the
/// incline after last rising above `clearance` (unit: m); kNoCrossing when it did not since the call
/// (the foot was on the incline already).
/// Ends early when the body dies or `time_limit` passes (unit: s, since the call).
/// A push, when given, is applied as StridePush says, its time counted from the call.

void ApplyPush(Simulation& sim, const Eigen::Vector3d& dv) {
  SimState state = sim.SaveState();
  for (auto& b : state.bodies.bodies) {
    for (int k = 0; k < 3; ++k) b.linear_velocity[k] += dv[k];
  }
  sim.RestoreState(state);
}

template <typename Wanted>
StrideEnd RunToTouchdown(Simulation& sim, double clearance, double time_limit, Wanted wanted,
                         std::optional<StridePush> push = std::nullopt) {
  const double dt = sim.spec().time_step;
  const double start = sim.time();
  std::array<std::optional<Bracket>, 2> bracket;
  OdeBodiesState before = sim.bodies();
  std::array<double, 2> h_before = {sim.snapshot().feet[0].height, sim.snapshot().feet[1].height};
  // NOTE: a foot's crossing is its first one after it last cleared the incline, not its latest: a
  // foot that bounces on landing crosses again, and whether it bounces can change with a tiny
  // perturbation, which would make the map jump. Clearing is the touch sensor's clearance.
  std::array<bool, 2> armed = {h_before[0] > clearance, h_before[1] > clearance};
  while (sim.Step()) {
    const OdeBodiesState now = sim.bodies();
    for (int f = 0; f < 2; ++f) {
      const double h = sim.snapshot().feet[f].height;
      if (h > clearance) {
        armed[f] = true;
      } else if (armed[f] && h_before[f] > 0 && h <= 0) {
        bracket[f] = Bracket{before, now, h_before[f], h, sim.time() - dt};
        armed[f] = false;
      }
      h_before[f] = h;
    }
    for (const SimEvent& e : sim.events()) {
      if (e.kind != SimEvent::Kind::kTouchdown || !wanted(e.foot, sim)) continue;
      const auto& b = bracket[static_cast<int>(e.foot)];
      if (!b) return {StrideEnd::Kind::kNoCrossing, {}};
      const double s = b->h_before / (b->h_before - b->h_after);
      return {StrideEnd::Kind::kTouchdown, {Interpolate(*b, s), b->t_before + s * dt, e.foot}};
    }
    if (sim.time() - start > time_limit) return {StrideEnd::Kind::kTooLong, {}};
    before = now;
    if (push && sim.time() - start >= push->after) {
      ApplyPush(sim, push->dv);
      before = sim.bodies();
      push.reset();
    }
  }
  return {StrideEnd::Kind::kDied, {}};
}

bool IsFootA(Foot f, const Simulation& s) { return f == s.sensors().counter().foot_a(); }

}  // namespace

std::optional<WalkerStrideMap> WalkerStrideMap::FromLife(const WalkerSpec& spec, const SimulationDef& def, int base) {
  // First pass: every touchdown of foot A (the counter's first foot) in the life, with its number
  // among all of foot A's touchdowns (the first, from a foot resting on the incline at launch, has
  // no crossing to interpolate).
  std::vector<Touchdown> touchdowns;
  std::vector<int> ordinal;
  {
    Simulation sim(spec, def);
    for (int k = 0; sim.alive(); ++k) {
      const StrideEnd end = RunToTouchdown(sim, def.lift_clearance, kNoTimeLimit, IsFootA);
      if (end.kind == StrideEnd::Kind::kTouchdown) {
        touchdowns.push_back(end.touchdown);
        ordinal.push_back(k);
      }
    }
  }
  const int n = static_cast<int>(touchdowns.size());
  const int index = base < 0 ? n + base : base;
  if (index < 0 || index >= n) return std::nullopt;

  WalkerStrideMap map(spec, def, WalkerSection(spec, touchdowns[0].foot, touchdowns[0].bodies));
  map.def_.max_time = kNoTimeLimit;
  map.base_index_ = index;
  double longest = 0;
  for (int i = 0; i < n; ++i) {
    map.crossings_.push_back({map.section_.Reduce(touchdowns[i].bodies), touchdowns[i].time});
    if (i > 0) longest = std::max(longest, touchdowns[i].time - touchdowns[i - 1].time);
  }
  // NOTE: a life with one touchdown gives no stride length; 2 s is longer than any stride of a
  // body of pdw's size (the reference walker's is 0.8 s).
  map.max_stride_time_ = std::max(2.0, 4.0 * longest);

  // Second pass, to the base touchdown: the senses there. (Saving the state in the first pass would
  // have changed the rest of that life in its last bits.)
  Simulation sim(spec, def);
  for (int k = 0; k <= ordinal[index]; ++k) RunToTouchdown(sim, def.lift_clearance, kNoTimeLimit, IsFootA);
  map.base_ = sim.SaveState();
  // What the section state does not hold of the bodies (which feet pass through the incline) is
  // the base crossing's, as the position on the slope is.
  map.base_bodies_ = touchdowns[index].bodies;
  const auto& leg = touchdowns[index].bodies.bodies[static_cast<int>(Part::kUpperLeft)];
  map.base_x_ = leg.position[0];
  map.base_y_ = leg.position[1];
  return map;
}

std::optional<Eigen::VectorXd> WalkerStrideMap::operator()(const Eigen::VectorXd& x) const {
  return StrideOnSlope(x, spec_.slope);
}

std::optional<Eigen::VectorXd> WalkerStrideMap::StrideOnSlope(const Eigen::VectorXd& x, double slope) const {
  return Stride(x, slope, std::nullopt, nullptr);
}

std::optional<Eigen::VectorXd> WalkerStrideMap::StrideWithPush(const Eigen::VectorXd& x, double after,
                                                               const Eigen::Vector3d& dv) const {
  return Stride(x, spec_.slope, StridePush{after, dv}, nullptr);
}

std::optional<double> WalkerStrideMap::StrideTime(const Eigen::VectorXd& x) const {
  double t = 0;
  if (!Stride(x, spec_.slope, std::nullopt, &t)) return std::nullopt;
  return t;
}

void WalkerStrideMap::StartAt(Simulation& sim, const Eigen::VectorXd& x) const {
  sim.AlignTouchdowns(true);
  SimState state = base_;
  state.bodies = section_.Lift(x, base_x_, base_y_);
  state.bodies.swinging = base_bodies_.swinging;
  sim.RestoreState(state);
}

std::optional<Eigen::VectorXd> WalkerStrideMap::Stride(const Eigen::VectorXd& x, double slope,
                                                       const std::optional<StridePush>& push, double* time) const {
  if (x.size() != section_.size() || !x.allFinite()) return std::nullopt;
  WalkerSpec spec = spec_;
  spec.slope = slope;
  Simulation sim(spec, def_);
  StartAt(sim, x);
  const double start = sim.time();
  const Foot a = section_.foot();
  const StrideEnd end =
      RunToTouchdown(sim, def_.lift_clearance, max_stride_time_, [a](Foot f, const Simulation&) { return f == a; }, push);
  if (end.kind != StrideEnd::Kind::kTouchdown) return std::nullopt;
  if (time) *time = end.touchdown.time - start;
  return section_.Reduce(end.touchdown.bodies);
}

std::vector<pdw::Stride> WalkerStrideMap::StridesFrom(const Eigen::VectorXd& x, int strides) const {
  if (x.size() != section_.size() || !x.allFinite()) return {};
  Simulation sim(spec_, def_);
  StartAt(sim, x);
  const Foot a = section_.foot();
  // NOTE: the recorder comes with the base state, foot A's stride open from the base touchdown
  // (the section), so the strides it closes from here on are the ones from x.
  const std::size_t before = base_.gait.strides()[static_cast<int>(a)].size();
  for (int k = 0; k < strides; ++k) {
    const StrideEnd end =
        RunToTouchdown(sim, def_.lift_clearance, max_stride_time_, [a](Foot f, const Simulation&) { return f == a; });
    if (end.kind != StrideEnd::Kind::kTouchdown) break;
  }
  const SimState end = sim.SaveState();
  const std::vector<pdw::Stride>& all = end.gait.strides()[static_cast<int>(a)];
  return {all.begin() + static_cast<std::ptrdiff_t>(std::min(before, all.size())), all.end()};
}

WalkerStrideMap WalkerStrideMap::OnSlope(double slope) const {
  WalkerStrideMap m = *this;
  m.spec_.slope = slope;
  return m;
}

namespace {

// What the section's coordinates and lift are built on (WalkerSection): the geometry, the model
// options, which torso coordinates are kept, and the launch split the inter-leg angle counts from.
bool SameShape(const WalkerSpec& a, const WalkerSpec& b) {
  auto capsule = [](const CapsuleSpec& c) { return std::tuple(c.radius, c.length); };
  auto shape = [&](const WalkerSpec& s) {
    return std::tuple(s.gravity, s.time_step, s.torso_side, s.hip_width, capsule(s.upper), capsule(s.lower),
                      capsule(s.arm), s.arm_offset, s.feet, s.foot_radius, s.foot_drop, s.foot_forward,
                      s.leg_compression_max, s.leg_extension_max, s.hip_rest, s.torso_stiffness != 0,
                      s.torso_damping != 0, s.torso_height, s.planar, s.point_masses, s.rigid_legs,
                      s.leg_mass_position, s.split0);
  };
  return shape(a) == shape(b);
}

}  // namespace

WalkerStrideMap WalkerStrideMap::WithBody(const WalkerSpec& spec) const {
  if (!SameShape(spec, spec_)) {
    throw std::invalid_argument("WalkerStrideMap::WithBody: the body's shape differs from the map's (valid: "
                                "other masses, springs, dampers or slope only)");
  }
  WalkerStrideMap m = *this;
  m.spec_ = spec;
  return m;
}

StrideMap WalkerStrideMap::AsStrideMap() const {
  return [map = *this](const Eigen::VectorXd& x) { return map(x); };
}

}  // namespace pdw
