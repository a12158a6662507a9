#pragma once
// What the sensors read after one physics step, in one struct: the step counter, the metrics, the
// Poincaré section and the gait analysis are all fed this, and nothing else of the simulation.
// Everything is in the slope frame (x down the slope, y to the walker's left, z off the incline).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "sim/body_model.hpp"
#include "sim/step_counter.hpp"

namespace pdw {

/// Something that happened during the last step.
struct SimEvent {
  enum class Kind { kTouchdown, kPass, kStep } kind;
  Foot foot;  ///< the foot that touched, that passed, or (kStep) foot A
};

/// One leg's ground end (lower leg and foot) after a step.
struct FootSnapshot {
  double load = 0;                     ///< normal force from the incline (unit: N, >= 0)
  bool in_contact = false;             ///< a shape of this lower leg touches the incline now
  bool down = false;                   ///< the touch detector's state: touched down and not yet lifted
  double height = 0;                   ///< its lowest point above the incline (unit: m)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< reference point: foot centre, or shank end (unit: m)
  /// Speed of the body's material along the incline at its contact points, mean over them (unit:
  /// m s^-1); 0 when not in contact. A rolling foot has none, a sliding one has the sliding speed.
  double slip_speed = 0;
  double leg_extension = 0;            ///< the leg spring's extension from rest (unit: m; negative is compression)
};

struct StepSnapshot {
  double time = 0;                     ///< (unit: s)
  Pose torso;
  Eigen::Vector3d torso_velocity = Eigen::Vector3d::Zero();          ///< (unit: m s^-1)
  Eigen::Vector3d torso_angular_velocity = Eigen::Vector3d::Zero();  ///< (unit: rad s^-1)
  /// The hip axis's midpoint, where the torso hangs and the legs turn (unit: m), and its velocity
  /// (unit: m s^-1): the torso's centre of mass unless body.torso_height moves it off the axle.
  /// The walker's position for the metrics, the gait and the leg-above-torso rule.
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();
  Eigen::Vector3d hip_velocity = Eigen::Vector3d::Zero();
  std::array<FootSnapshot, 2> feet;    ///< indexed by Foot
  double inter_leg_angle = 0;          ///< left leg forward positive (unit: rad)
  double inter_leg_rate = 0;           ///< (unit: rad s^-1)
  bool airborne = false;               ///< no shape of the body touched the incline during the step
  double fastest_body_speed = 0;       ///< the largest linear speed of any rigid body (unit: m s^-1)
  EnergyTerms energy;
  double leg_spring_energy = 0;        ///< both leg springs (unit: J), part of energy.elastic
  double hip_spring_energy = 0;        ///< (unit: J), part of energy.elastic
  double torso_spring_energy = 0;      ///< the bisecting hip spring's (unit: J), part of energy.elastic
  int steps = 0;                       ///< Fig. 6 double steps so far
  std::vector<SimEvent> events;        ///< what happened during the step
};

}  // namespace pdw
