// Cameras (render/camera.hpp).

#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "render/camera.hpp"
#include "render/reference_scene.hpp"

namespace pdw::render {
namespace {

TEST(ParseCameraMode, AcceptsTheFourModes) {
  EXPECT_EQ(ParseCameraMode("tracking"), CameraMode::kTracking);
  EXPECT_EQ(ParseCameraMode("side"), CameraMode::kSide);
  EXPECT_EQ(ParseCameraMode("front"), CameraMode::kFront);
  EXPECT_EQ(ParseCameraMode("three-quarter"), CameraMode::kThreeQuarter);
}

TEST(ParseCameraMode, RejectsAnUnknownModeByName) {
  try {
    ParseCameraMode("drone");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown camera 'drone'"), std::string::npos) << e.what();
  }
}

TEST(SlopeToDisplay, DownhillPointsDownAndAlongX) {
  const Eigen::Vector3d downhill = SlopeToDisplay(10) * Eigen::Vector3d::UnitX();
  EXPECT_GT(downhill.x(), 0.98);
  EXPECT_LT(downhill.z(), -0.17);
}

TEST(Camera, ProjectsItsTargetToThePictureCentre) {
  Camera cam;
  const Eigen::Vector2d p = cam.Project(cam.target, 160, 120);
  EXPECT_NEAR(p.x(), 80, 1e-9);
  EXPECT_NEAR(p.y(), 60, 1e-9);
}

TEST(CameraRig, FollowsTheTorsoWithALag) {
  const Trajectory walk = ReferenceWalk(4.0, 60.0);
  const CameraRig rig(walk, CameraMode::kSide);
  const Eigen::Matrix3d r = SlopeToDisplay(walk.slope_deg);
  const double torso_x = walk.frames.back().poses[0].position.x();     // slope frame
  const double target_x = (r.transpose() * rig.At(4.0).target).x();  // back into the slope frame
  // At 0.5 m/s the first-order lag trails by about v * tau.
  EXPECT_LT(target_x, torso_x);
  EXPECT_NEAR(torso_x - target_x, 0.5 * CameraRig::kSmoothing, 0.05);
}

}  // namespace
}  // namespace pdw::render
