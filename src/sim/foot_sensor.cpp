#include "sim/foot_sensor.hpp"

namespace pdw {

bool TouchDetector::Update(double dt, double normal_force, double height) {
  const bool loaded = normal_force >= force_threshold_;
  if (down_) {
    if (!loaded && height > clearance_) {
      down_ = false;
      loaded_time_ = 0.0;
    }
    return false;
  }
  loaded_time_ = loaded ? loaded_time_ + dt : 0.0;
  // The small tolerance keeps min_time an exact multiple of dt from waiting one extra step.
  if (loaded && loaded_time_ >= min_time_ - 1e-12) {
    down_ = true;
    return true;
  }
  return false;
}

std::optional<Foot> PassDetector::Update(double x_left, double x_right) {
  const double d = x_left - x_right;
  std::optional<Foot> now = ahead_;
  if (d > margin_) now = Foot::kLeft;
  if (d < -margin_) now = Foot::kRight;
  const bool flipped = ahead_ && now && *now != *ahead_;
  ahead_ = now;
  return flipped ? now : std::nullopt;
}

FootSensors::FootSensors(const Settings& c, const StepSnapshot& start)
    : touch_{TouchDetector(c.touch_force, c.touch_min_time, c.clearance, start.feet[0].height <= c.clearance),
             TouchDetector(c.touch_force, c.touch_min_time, c.clearance, start.feet[1].height <= c.clearance)},
      pass_(c.pass_margin) {
  pass_.Update(start.feet[0].point.x(), start.feet[1].point.x());
}

void FootSensors::Update(double dt, StepSnapshot& s) {
  for (int f = 0; f < 2; ++f) {
    const Foot foot = static_cast<Foot>(f);
    if (touch_[f].Update(dt, s.feet[f].load, s.feet[f].height)) {
      s.events.push_back({SimEvent::Kind::kTouchdown, foot});
      counter_.OnTouchdown(foot);
    }
  }
  if (auto ahead = pass_.Update(s.feet[0].point.x(), s.feet[1].point.x())) {
    s.events.push_back({SimEvent::Kind::kPass, *ahead});
    const int before = counter_.steps();
    counter_.OnPass(*ahead);
    if (counter_.steps() != before) s.events.push_back({SimEvent::Kind::kStep, counter_.foot_a()});
  }
  s.steps = counter_.steps();
  for (int f = 0; f < 2; ++f) s.feet[f].down = touch_[f].down();
}

}  // namespace pdw
