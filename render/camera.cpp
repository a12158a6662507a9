#include "render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/input_error.hpp"
#include "render/playback.hpp"

namespace pdw::render {

namespace {
constexpr double kDegree = std::numbers::pi / 180.0;

// The walker's size sets how far the camera stands: its torso height at birth, floored.
double BodyScale(const Trajectory& t) {
  const double h = t.frames.front().poses.at(static_cast<int>(Part::kTorso)).position.z();
  return std::max(0.3, h);
}
}  // namespace

std::string_view ToString(CameraMode mode) {
  switch (mode) {
    case CameraMode::kTracking: return "tracking";
    case CameraMode::kSide: return "side";
    case CameraMode::kFront: return "front";
    case CameraMode::kThreeQuarter: return "three-quarter";
  }
  return "?";
}

CameraMode ParseCameraMode(const std::string& text, const std::string& key) {
  for (CameraMode m : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
    if (text == ToString(m)) return m;
  }
  ThrowInputError("", 0, key, "unknown camera '" + text + "' (expected tracking, side, front or three-quarter)");
}

Eigen::Matrix3d SlopeToDisplay(double slope_deg) {
  return Eigen::AngleAxisd(slope_deg * kDegree, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Eigen::Matrix4d Camera::View() const {
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d s = f.cross(up).normalized();
  const Eigen::Vector3d u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

Eigen::Matrix4d Camera::Projection(double aspect) const {
  const double f = 1.0 / std::tan(fov_y_deg * kDegree / 2);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  m(2, 3) = 2 * far_plane * near_plane / (near_plane - far_plane);
  m(3, 2) = -1;
  return m;
}

Eigen::Vector2d Camera::Project(const Eigen::Vector3d& p, int width, int height) const {
  const Eigen::Vector4d clip = Projection(double(width) / height) * View() * p.homogeneous();
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  return {(ndc.x() + 1) / 2 * width, (1 - ndc.y()) / 2 * height};
}

CameraRig::CameraRig(const Trajectory& trajectory, CameraMode mode)
    : mode_(mode), to_display_(SlopeToDisplay(trajectory.slope_deg)), distance_(2.8 * BodyScale(trajectory)) {
  const auto torso = static_cast<std::size_t>(Part::kTorso);
  Eigen::Vector3d s = trajectory.frames.front().poses.at(torso).position;
  Eigen::Vector2d h(1, 0);
  double last_t = trajectory.frames.front().time;
  for (const TrajectoryFrame& f : trajectory.frames) {
    const double dt = f.time - last_t;
    const double a = 1.0 - std::exp(-std::max(0.0, dt) / kSmoothing);
    const Eigen::Vector3d p = f.poses.at(torso).position;
    // Heading follows the smoothed motion in the slope plane, once it is large enough to mean anything.
    const Eigen::Vector2d step = (p - s).head<2>() * a;
    if (step.norm() > 1e-6) h = (h + step.normalized() * a).normalized();
    s += a * (p - s);
    times_.push_back(f.time);
    track_.push_back(s);
    heading_.push_back(h);
    last_t = f.time;
  }
}

Camera CameraRig::At(double t) const {
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const std::size_t i = it == times_.begin() ? 0 : std::size_t(it - times_.begin()) - 1;
  Eigen::Vector3d s = track_[i];
  Eigen::Vector2d h = heading_[i];
  if (i + 1 < times_.size() && times_[i + 1] > times_[i]) {
    const double u = std::clamp((t - times_[i]) / (times_[i + 1] - times_[i]), 0.0, 1.0);
    s = (1 - u) * s + u * track_[i + 1];
    h = ((1 - u) * h + u * heading_[i + 1]).normalized();
  }
  // Aim at the middle of the body, between the torso and the incline.
  s.z() *= 0.55;
  Camera cam;
  cam.target = to_display_ * s;
  Eigen::Vector3d dir(0, -1, 0.12);  // from the target towards the eye, display frame
  switch (mode_) {
    case CameraMode::kSide: dir = {0, -1, 0.12}; break;
    case CameraMode::kFront: dir = {1, 0, 0.3}; break;
    case CameraMode::kThreeQuarter: dir = {0.75, -0.75, 0.35}; break;
    case CameraMode::kTracking: {
      // Behind-right of the heading in the slope plane, then into the display frame.
      const Eigen::Vector3d fwd(h.x(), h.y(), 0), right(h.y(), -h.x(), 0);
      dir = to_display_ * (-0.45 * fwd + 0.9 * right) + Eigen::Vector3d(0, 0, 0.35);
      break;
    }
  }
  cam.eye = cam.target + distance_ * dir.normalized();
  return cam;
}

Camera FramePath(const Trajectory& trajectory, const std::vector<double>& times, double aspect) {
  const Eigen::Matrix3d r = SlopeToDisplay(trajectory.slope_deg);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (double t : times) {
    for (const Pose& p : PosesAt(trajectory, t)) {
      const Eigen::Vector3d d = r * p.position;
      lo = lo.cwiseMin(d);
      hi = hi.cwiseMax(d);
    }
  }
  // Include the incline under the body, and a margin of one body size all round.
  const double scale = BodyScale(trajectory);
  lo.z() -= scale;
  hi.z() += 0.3 * scale;
  const Eigen::Vector3d centre = (lo + hi) / 2;
  const double half_w = (hi.x() - lo.x()) / 2 + 0.6 * scale;
  const double half_h = (hi.z() - lo.z()) / 2 + 0.3 * scale;
  Camera cam;
  cam.fov_y_deg = 30;
  const double tan_half = std::tan(cam.fov_y_deg * kDegree / 2);
  const double dist = std::max(half_h / tan_half, half_w / (tan_half * aspect)) + (hi.y() - lo.y());
  cam.target = centre;
  cam.eye = centre + Eigen::Vector3d(0, -dist, 0.08 * dist);
  return cam;
}

}  // namespace pdw::render
