#pragma once
// Cameras for the walker. They work in the display frame: the slope frame (x down the slope, y to
// the walker's left, z normal to the incline) rotated about y by the slope angle, so that gravity is
// -z and the incline looks tilted, downhill to the right in a side view.

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/trajectory.hpp"

namespace pdw::render {

enum class CameraMode {
  kTracking,      ///< follows the torso and its heading, from behind and to the right, smoothed
  kSide,          ///< side-on from the walker's right, following the torso along the slope
  kFront,         ///< from downhill, facing the walker, following it
  kThreeQuarter,  ///< from downhill and to the right, following it
};
std::string_view ToString(CameraMode mode);
/// Parses "tracking", "side", "front" or "three-quarter"; throws InputError naming `key` otherwise.
CameraMode ParseCameraMode(const std::string& text, const std::string& key = "--camera");

/// Slope frame -> display frame (a rotation about y by the slope angle).
Eigen::Matrix3d SlopeToDisplay(double slope_deg);

/// A pinhole camera in the display frame.
struct Camera {
  Eigen::Vector3d eye{-3, -3, 1};
  Eigen::Vector3d target{0, 0, 0.5};
  Eigen::Vector3d up{0, 0, 1};
  double fov_y_deg = 35;     ///< vertical field of view (unit: degree)
  double near_plane = 0.05;  ///< (unit: m)
  double far_plane = 200;    ///< (unit: m)

  Eigen::Matrix4d View() const;
  Eigen::Matrix4d Projection(double aspect) const;
  /// Pixel coordinates (x right, y down, top-left origin) of a display-frame point.
  Eigen::Vector2d Project(const Eigen::Vector3d& display_point, int width, int height) const;
};

/// The camera of one mode along one trajectory. The torso track is smoothed in simulated time (a
/// first-order lag with time constant `kSmoothing`), so the camera does not jitter with each step
/// and its path does not depend on the video's frame rate. Immutable after construction.
class CameraRig {
 public:
  static constexpr double kSmoothing = 0.35;  ///< (unit: s)

  CameraRig(const Trajectory& trajectory, CameraMode mode);
  /// The camera at simulated time `t` (unit: s).
  Camera At(double t) const;

 private:
  CameraMode mode_;
  Eigen::Matrix3d to_display_;
  double distance_;
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> track_;    ///< smoothed torso, slope frame
  std::vector<Eigen::Vector2d> heading_;  ///< smoothed unit heading in the slope plane
};

/// A fixed side camera that frames every pose of `times` (for filmstrips).
Camera FramePath(const Trajectory& trajectory, const std::vector<double>& times, double aspect);

}  // namespace pdw::render
