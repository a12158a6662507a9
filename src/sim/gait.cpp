#include "sim/gait.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <nlohmann/json.hpp>

#include "sim/snapshot.hpp"

namespace pdw {

namespace {

constexpr std::array<std::string_view, kGaitClassCount> kClassNames = {"fall", "stand", "slide", "roll", "skip",
                                                         "hop",  "bound", "run",   "walk"};

constexpr int Index(Foot f) { return static_cast<int>(f); }

}  // namespace

std::string_view ToString(GaitClass c) { return kClassNames[static_cast<std::size_t>(c)]; }

std::optional<GaitClass> ParseGaitClass(std::string_view name) {
  for (std::size_t i = 0; i < kClassNames.size(); ++i) {
    if (kClassNames[i] == name) return static_cast<GaitClass>(i);
  }
  return std::nullopt;
}


StrideKind KindOf(const Stride& s, const GaitCriteria& c) {
  if (s.other_phase < 0) return StrideKind::kOneFoot;
  // NOTE: the other foot landing twice is no alternating stride, whatever its phases: it is one half
  // of a skip (each foot lands twice in turn), whose other half is a one-foot stride.
  if (s.other_landings >= 2) return StrideKind::kTwice;
  if (s.other_phase < c.together_phase || s.other_phase > 1.0 - c.together_phase) return StrideKind::kTogether;
  const double min_time = c.phase_min_share * s.duration;
  const bool flight = s.flight >= min_time;
  const bool airborne = s.airborne >= min_time;
  const bool double_support = s.double_support >= min_time;
  if (double_support && !flight) return StrideKind::kWalking;
  if (airborne && !double_support) return StrideKind::kRunning;
  // NOTE: walking is "always a foot on the ground": a stride whose support passes from foot to foot
  // at an instant (a rigid-legged walker's heel strike) walks, and the soft contact's rebound at the
  // strike (flight, but not airborne) does not make it a run. Without an airborne phase a stride
  // is never running, so a gait with no flight phase is never `run`.
  if (!airborne && !double_support) return StrideKind::kWalking;
  // Both (a gallop's stride: flight and double support), or double support with chatter in the air.
  return StrideKind::kMixed;
}

GaitRecorder::GaitRecorder(const GaitBody& body, const GaitCriteria& criteria) : body_(body), criteria_(criteria) {
  assert(body.leg_length > 0 && body.foot_radius >= 0);
}

void GaitRecorder::Add(const StepSnapshot& s) {
  if (!started_) {
    started_ = true;
    t0_ = t_ = s.time;
    x0_ = x_ = s.hip.x();
    // A foot that starts on the incline has not touched down: its first stride opens at its first
    // touchdown, as the Fig. 6 counter's foot A does.
    for (int f = 0; f < 2; ++f) was_down_[f] = s.feet[f].down;
    return;
  }
  assert(s.time >= t_);
  const double dt = s.time - t_;
  t_ = s.time;
  x_ = s.hip.x();

  const std::array<bool, 2> touching = {s.feet[0].in_contact, s.feet[1].in_contact};
  const bool flight = !touching[0] && !touching[1];
  const double clear = criteria_.flight_clearance * body_.leg_length;
  const bool airborne = flight && s.feet[0].height > clear && s.feet[1].height > clear;
  const bool both = touching[0] && touching[1];
  for (int f = 0; f < 2; ++f) {
    const FootSnapshot& foot = s.feet[f];
    if (touching[f]) {
      contact_time_[f] += dt;
      slip_integral_ += foot.slip_speed * dt;
      slip_time_ += dt;
    }
    compression_max_ = std::max(compression_max_, -foot.leg_extension);
    if (open_[f].open) {
      if (flight) open_[f].s.flight += dt;
      if (airborne) open_[f].s.airborne += dt;
      if (both) open_[f].s.double_support += dt;
    }
  }
  if (flight) flight_time_ += dt;
  if (both) double_time_ += dt;
  angle_integral_ += s.inter_leg_angle * dt;
  angle_sq_integral_ += s.inter_leg_angle * s.inter_leg_angle * dt;
  const double springs = s.leg_spring_energy + s.hip_spring_energy + s.torso_spring_energy;
  spring_integral_ += springs * dt;
  kinetic_integral_ += s.energy.kinetic * dt;

  // Touchdowns: the touch detector's rising edges (debounced, the same as the Fig. 6 counter's).
  for (int f = 0; f < 2; ++f) {
    const bool down = s.feet[f].down;
    const bool touchdown = down && !was_down_[f];
    was_down_[f] = down;
    if (!touchdown) continue;
    if (!first_touch_) first_touch_ = static_cast<Foot>(f);
    Open& mine = open_[f];
    const double x = s.feet[f].point.x();
    if (mine.open) {
      Stride done = mine.s;
      done.duration = s.time - done.start;
      done.length = x - mine.x;
      // other_phase holds the other foot's touchdown time until the stride closes.
      if (done.other_phase >= 0) {
        done.other_phase = done.duration > 0 ? (done.other_phase - done.start) / done.duration : 0.0;
      }
      if (done.duration > 0) strides_[f].push_back(done);
    }
    mine.open = true;
    mine.s = Stride{};
    mine.s.start = s.time;
    mine.x = x;
    Open& other = open_[1 - f];
    if (other.open) {
      if (other.s.other_phase < 0) other.s.other_phase = s.time;
      ++other.s.other_landings;
    }
  }
}

GaitSummary GaitRecorder::Summary(bool fell) const {
  GaitSummary g;
  const double life = t_ - t0_;
  g.distance = x_ - x0_;
  g.feet_to_leg = body_.foot_radius / body_.leg_length;
  g.leg_compression_max = compression_max_;
  if (life > 0) {
    for (int f = 0; f < 2; ++f) g.duty_factor[f] = contact_time_[f] / life;
    g.flight_fraction = flight_time_ / life;
    g.double_support_fraction = double_time_ / life;
    const double mean_angle = angle_integral_ / life;
    const double variance = std::max(0.0, angle_sq_integral_ / life - mean_angle * mean_angle);
    g.inter_leg_amplitude = std::sqrt(2.0 * variance);
    const double speed = std::abs(g.distance) / life;
    if (slip_time_ > 0) g.foot_slip = slip_integral_ / slip_time_;
    if (speed > 0) g.slip_ratio = g.foot_slip / speed;
  }
  const double energy = spring_integral_ + kinetic_integral_;
  if (energy > 0) g.spring_energy_share = spring_integral_ / energy;

  // The reference foot has the more strides; on a tie, the first to touch down (Fig. 6's foot A).
  int ref = first_touch_ ? Index(*first_touch_) : 0;
  if (strides_[1 - ref].size() > strides_[ref].size()) ref = 1 - ref;
  const std::vector<Stride>& strides = strides_[ref];
  g.strides = static_cast<int>(strides.size());
  if (!strides.empty()) {
    double duration = 0, length = 0;
    int with_flight = 0;
    for (const Stride& s : strides) {
      duration += s.duration;
      length += s.length;
      if (s.flight >= criteria_.phase_min_share * s.duration) ++with_flight;
    }
    const double n = static_cast<double>(strides.size());
    const double mean = duration / n;
    double spread = 0;
    for (const Stride& s : strides) spread += (s.duration - mean) * (s.duration - mean);
    g.stride_variation = std::sqrt(spread / n) / mean;
    g.step_length = 0.5 * length / n;
    g.step_frequency = 2.0 / mean;
    g.flight_strides = with_flight / n;
    // Rigid legs pivoting at the contact carry the hip about leg_length x (the angle swept) per step;
    // an arc foot rolling through the same angle gives the same, a wheel sweeps no inter-leg angle.
    const double ground_advance = g.step_length * (1.0 - g.flight_fraction);
    if (ground_advance > 0) g.swing_ratio = body_.leg_length * g.inter_leg_amplitude / ground_advance;
  }
  Classify(g, strides, fell, body_, criteria_);
  return g;
}

void Classify(GaitSummary& g, std::span<const Stride> strides, bool fell, const GaitBody& body,
              const GaitCriteria& c) {
  const int n = static_cast<int>(strides.size());
  g.class_steps = 0;
  if (fell && n < c.min_strides) {
    g.gait = GaitClass::kFall;
    return;
  }
  if (std::abs(g.distance) < body.leg_length) {
    g.gait = GaitClass::kStand;
    return;
  }
  if (g.slip_ratio >= c.slide_slip_ratio) {
    g.gait = GaitClass::kSlide;
    return;
  }
  // NOTE: a body that moved without slipping and without two strides rolled (on its feet or its
  // shanks): it is a wheel, whatever its shape.
  if (g.feet_to_leg >= c.roll_foot_ratio || g.swing_ratio < c.roll_swing_ratio || n < c.min_strides) {
    g.gait = GaitClass::kRoll;
    return;
  }
  std::array<int, 6> count{};
  for (const Stride& s : strides) ++count[static_cast<std::size_t>(KindOf(s, c))];
  const int one_foot = count[static_cast<std::size_t>(StrideKind::kOneFoot)];
  const int twice = count[static_cast<std::size_t>(StrideKind::kTwice)];
  const int together = count[static_cast<std::size_t>(StrideKind::kTogether)];
  const int walking = count[static_cast<std::size_t>(StrideKind::kWalking)];
  const int running = count[static_cast<std::size_t>(StrideKind::kRunning)];
  // "Half the strides or more", in integers so that no rounding decides a class. A skip's strides
  // alternate one-foot and twice, half each, so it is tested first: otherwise its one-foot half
  // makes it a hop, or a stride less of them a run by the irregular-gait rule below.
  if (one_foot > 0 && 2 * (one_foot + twice) >= n && 3 * twice >= n) {
    g.gait = GaitClass::kSkip;
    g.class_steps = one_foot + twice;
    return;
  }
  if (2 * one_foot >= n) {
    g.gait = GaitClass::kHop;
    g.class_steps = one_foot;
    return;
  }
  if (2 * together >= n) {
    g.gait = GaitClass::kBound;
    g.class_steps = together;
    return;
  }
  const double duty_max = std::max(g.duty_factor[0], g.duty_factor[1]);
  const double duty_min = std::min(g.duty_factor[0], g.duty_factor[1]);
  const bool run_duty = duty_max < 0.5;   // Alexander: running beta < 0.5
  // Walking beta > 0.5 (0.5 itself allowed, a limit case, and a rigid-legged walker's: see
  // walk_duty_tolerance).
  const bool walk_duty = duty_min >= 0.5 - c.walk_duty_tolerance;
  if (running >= c.run_flight_strides * n && run_duty) {
    g.gait = GaitClass::kRun;
    g.class_steps = running;
  } else if (2 * walking >= n && walk_duty) {
    g.gait = GaitClass::kWalk;
    g.class_steps = walking;
  } else {
    // NOTE: an irregular alternating gait (walking and running strides mixed, a limp with a duty
    // factor on the wrong side of 0.5) goes to the nearer of the two, but class_steps counts only
    // the strides of that kind, and none when the duty factors contradict the class: an irregular
    // gait is credited less than a clean one, and never as much.
    g.gait = running > walking ? GaitClass::kRun : GaitClass::kWalk;
    if (g.gait == GaitClass::kRun) {
      g.class_steps = run_duty ? running : 0;
    } else {
      g.class_steps = walk_duty ? walking : 0;
    }
  }
}

namespace {

constexpr GaitDescriptor kDescriptors[] = {
    {"duty_factor_left", "1", [](const GaitSummary& g) { return g.duty_factor[0]; },
     "share of the life the left foot touches the incline"},
    {"duty_factor_right", "1", [](const GaitSummary& g) { return g.duty_factor[1]; },
     "share of the life the right foot touches the incline"},
    {"flight_fraction", "1", [](const GaitSummary& g) { return g.flight_fraction; },
     "share of the life with neither foot touching"},
    {"flight_strides", "1", [](const GaitSummary& g) { return g.flight_strides; },
     "share of strides with a flight phase"},
    {"double_support_fraction", "1", [](const GaitSummary& g) { return g.double_support_fraction; },
     "share of the life with both feet touching"},
    {"step_length", "m", [](const GaitSummary& g) { return g.step_length; }, "half the mean stride length"},
    {"step_frequency", "Hz", [](const GaitSummary& g) { return g.step_frequency; },
     "steps per second: 2 / mean stride duration"},
    {"stride_variation", "1", [](const GaitSummary& g) { return g.stride_variation; },
     "coefficient of variation of the stride durations"},
    {"foot_slip", "m/s", [](const GaitSummary& g) { return g.foot_slip; },
     "mean tangential speed of the contact points while in contact"},
    {"slip_ratio", "1", [](const GaitSummary& g) { return g.slip_ratio; },
     "foot slip / mean speed along the slope"},
    {"feet_to_leg", "1", [](const GaitSummary& g) { return g.feet_to_leg; }, "foot radius / leg length"},
    {"inter_leg_amplitude", "rad", [](const GaitSummary& g) { return g.inter_leg_amplitude; },
     "sqrt(2) x RMS of the inter-leg angle about its mean"},
    {"swing_ratio", "1", [](const GaitSummary& g) { return g.swing_ratio; },
     "leg length x inter-leg amplitude / advance per step on the ground"},
    {"leg_compression_max", "m", [](const GaitSummary& g) { return g.leg_compression_max; },
     "largest compression of either leg spring"},
    {"spring_energy_share", "1", [](const GaitSummary& g) { return g.spring_energy_share; },
     "mean spring energy / mean (kinetic + spring) energy"},
};

// The setter for each descriptor, parallel to kDescriptors (for reading JSON back).
double* Field(GaitSummary& g, std::size_t i) {
  double* const fields[] = {&g.duty_factor[0],  &g.duty_factor[1],   &g.flight_fraction,
                            &g.flight_strides,  &g.double_support_fraction, &g.step_length,
                            &g.step_frequency,  &g.stride_variation, &g.foot_slip,
                            &g.slip_ratio,      &g.feet_to_leg,      &g.inter_leg_amplitude,
                            &g.swing_ratio,         &g.leg_compression_max, &g.spring_energy_share};
  static_assert(std::size(fields) == std::size(kDescriptors));
  return fields[i];
}

}  // namespace

std::span<const GaitDescriptor> GaitDescriptors() { return kDescriptors; }

const GaitDescriptor* FindGaitDescriptor(std::string_view name) {
  for (const GaitDescriptor& d : kDescriptors) {
    if (d.name == name) return &d;
  }
  return nullptr;
}

nlohmann::json ToJson(const GaitSummary& g) {
  nlohmann::json j = {{"class", std::string(ToString(g.gait))}, {"class_steps", g.class_steps},
                      {"strides", g.strides}};
  for (const GaitDescriptor& d : kDescriptors) j[std::string(d.name)] = d.get(g);
  return j;
}

GaitSummary GaitSummaryFromJson(const nlohmann::json& j) {
  GaitSummary g;
  const auto gait = ParseGaitClass(j.at("class").get<std::string>());
  if (!gait) throw nlohmann::json::other_error::create(501, "unknown gait class", &j);
  g.gait = *gait;
  g.class_steps = j.at("class_steps").get<int>();
  g.strides = j.at("strides").get<int>();
  for (std::size_t i = 0; i < std::size(kDescriptors); ++i) {
    *Field(g, i) = j.at(std::string(kDescriptors[i].name)).get<double>();
  }
  return g;
}

}  // namespace pdw
