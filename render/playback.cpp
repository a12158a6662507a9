#include "render/playback.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace pdw::render {

std::size_t FrameIndexAt(const Trajectory& trajectory, double t) {
  const auto& f = trajectory.frames;
  assert(!f.empty());
  const auto it = std::upper_bound(f.begin(), f.end(), t, [](double v, const TrajectoryFrame& fr) { return v < fr.time; });
  return it == f.begin() ? 0 : std::size_t(it - f.begin()) - 1;
}

std::vector<Pose> PosesAt(const Trajectory& trajectory, double t) {
  const auto& f = trajectory.frames;
  const std::size_t i = FrameIndexAt(trajectory, t);
  if (i + 1 >= f.size() || t <= f[i].time) return f[i].poses;
  const TrajectoryFrame& a = f[i];
  const TrajectoryFrame& b = f[i + 1];
  const double span = b.time - a.time;
  const double u = span > 0 ? std::clamp((t - a.time) / span, 0.0, 1.0) : 1.0;
  std::vector<Pose> out(a.poses.size());
  for (std::size_t p = 0; p < out.size(); ++p) {
    out[p].position = (1 - u) * a.poses[p].position + u * b.poses[p].position;
    out[p].rotation = a.poses[p].rotation.normalized().slerp(u, b.poses[p].rotation.normalized());
  }
  return out;
}

double Duration(const Trajectory& trajectory) {
  return trajectory.frames.back().time - trajectory.frames.front().time;
}

std::vector<double> FrameTimes(const Trajectory& trajectory, double fps, double hold) {
  const double t0 = trajectory.frames.front().time;
  const double t1 = trajectory.frames.back().time;
  // Enough frames that the last one reaches the moment of death (it is clamped to it).
  const long long n = static_cast<long long>(std::ceil((t1 - t0) * fps - 1e-9)) + 1;
  const long long held = static_cast<long long>(std::lround(std::max(0.0, hold) * fps));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(n + held));
  for (long long i = 0; i < n; ++i) times.push_back(std::min(t1, t0 + double(i) / fps));
  for (long long i = 0; i < held; ++i) times.push_back(t1);
  return times;
}

}  // namespace pdw::render
