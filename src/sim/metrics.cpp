#include "sim/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace pdw {

MetricsAccumulator::MetricsAccumulator(const StepSnapshot& start)
    : hip_x0_(start.hip.x()),
      initial_energy_(start.energy.Total()),
      last_energy_(start.energy.Total()) {}

void MetricsAccumulator::Add(const StepSnapshot& s, double dt) {
  const double e = s.energy.Total();
  max_rise_ = std::max(max_rise_, e - initial_energy_);
  last_energy_ = e;
  if (s.airborne) flight_time_ += dt;
  // The hip's height above the lower foot: the paper's avg_hip.
  hip_integral_ += dt * (s.hip.z() - std::min(s.feet[0].height, s.feet[1].height));
  // Roll: tilt of the torso's lateral axis out of the slope's plane (pitch about y leaves it alone).
  const Eigen::Vector3d lateral = s.torso.rotation * Eigen::Vector3d::UnitY();
  roll_integral_ += dt * std::asin(std::clamp(std::abs(lateral.z()), 0.0, 1.0));
}

void MetricsAccumulator::Fill(Evaluation& r, const StepSnapshot& last, double time, double leg_length,
                              double gravity) const {
  r.distance = last.hip.x() - hip_x0_;
  r.lifetime = time;
  r.avg_hip = time > 0 ? hip_integral_ / time : 0.0;
  r.avg_roll = time > 0 ? roll_integral_ / time : 0.0;
  const double v = time > 0 ? r.distance / time : 0.0;
  r.froude = v * v / (gravity * leg_length);
  r.flight_time = flight_time_;
  r.energy = {initial_energy_, last_energy_, max_rise_};
}

}  // namespace pdw
