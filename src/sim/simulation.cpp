#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>

#include "sim/body_layout.hpp"
#include "sim/ode_support.hpp"

namespace pdw {

namespace {

/// A rigid body spinning faster than this many times simulation.speed_limit (rad s^-1 against
/// m s^-1) has exploded: the linear bound at 5 cm from its centre.
constexpr double kAngularSpeedLimitFactor = 20.0;

DeathReason ForbiddenContactDeath(GeomRole role) {
  switch (role) {
    case GeomRole::kTorso: return DeathReason::kTorsoContact;
    case GeomRole::kUpperLeg: return DeathReason::kUpperLegContact;
    case GeomRole::kArm: return DeathReason::kArmContact;
    case GeomRole::kLowerLeg:
    case GeomRole::kFoot: break;
  }
  return DeathReason::kTorsoContact;  // unreachable: only those three shapes are forbidden
}

}  // namespace

Simulation::Simulation(const WalkerSpec& spec, const SimulationDef& def) : spec_(spec), def_(def) {
  EnsureOdeForThisThread();
  messages_at_start_ = OdeMessageCount();
  ode_ = std::make_unique<OdeWalker>(LayOutBody(spec_), spec_);
  ode_->Collide();
  ReadSnapshot(false);
  const double weight = spec_.TotalMass() * spec_.gravity * std::cos(spec_.slope);
  state_.sensors = FootSensors({def_.touch_force_fraction * weight, def_.touch_min_time, def_.lift_clearance,
                                def_.pass_margin},
                               state_.snapshot);
  for (int f = 0; f < 2; ++f) state_.snapshot.feet[f].down = state_.snapshot.feet[f].height <= def_.lift_clearance;
  state_.metrics = MetricsAccumulator(state_.snapshot);
  state_.gait = GaitRecorder(GaitBodyOf(spec_));
  state_.gait.Add(state_.snapshot);  // the start of the life
}

bool Simulation::Step() {
  if (!state_.alive) return false;
  state_.snapshot.events.clear();
  if (ode_->contacts().forbidden) {
    Die(ForbiddenContactDeath(ode_->contacts().forbidden_role));
    return false;
  }
  // NOTE: checked before stepping, not only after: Debian's ODE keeps its debug assertions, and it
  // aborts on normalising a non-finite quaternion inside dWorldStep.
  if (const auto failure = NumericalFailure()) {
    Die(*failure);
    return false;
  }
  const bool airborne = !ode_->contacts().any;
  const double h = align_touchdowns_ ? AlignedPhysicsStep() : (ode_->Step(), spec_.time_step);
  if (h == spec_.time_step) {
    ++state_.tick;
  } else {
    state_.extra_time += h;
  }
  if (const auto failure = NumericalFailure()) {
    Die(*failure);
    return false;
  }
  state_.contacts_dropped += ode_->Collide().dropped;
  ReadSnapshot(airborne);
  Sense(h);
  if (!state_.alive) return false;
  if (time() >= def_.max_time - 0.5 * spec_.time_step) Die(DeathReason::kTimeout);
  return state_.alive;
}

std::optional<DeathReason> Simulation::NumericalFailure() const {
  // A state that is no longer finite or is running away is a numerical failure, never a walk.
  // Body by body, so that the first failing body names the failure.
  for (int i = 0; i < kPartCount; ++i) {
    const Part part = static_cast<Part>(i);
    const Eigen::Vector3d v = ode_->linear_velocity(part), w = ode_->angular_velocity(part);
    if (!ode_->pose(part).position.allFinite() || !v.allFinite() || !w.allFinite()) return DeathReason::kNonFinite;
    if (v.norm() > def_.speed_limit || w.norm() > kAngularSpeedLimitFactor * def_.speed_limit) return DeathReason::kExploded;
  }
  return std::nullopt;
}

void Simulation::ReadSnapshot(bool airborne) {
  const OdeWalker& o = *ode_;
  const ContactPass& contacts = o.contacts();
  StepSnapshot& s = state_.snapshot;
  s.time = time();
  s.torso = o.pose(Part::kTorso);
  s.torso_velocity = o.linear_velocity(Part::kTorso);
  s.torso_angular_velocity = o.angular_velocity(Part::kTorso);
  if (spec_.torso_height == 0) {
    s.hip = s.torso.position;  // the same bits as before the option
    s.hip_velocity = s.torso_velocity;
  } else {
    const Eigen::Vector3d up = s.torso.rotation * Eigen::Vector3d(0, 0, spec_.torso_height);  // hip to centre
    s.hip = s.torso.position - up;
    s.hip_velocity = s.torso_velocity - s.torso_angular_velocity.cross(up);
  }
  for (int f = 0; f < 2; ++f) {
    const Foot foot = static_cast<Foot>(f);
    FootSnapshot& out = s.feet[f];
    out.load = o.foot_load()[f];
    out.in_contact = contacts.foot_contacts[f] > 0;
    out.height = o.FootHeight(foot);
    out.point = o.FootPoint(foot);
    out.slip_speed = contacts.foot_contacts[f] > 0 ? contacts.foot_slip_sum[f] / contacts.foot_contacts[f] : 0.0;
    out.leg_extension = o.LegExtension(foot);
  }
  s.inter_leg_angle = o.InterLegAngle();
  s.inter_leg_rate = o.InterLegRate();
  s.airborne = airborne;
  s.fastest_body_speed = o.FastestLinear();
  s.energy = o.Energy();
  s.leg_spring_energy = o.LegSpringEnergy();
  const double dtheta = s.inter_leg_angle - spec_.hip_rest;
  s.hip_spring_energy = 0.5 * spec_.hip_stiffness * dtheta * dtheta;
  const double dtorso = spec_.torso_stiffness > 0 ? o.TorsoFromBisector() : 0.0;
  s.torso_spring_energy = 0.5 * spec_.torso_stiffness * dtorso * dtorso;
}

void Simulation::Sense(double h) {
  StepSnapshot& s = state_.snapshot;
  state_.metrics.Add(s, h);
  state_.sensors.Update(h, s);
  const Foot a = state_.sensors.counter().foot_a();
  for (const SimEvent& e : s.events) {
    if (e.kind == SimEvent::Kind::kTouchdown && e.foot == a) {
      state_.section.push_back(SectionOf(s, spec_.LegLength(), spec_.gravity));
    }
  }
  state_.gait.Add(s);  // every completed step, the last one (where a fall rule fires below) included

  if (std::max(s.feet[0].height, s.feet[1].height) > s.hip.z()) {
    Die(DeathReason::kLegAboveTorso);
    return;
  }
  state_.stall_clock = s.fastest_body_speed < def_.stall_speed ? state_.stall_clock + h : 0.0;
  if (def_.stall_time > 0 && state_.stall_clock >= def_.stall_time) Die(DeathReason::kStalled);
}

double Simulation::AlignedPhysicsStep() {
  // NOTE: a shape this near the incline at the start of a step cannot be cut above it: a step
  // aligned before left it kAlignedTouchHeight (+ 1e-12) above. It was 10 nm: a foot landing again
  // after a rebound that ended a step within 10 nm of the incline then landed unaligned, a step late
  // (measured on the simplest walker's heel strike, a 16-micrometre rebound).
  constexpr double kTouching = kAlignedTouchHeight + 1e-11;
  const double dt = spec_.time_step;
  const std::vector<GeomInfo>& geoms = ode_->geoms();
  const std::vector<std::uint8_t> touching_at_start = ode_->contacts().geom_touches;
  std::vector<double> h0(geoms.size());
  for (std::size_t g = 0; g < geoms.size(); ++g) h0[g] = ode_->GeomHeight(g);
  const OdeBodiesState before = ode_->ReadBodies();
  ode_->Step();
  // The lower legs' shapes (feet and shanks) that start touching in this step; the other shapes'
  // touching is a death, not a contact to resolve. The first of them to arrive sets the cut.
  int first = -1;
  double s = 1.0, g1_first = 0;
  for (std::size_t g = 0; g < geoms.size(); ++g) {
    if (geoms[g].role != GeomRole::kLowerLeg && geoms[g].role != GeomRole::kFoot) continue;
    if (touching_at_start[g] != 0 || h0[g] <= kTouching) continue;
    // NOTE: a swinging foot (body.ignore_scuffing) makes no contact, so its passing through the
    // incline is not cut: a cut there only moves the step grid, and whether it happens at all
    // changes the rest of the stride by the integrator's O(dt) (the simplest walker's map had a
    // sawtooth of 1e-5 with it).
    const int foot = geoms[g].part == Part::kLowerLeft ? 0 : geoms[g].part == Part::kLowerRight ? 1 : -1;
    if (foot >= 0 && ode_->swinging()[static_cast<std::size_t>(foot)]) continue;
    const double h1 = ode_->GeomHeight(g);
    if (h1 > 0) continue;
    const double sg = (h0[g] - kAlignedTouchHeight) / (h0[g] - h1);
    if (sg < s) {
      s = sg;
      first = static_cast<int>(g);
      g1_first = h1 - kAlignedTouchHeight;
    }
  }
  if (first < 0) return dt;
  // The fraction of the step after which that shape is kAlignedTouchHeight up: regula falsi with
  // the Illinois rule on g(s) = height - kAlignedTouchHeight, g(0) > 0 >= g(1); each trial
  // re-steps from the step's start.
  double lo = 0, g_lo = h0[first] - kAlignedTouchHeight, hi = 1, g_hi = g1_first;
  int side = 0;
  auto step_by = [&](double fraction) {
    ode_->RestoreBodies(before);
    ode_->Collide(fraction * dt);
    ode_->StepBy(fraction * dt);
    return ode_->GeomHeight(static_cast<std::size_t>(first)) - kAlignedTouchHeight;
  };
  for (int it = 0; it < 12; ++it) {
    const double g = step_by(s);
    // NOTE: ended above the incline, never on or in it: a contact that exists at the start of the
    // next step acts through all of it, one that does not acts from its end (see the header).
    if (g >= 0 && g <= 1e-12) return s * dt;
    if (g > 0) {
      lo = s, g_lo = g;
      if (side == 1) g_hi *= 0.5;
      side = 1;
    } else {
      hi = s, g_hi = g;
      if (side == -1) g_lo *= 0.5;
      side = -1;
    }
    s = lo + (hi - lo) * g_lo / (g_lo - g_hi);
  }
  // Not within a picometre after 12 trials: the last fraction known to end above.
  // NOTE: when no trial ended above (lo still 0), the whole step, unaligned: a step of length 0 is
  // ODE's abort ("stepsize must be > 0"). Measured on a stride of orbit_stabilizer's
  // (tests/walker_analysis, "CannotBeCut"), where every fraction down to the twelfth ended below.
  if (lo == 0) {
    step_by(1.0);
    return dt;
  }
  step_by(lo);
  return lo * dt;
}

void Simulation::Die(DeathReason r) {
  state_.alive = false;
  state_.death = r;
}

void Simulation::StepPhysicsOnly() {
  ode_->Step();
  ode_->Collide();
}

void Simulation::Run() {
  while (Step()) {
  }
}

Evaluation Simulation::Result(const FitnessDef& fitness) const {
  Evaluation r;
  r.steps = steps();
  state_.metrics.Fill(r, state_.snapshot, time(), spec_.LegLength(), spec_.gravity);
  r.death = state_.alive ? DeathReason::kTimeout : state_.death;
  r.engine_messages = OdeMessageCount() - messages_at_start_;
  r.contacts_dropped = state_.contacts_dropped;
  r.limit_cycle = AnalyzeLimitCycle(state_.section, def_.limit_cycle_tolerance);
  // NOTE: measured only for the fitness that reads it, so that every other fitness's files (and the
  // reference bodies' `simulate --json`) stay as they were.
  if (fitness.function == FitnessFunction::kStaged) {
    // NOTE: the floor is the section's resolution, not rounding: the section is taken at the physics
    // step of each touchdown (not interpolated), so a body on its cycle still returns within a step's
    // travel. The reference walker's returns settle at ~5e-4 and stop shrinking there; fitted on,
    // they read as a contraction of 1.10. Returns below 2e-3 count as being on the cycle.
    constexpr double kSectionResolution = 2e-3;
    r.limit_cycle.contraction = ContractionOf(state_.section, r.limit_cycle.period, kSectionResolution);
  }
  // A body still alive has not fallen (yet).
  r.gait = state_.gait.Summary(!state_.alive && IsFall(state_.death));
  r.fitness = Fitness(r, fitness);
  return r;
}

SimState Simulation::SaveState() {
  state_.bodies = ode_->SaveBodies();
  // The contacts follow the (renormalised) orientations, as they will after a restore.
  ode_->Collide();
  return state_;
}

void Simulation::RestoreState(const SimState& state) {
  state_ = state;
  ode_->RestoreBodies(state.bodies);
  ode_->Collide();
}

}  // namespace pdw
