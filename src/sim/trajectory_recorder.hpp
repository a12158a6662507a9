#pragma once
// Records a Trajectory from a running Simulation: in memory (render simulates and draws in one
// process, with no file in between) or streamed to a file as the life goes on (long lives at a high
// record_fps do not have to fit in memory).

#include <iosfwd>

#include "sim/simulation.hpp"
#include "sim/trajectory.hpp"

namespace pdw {

class TrajectoryRecorder : public SimulationObserver {
 public:
  /// Keeps every frame in memory; trajectory() holds the life once it has ended.
  explicit TrajectoryRecorder(double record_fps);
  /// Streams each line to `out` as it is taken (docs/trajectory.md) and keeps no frames.
  TrajectoryRecorder(double record_fps, std::ostream& out);

  void OnStart(const Simulation& sim) override;
  void OnStep(const Simulation& sim) override;
  void OnEnd(const Simulation& sim, const Evaluation& result) override;

  /// The recorded life (frames only when recording in memory).
  const Trajectory& trajectory() const { return trajectory_; }
  Trajectory Take() { return std::move(trajectory_); }

 private:
  void TakeFrame(const Simulation& sim);
  std::ostream* out_ = nullptr;
  double period_;
  long long next_frame_ = 0;
  double last_taken_ = -1.0;
  std::vector<std::string> pending_events_;
  Trajectory trajectory_;
};

}  // namespace pdw
