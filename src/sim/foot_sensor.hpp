#pragma once
// Turns the raw state of the feet into the events the step counter needs, with hysteresis so that a
// scuff, a bounce or flailing in the air is not a step. Pure logic, no ODE.

#include <array>
#include <optional>

#include "sim/snapshot.hpp"
#include "sim/step_counter.hpp"

namespace pdw {

/// One foot's touch state. A touch needs real load on the incline (normal force >= the threshold)
/// held for `min_time`; the foot is off again only once its lowest point is higher than `clearance`
/// with no load. A bounce that never clears the incline is therefore one touch.
class TouchDetector {
 public:
  TouchDetector() = default;
  TouchDetector(double force_threshold, double min_time, double clearance, bool starts_down)
      : force_threshold_(force_threshold), min_time_(min_time), clearance_(clearance), down_(starts_down) {}

  /// Advances by dt (unit: s) with the foot's normal force (N) and lowest-point height (m).
  /// Returns true exactly when the foot touches down.
  bool Update(double dt, double normal_force, double height);
  bool down() const { return down_; }

 private:
  double force_threshold_ = 0, min_time_ = 0, clearance_ = 0;
  bool down_ = false;
  double loaded_time_ = 0.0;
};

/// Which foot is ahead along the slope, with a margin: the order flips only when the other foot is
/// at least `margin` ahead. Reports a pass each time the order flips.
class PassDetector {
 public:
  PassDetector() = default;
  explicit PassDetector(double margin) : margin_(margin) {}
  /// x positions of the feet along the slope (unit: m). Returns the foot that just passed, if any.
  std::optional<Foot> Update(double x_left, double x_right);

 private:
  double margin_ = 0;
  std::optional<Foot> ahead_;
};

/// The walker's senses for steps: a touch detector per foot, the pass detector and the Fig. 6 step
/// counter, fed one snapshot per step. Pure logic and plain values, so it is copied whole into a
/// saved simulation state.
class FootSensors {
 public:
  struct Settings {
    double touch_force = 0;   ///< load that counts as a touch (unit: N)
    double touch_min_time = 0;///< held this long (unit: s)
    double clearance = 0;     ///< a foot is off only once this high (unit: m)
    double pass_margin = 0;   ///< one foot passes the other by this much along the slope (unit: m)
  };
  FootSensors() = default;
  /// `start` is the body at rest before the first step: a foot already on the incline starts down.
  FootSensors(const Settings& settings, const StepSnapshot& start);

  /// Reads the loads, heights and points of `s`, appends the touchdown, pass and step events to
  /// s.events, and sets s.steps and each s.feet[f].down. `dt` is the step (unit: s).
  void Update(double dt, StepSnapshot& s);

  const StepCounter& counter() const { return counter_; }

 private:
  std::array<TouchDetector, 2> touch_;
  PassDetector pass_;
  StepCounter counter_;
};

}  // namespace pdw
