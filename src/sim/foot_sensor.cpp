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

}  // namespace pdw
