#pragma once
// One walker on the incline: owns the ODE world built from a WalkerSpec, steps it at a fixed time
// step, watches the feet, counts steps, applies the death rules and accumulates the metrics.
// Not thread-safe; independent Simulations may run on different threads at once.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/config.hpp"
#include "sim/body_model.hpp"
#include "sim/evaluation.hpp"
#include "sim/gait.hpp"
#include "sim/snapshot.hpp"
#include "sim/step_counter.hpp"
#include "sim/walker_spec.hpp"

namespace pdw {

class Simulation {
 public:
  Simulation(const WalkerSpec& spec, const SimulationDef& def);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one time step. Returns false (and does nothing) once the body is dead.
  bool Step();
  /// Steps until death (the evolution timer is one of the death rules).
  void Run();
  /// Only the engine's work of a step: contacts, springs, dWorldStep; no sensing, metrics or death
  /// rules. The floor that bench/sim_bench.cpp compares Step() against.
  void StepPhysicsOnly();

  bool alive() const { return alive_; }
  double time() const { return time_; }
  DeathReason death() const { return death_; }
  int steps() const { return counter_.steps(); }

  const std::vector<GeomInfo>& geoms() const { return geoms_; }
  Pose pose(Part p) const;
  /// Energy of the current state (contact springs as of the last collision pass).
  EnergyTerms energy() const;
  /// Contact points with the incline found in the last step (unit: m).
  const std::vector<Eigen::Vector3d>& contacts() const { return contact_points_; }
  /// Events of the last Step().
  const std::vector<SimEvent>& events() const { return snapshot_.events; }
  /// What the sensors read after the last Step() (after construction: the start).
  const StepSnapshot& snapshot() const { return snapshot_; }
  /// Angle between the legs, left leg forward positive (unit: rad).
  double InterLegAngle() const;
  /// Position of each foot's reference point (sphere centre, or lower leg's end cap centre).
  Eigen::Vector3d FootPoint(Foot f) const;
  /// Height of each leg's lowest point above the incline (unit: m).
  double FootHeight(Foot f) const;

  /// The metrics so far, with fitness and energy budget.
  Evaluation Result(const FitnessDef& fitness) const;

  const WalkerSpec& spec() const { return spec_; }

 private:
  struct Ode;
  void Build();
  void Collide();
  void ReadSnapshot(bool airborne);
  void Sense();
  std::optional<DeathReason> NumericalFailure() const;
  SectionState SectionNow() const;
  void Die(DeathReason r);

  WalkerSpec spec_;
  SimulationDef def_;
  std::unique_ptr<Ode> ode_;
  std::vector<GeomInfo> geoms_;

  bool alive_ = true;
  DeathReason death_ = DeathReason::kTimeout;
  double time_ = 0.0;
  long long tick_ = 0;
  StepCounter counter_;
  StepSnapshot snapshot_;
  std::vector<Eigen::Vector3d> contact_points_;
  std::vector<SectionState> section_;  // the walker at each touchdown of foot A
  GaitRecorder gait_;                  // fed snapshot_ after every step (sim/gait.hpp)

  // Accumulated metrics.
  double torso_x0_ = 0.0;
  double hip_integral_ = 0.0;
  double roll_integral_ = 0.0;
  double flight_time_ = 0.0;
  double stall_clock_ = 0.0;
  double initial_energy_ = 0.0;
  double last_energy_ = 0.0;
  double max_rise_ = 0.0;
  int messages_at_start_ = 0;
};

/// Watches a simulation: called once after construction, after every step and at the end (for
/// trajectories and gait analysis). An observer must not change the simulation.
class SimulationObserver {
 public:
  virtual ~SimulationObserver() = default;
  virtual void OnStart(const Simulation&) {}
  virtual void OnStep(const Simulation&) {}
  virtual void OnEnd(const Simulation&, const Evaluation&) {}
};

}  // namespace pdw
