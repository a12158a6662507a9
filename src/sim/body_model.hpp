#pragma once
// The body as the renderer and the trajectory file see it: its rigid parts, the shapes fixed to
// them, and their poses. No physics here: render/ and sim/trajectory.* include only this (and the
// Evaluation), never the simulation.

#include <string_view>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pdw {

/// The rigid bodies, in the order used by trajectories.
enum class Part : int { kTorso, kUpperLeft, kLowerLeft, kUpperRight, kLowerRight, kCount };
inline constexpr int kPartCount = static_cast<int>(Part::kCount);
std::string_view ToString(Part p);

enum class GeomRole { kTorso, kUpperLeg, kLowerLeg, kFoot, kArm };
std::string_view ToString(GeomRole r);

enum class Side { kCentre, kLeft, kRight };
std::string_view ToString(Side s);

/// A collision shape, fixed to one body. Renderers draw exactly these.
struct GeomInfo {
  enum class Shape { kBox, kCapsule, kSphere } shape;
  GeomRole role;
  Side side;                   ///< which side of the body it is on (an arm is on the side opposite its leg)
  Part part;                   ///< the body it is fixed to
  Eigen::Vector3d size;        ///< box: edge lengths; capsule: (radius, length, 0); sphere: (radius, 0, 0) (unit: m)
  Eigen::Vector3d offset;      ///< position in the body frame, from the body's centre of mass (unit: m)
  Eigen::Quaterniond rotation; ///< orientation in the body frame; a capsule's axis is its local z
};
std::string_view ToString(GeomInfo::Shape s);

/// Where a rigid body is.
struct Pose {
  Eigen::Vector3d position;     ///< centre of mass, slope frame (unit: m)
  Eigen::Quaterniond rotation;  ///< body to slope frame
};

/// Energy of the whole body (unit: J).
struct EnergyTerms {
  double kinetic = 0;    ///< (unit: J)
  double potential = 0;  ///< gravitational, zero at the slope's origin (unit: J)
  double elastic = 0;    ///< leg springs, hip spring and contact springs (unit: J)
  double Total() const { return kinetic + potential + elastic; }
};

}  // namespace pdw
