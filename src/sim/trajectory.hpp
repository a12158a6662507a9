#pragma once
// The trajectory: a recorded life, what a renderer or an analysis needs to replay it without
// physics. In memory a `Trajectory`; on disk format "pdw-trajectory" version 1, JSON Lines
// (docs/trajectory.md):
//   line 1: header  {"format":"pdw-trajectory","version":1,"slope_deg":..,"time_step":..,
//                    "record_fps":..,"parts":[names],"geoms":[{shape,role,side,part,size,offset,rotation}]}
//   then:   frames  {"t":..,"pose":[[x,y,z,qw,qx,qy,qz] per part],"contacts":[[x,y,z]..],
//                    "events":["touchdown:left","pass:right","step:left"..],"steps":..,
//                    "energy":{"kinetic":..,"potential":..,"elastic":..}}
//   last:   result  {"result":{...Evaluation...}}
// Frames are taken on a schedule of simulated time (record_fps), so frame times do not depend on the
// physics step; the first frame is t = 0 and the last is the moment of death.
// This header knows the body model and the Evaluation only: render/ includes it, never the simulation
// (sim/trajectory_recorder.hpp records one from a running Simulation).

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "sim/body_model.hpp"
#include "sim/evaluation.hpp"

namespace pdw {

struct TrajectoryFrame {
  double time = 0;                       ///< (unit: s)
  std::vector<Pose> poses;               ///< one per Part
  std::vector<Eigen::Vector3d> contacts; ///< contact points with the incline (unit: m)
  std::vector<std::string> events;       ///< since the previous frame: "touchdown:left", "pass:right", "step:left"
  int steps = 0;                         ///< Fig. 6 double steps so far
  EnergyTerms energy;
};

struct Trajectory {
  double slope_deg = 0;                  ///< (unit: degree)
  double time_step = 0;                  ///< the physics step (unit: s)
  double record_fps = 0;                 ///< frames per simulated second
  std::vector<GeomInfo> geoms;
  std::vector<TrajectoryFrame> frames;
  std::optional<Evaluation> result;      ///< the life's result (a file always has one; a constructed scene may not)
};

/// The largest simulated time a trajectory may span (unit: s): simulation.max_time's upper bound.
inline constexpr double kMaxTrajectoryTime = 3600.0;

/// JSON of each line of the file format.
nlohmann::json TrajectoryHeaderJson(const Trajectory& t);
nlohmann::json TrajectoryFrameJson(const TrajectoryFrame& f);

/// Writes a whole trajectory in the file format.
void WriteTrajectory(std::ostream& out, const Trajectory& t);

/// Reads and validates a trajectory file: throws InputError naming the file, the line and the key on
/// anything malformed (times not increasing, a zero quaternion, a negative size, a missing result,
/// an unknown version, ...).
Trajectory ReadTrajectory(const std::string& path);
Trajectory ReadTrajectory(std::istream& in, const std::string& source);

}  // namespace pdw
