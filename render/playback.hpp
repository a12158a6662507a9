#pragma once
// Replaying a recorded trajectory at any simulated time. Video frames are scheduled by simulated
// time (frame i shows t = i / fps), so the frame rate is independent of the physics time step and of
// the trajectory's record rate; poses between two recorded frames are interpolated.

#include <vector>

#include "sim/trajectory.hpp"

namespace pdw::render {

/// The pose of every Part at simulated time `t` (unit: s), clamped to the recorded span: positions
/// linearly interpolated, rotations slerped between the two recorded frames around `t`.
std::vector<Pose> PosesAt(const Trajectory& trajectory, double t);

/// Index of the last recorded frame at or before `t` (0 if `t` precedes the first).
std::size_t FrameIndexAt(const Trajectory& trajectory, double t);

/// Duration of the recorded life: last frame time minus first (unit: s).
double Duration(const Trajectory& trajectory);

/// Simulated times of the video frames at `fps` (frames per second of video = per simulated
/// second): t_i = first + i / fps until the end is covered, the last clamped to the moment of death,
/// then `hold` seconds of frames showing the end (unit: s, >= 0).
std::vector<double> FrameTimes(const Trajectory& trajectory, double fps, double hold = 0.0);

}  // namespace pdw::render
