#pragma once
// The trajectory file: what a renderer or an analysis needs to replay a life without physics.
// Format "pdw-trajectory" version 1, JSON Lines (one JSON object per line), documented in
// docs/trajectory.md:
//   line 1: header  {"format":"pdw-trajectory","version":1,"slope_deg":..,"time_step":..,
//                    "record_fps":..,"parts":[names],"geoms":[{shape,role,side,part,size,offset,rotation}]}
//   then:   frames  {"t":..,"pose":[[x,y,z,qw,qx,qy,qz] per part],"contacts":[[x,y,z]..],
//                    "events":["touchdown:left","pass:right","step:left"..],"steps":..,
//                    "energy":{"kinetic":..,"potential":..,"elastic":..}}
//   last:   result  {"result":{...Evaluation...}}
// Frames are taken on a schedule of simulated time (record_fps), so frame times do not depend on the
// physics step; the first frame is t = 0 and the last is the moment of death.

#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "sim/simulation.hpp"

namespace pdw {

struct TrajectoryFrame {
  double time = 0;
  std::vector<Pose> poses;  ///< one per Part
  std::vector<Eigen::Vector3d> contacts;
  std::vector<std::string> events;
  int steps = 0;
  EnergyTerms energy;
};

struct Trajectory {
  double slope_deg = 0;
  double time_step = 0;
  double record_fps = 0;
  std::vector<GeomInfo> geoms;
  std::vector<TrajectoryFrame> frames;
  nlohmann::json result;  ///< the Evaluation as JSON (empty if the file was cut short)
};

/// Writes a trajectory as the simulation runs.
class TrajectoryWriter : public SimulationObserver {
 public:
  TrajectoryWriter(std::ostream& out, double record_fps);
  void OnStart(const Simulation& sim) override;
  void OnStep(const Simulation& sim) override;
  void OnEnd(const Simulation& sim, const Evaluation& result) override;

 private:
  void WriteFrame(const Simulation& sim);
  std::ostream& out_;
  double period_;
  long long next_frame_ = 0;
  double last_written_ = -1.0;
  std::vector<std::string> pending_events_;
  int pending_steps_ = 0;
};

/// Reads a trajectory file; throws InputError naming the file and line on anything malformed.
Trajectory ReadTrajectory(const std::string& path);
Trajectory ReadTrajectory(std::istream& in, const std::string& source);

}  // namespace pdw
