#pragma once
// The step counter of the paper's Fig. 6. A step counts only after, in this order:
//   1. foot A touches the incline,  2. foot B passes foot A (along the slope),
//   3. foot B touches the incline,  4. foot A passes foot B again.
// Then the cycle starts over at 1 with the same A. Foot A is the first foot to touch down.
// Events out of order are ignored, except that B falling back behind A before B lands undoes B's
// pass: a shuffle that ends where it started is no step. The counter knows nothing of physics; sim/contact_sensor turns contacts into these events.

#include <cstdint>

namespace pdw {

enum class Foot : std::uint8_t { kLeft = 0, kRight = 1 };

constexpr Foot Other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

class StepCounter {
 public:
  enum class State : std::uint8_t { kWaitFirstTouch, kWaitBPassesA, kWaitBTouch, kWaitAPassesB, kWaitATouch };

  /// A foot went from off the incline to bearing load on it.
  void OnTouchdown(Foot foot);
  /// `ahead` moved from behind the other foot to ahead of it (along the slope).
  void OnPass(Foot ahead);

  int steps() const { return steps_; }
  State state() const { return state_; }
  /// Meaningful once state() != kWaitFirstTouch.
  Foot foot_a() const { return a_; }

 private:
  State state_ = State::kWaitFirstTouch;
  Foot a_ = Foot::kLeft;
  int steps_ = 0;
};

}  // namespace pdw
