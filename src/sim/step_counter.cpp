#include "sim/step_counter.hpp"

namespace pdw {

void StepCounter::OnTouchdown(Foot foot) {
  switch (state_) {
    case State::kWaitFirstTouch:
      a_ = foot;
      state_ = State::kWaitBPassesA;
      break;
    case State::kWaitBTouch:
      if (foot == Other(a_)) state_ = State::kWaitAPassesB;
      break;
    case State::kWaitATouch:
      if (foot == a_) state_ = State::kWaitBPassesA;
      break;
    case State::kWaitBPassesA:
    case State::kWaitAPassesB:
      break;  // a second touchdown of a foot already down, or of the wrong foot: out of order
  }
}

void StepCounter::OnPass(Foot ahead) {
  const Foot b = Other(a_);
  switch (state_) {
    case State::kWaitBPassesA:
      if (ahead == b) state_ = State::kWaitBTouch;
      break;
    case State::kWaitBTouch:
      if (ahead == a_) state_ = State::kWaitBPassesA;  // B fell back behind A before landing
      break;
    case State::kWaitAPassesB:
      if (ahead == a_) {
        ++steps_;
        state_ = State::kWaitATouch;
      }
      break;
    case State::kWaitATouch:      // NOTE: a pass here is ignored, never re-armed: the step is
    case State::kWaitFirstTouch:  // already counted, and A swinging back and forth must not count again.
      break;
  }
}

}  // namespace pdw
