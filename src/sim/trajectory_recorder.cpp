#include "sim/trajectory_recorder.hpp"

#include <numbers>
#include <ostream>

#include <nlohmann/json.hpp>

namespace pdw {

namespace {

// NOTE: frame times are compared with this slack so that a schedule time that is an exact multiple
// of the physics step is taken at that step, not one step late through rounding.
constexpr double kScheduleSlack = 1e-12;

std::string EventText(const SimEvent& e) {
  const char* kind = e.kind == SimEvent::Kind::kTouchdown ? "touchdown" : e.kind == SimEvent::Kind::kPass ? "pass" : "step";
  return std::string(kind) + ":" + (e.foot == Foot::kLeft ? "left" : "right");
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(double record_fps) : period_(1.0 / record_fps) {}
TrajectoryRecorder::TrajectoryRecorder(double record_fps, std::ostream& out) : out_(&out), period_(1.0 / record_fps) {}

void TrajectoryRecorder::OnStart(const Simulation& sim) {
  trajectory_ = Trajectory{};
  trajectory_.slope_deg = sim.spec().slope * 180.0 / std::numbers::pi;
  trajectory_.time_step = sim.spec().time_step;
  trajectory_.record_fps = 1.0 / period_;
  trajectory_.geoms = sim.geoms();
  if (out_) *out_ << TrajectoryHeaderJson(trajectory_).dump() << "\n";
  TakeFrame(sim);
  next_frame_ = 1;
}

void TrajectoryRecorder::OnStep(const Simulation& sim) {
  for (const SimEvent& e : sim.events()) pending_events_.push_back(EventText(e));
  if (sim.time() + kScheduleSlack >= next_frame_ * period_) {
    TakeFrame(sim);
    while (next_frame_ * period_ <= sim.time() + kScheduleSlack) ++next_frame_;
  }
}

void TrajectoryRecorder::OnEnd(const Simulation& sim, const Evaluation& result) {
  for (const SimEvent& e : sim.events()) pending_events_.push_back(EventText(e));
  if (sim.time() > last_taken_) TakeFrame(sim);
  trajectory_.result = result;
  if (out_) {
    *out_ << nlohmann::json{{"result", ToJson(result)}}.dump() << "\n";
    out_->flush();
  }
}

void TrajectoryRecorder::TakeFrame(const Simulation& sim) {
  TrajectoryFrame f;
  f.time = sim.time();
  for (int i = 0; i < kPartCount; ++i) f.poses.push_back(sim.pose(static_cast<Part>(i)));
  f.contacts = sim.contacts();
  f.events = std::move(pending_events_);
  pending_events_.clear();
  f.steps = sim.steps();
  f.energy = sim.energy();
  last_taken_ = f.time;
  if (out_) {
    *out_ << TrajectoryFrameJson(f).dump() << "\n";
  } else {
    trajectory_.frames.push_back(std::move(f));
  }
}

}  // namespace pdw
