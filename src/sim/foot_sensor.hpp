#pragma once
// Turns the raw state of the feet into the events the step counter needs, with hysteresis so that a
// scuff, a bounce or flailing in the air is not a step. Pure logic, no ODE.

#include <optional>

#include "sim/step_counter.hpp"

namespace pdw {

/// One foot's touch state. A touch needs real load on the incline (normal force >= the threshold)
/// held for `min_time`; the foot is off again only once its lowest point is higher than `clearance`
/// with no load. A bounce that never clears the incline is therefore one touch.
class TouchDetector {
 public:
  TouchDetector(double force_threshold, double min_time, double clearance, bool starts_down)
      : force_threshold_(force_threshold), min_time_(min_time), clearance_(clearance), down_(starts_down) {}

  /// Advances by dt (unit: s) with the foot's normal force (N) and lowest-point height (m).
  /// Returns true exactly when the foot touches down.
  bool Update(double dt, double normal_force, double height);
  bool down() const { return down_; }

 private:
  double force_threshold_, min_time_, clearance_;
  bool down_;
  double loaded_time_ = 0.0;
};

/// Which foot is ahead along the slope, with a margin: the order flips only when the other foot is
/// at least `margin` ahead. Reports a pass each time the order flips.
class PassDetector {
 public:
  explicit PassDetector(double margin) : margin_(margin) {}
  /// x positions of the feet along the slope (unit: m). Returns the foot that just passed, if any.
  std::optional<Foot> Update(double x_left, double x_right);

 private:
  double margin_;
  std::optional<Foot> ahead_;
};

}  // namespace pdw
