#pragma once
// The paper's metrics and the energy budget, accumulated from one snapshot per step. Pure logic and
// plain values (copied whole into a saved simulation state).

#include "sim/evaluation.hpp"
#include "sim/snapshot.hpp"

namespace pdw {

class MetricsAccumulator {
 public:
  MetricsAccumulator() = default;
  /// `start` is the body before the first step.
  explicit MetricsAccumulator(const StepSnapshot& start);

  /// Adds one step of length `dt` (unit: s) ending in the state `s`.
  void Add(const StepSnapshot& s, double dt);

  /// Fills distance, avg_hip, avg_roll, froude (with leg length `leg_length`, unit m, and
  /// `gravity`, unit m s^-2), flight_time and the energy budget of `e`, for a life of `time` s
  /// whose last state is `last`.
  void Fill(Evaluation& e, const StepSnapshot& last, double time, double leg_length, double gravity) const;

 private:
  double hip_x0_ = 0.0;          // the hip's position along the slope at birth (unit: m)
  double hip_integral_ = 0.0;    // of the hip's height above the lower foot (unit: m s)
  double roll_integral_ = 0.0;   // of |roll| (unit: rad s)
  double flight_time_ = 0.0;     // (unit: s)
  double initial_energy_ = 0.0;  // (unit: J)
  double last_energy_ = 0.0;     // (unit: J)
  double max_rise_ = 0.0;        // (unit: J)
};

}  // namespace pdw
