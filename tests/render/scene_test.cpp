// The scene (render/scene.hpp): culling the bodies' back faces, the sky only where uncovered and the
// depthless background leave the picture as it was, and the checker shader draws the incline as the mipmapped checker texture did.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <string>

#include "render/framebuffer.hpp"
#include "render/gl_context.hpp"
#include "render/playback.hpp"
#include "render/reference_scene.hpp"
#include "render/renderer.hpp"

namespace pdw::render {
namespace {

// Pixels of two same-sized pictures that differ in any channel.
long DifferingPixels(const Image& a, const Image& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  }
  return n;
}

// NOTE: culling relies on every mesh being closed and wound counter-clockwise seen from outside,
// the mirrored lower capsule cap included (its winding is flipped by its negative scale). A mesh
// wound the other way loses its visible faces: dropping the cap's glFrontFace(GL_CW) makes 176 to
// 239 pixels differ here, culling front faces instead of back ones 8,000 to 14,500. With the
// culling as it is, 0 to 5 isolated pixels on the bodies differ, where a back face used to win a
// sample at a seam between two meshes.
TEST(SceneRenderer, CullingBackFacesKeepsThePicture) {
  constexpr int kWidth = 640, kHeight = 360;
  constexpr long kMaxDiffering = 40;  // of 230,400: about ten times the largest count seen (5)
  RenderSettings culled;
  culled.width = kWidth;
  culled.height = kHeight;
  RenderSettings both = culled;
  both.style.cull_back_faces = false;
  const Trajectory walk = ReferenceWalk(2.0, 60.0);
  Renderer with(culled), without(both);
  Overlay none;
  none.enabled = false;
  for (CameraMode mode : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
    const CameraRig rig(walk, mode, double(kWidth) / kHeight);
    for (double t : {0.4, 1.1, 1.7}) {
      const Image a = with.Frame(walk, rig, t, none);
      const Image b = without.Frame(walk, rig, t, none);
      const long n = DifferingPixels(a, b);
      std::cout << ToString(mode) << " t = " << t << ": " << n << " pixels differ\n";
      EXPECT_LE(n, kMaxDiffering) << ToString(mode) << " at t = " << t;
    }
  }
}

// NOTE: the sky is drawn only in the rows the incline may leave uncovered (9% of the rows in the
// tracking view at 720p, none in the front view); a band one row too narrow leaves those pixels as
// the framebuffer held them (no colour clear), which differs from the sky drawn everywhere.
TEST(SceneRenderer, SkyOnlyWhereUncoveredKeepsThePicture) {
  RenderSettings banded;
  banded.width = 640;
  banded.height = 360;
  RenderSettings everywhere = banded;
  everywhere.style.sky_where_uncovered = false;
  const Trajectory walk = ReferenceWalk(2.0, 60.0);
  Renderer with(banded), without(everywhere);
  Overlay none;
  none.enabled = false;
  for (CameraMode mode : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
    // The whole picture, and a panel of half its width (a side-by-side frame's panel).
    for (int panels : {1, 2}) {
      const PanelGrid g = LayoutPanels(panels, banded.width, banded.height);
      const CameraRig rig(walk, mode, double(g.width) / g.height);
      for (double t : {0.4, 1.1, 1.7}) {
        std::vector<PanelView> views(std::size_t(panels), PanelView{&walk, &rig, none});
        const Image a = with.Frame(views, t);
        const Image b = without.Frame(views, t);
        EXPECT_EQ(DifferingPixels(a, b), 0) << ToString(mode) << " at t = " << t << ", " << panels << " panels";
      }
    }
  }
}

// NOTE: the picture around the bodies' rectangle is drawn without a depth buffer, the sky first and
// the incline over it; with the depth test, the incline first and the sky where the depth stayed
// clear. Either order of the depthless draw that is wrong shows: the incline before the sky leaves
// the sky over the whole band of uncovered rows (thousands of pixels a frame here).
TEST(SceneRenderer, DepthlessBackgroundKeepsThePicture) {
  const Trajectory walk = ReferenceWalk(2.0, 60.0);
  Overlay none;
  none.enabled = false;
  for (CheckerKind checker : {CheckerKind::kShader, CheckerKind::kTexture}) {
    RenderSettings depthless;
    depthless.width = 640;
    depthless.height = 360;
    depthless.style.checker = checker;
    RenderSettings depth = depthless;
    depth.style.depthless_background = false;
    Renderer with(depthless), without(depth);
    for (CameraMode mode : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
      for (int panels : {1, 2}) {
        const PanelGrid g = LayoutPanels(panels, depthless.width, depthless.height);
        const CameraRig rig(walk, mode, double(g.width) / g.height);
        for (double t : {0.4, 1.7}) {
          std::vector<PanelView> views(std::size_t(panels), PanelView{&walk, &rig, none});
          const Image a = with.Frame(views, t);
          const Image b = without.Frame(views, t);
          EXPECT_EQ(DifferingPixels(a, b), 0) << ToString(mode) << " at t = " << t << ", " << panels << " panels";
        }
      }
    }
    // A chronophotograph: several bodies in one multisampled rectangle, the incline around it.
    EXPECT_EQ(DifferingPixels(with.Filmstrip(walk, 5, none), without.Filmstrip(walk, 5, none)), 0);
  }
}

// The largest channel difference and the pixels whose largest channel difference exceeds `levels`.
struct Difference {
  int largest = 0;
  long over = 0;
};
Difference ChannelDifference(const Image& a, const Image& b, int levels) {
  Difference d;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int m = 0;
    for (std::size_t k = 0; k < 3; ++k) m = std::max(m, std::abs(int(a.rgb[i + k]) - int(b.rgb[i + k])));
    d.largest = std::max(d.largest, m);
    d.over += m > levels;
  }
  return d;
}

// NOTE: only the bodies' rectangle (BodiesBounds: the meshes' vertices and their shadows', padded by
// 3 px) is multisampled; a rectangle that cut into a body, a shadow or an antialiased edge would
// paste the plain incline there, tens of levels off. Compared with the whole frame multisampled, on
// the pixels the bodies and shadows change there (the horizon differs anyway: it is aliased in the
// plain picture). Seen at 720p over the 12 frames: 4 pixels more than 8 levels apart in all, each
// alone at a seam between two meshes, where a sample moves with the window's rounding (the
// rectangle of the geoms' box corners, before session 6, gave as many). Bounds without the shadows
// put 247 to 30,795 pixels a frame more than 8 levels apart; without the capsules' caps, 17 in all.
TEST(SceneRenderer, MultisampledRectangleHoldsEveryEdgeOfTheBodies) {
  constexpr int kWidth = 1280, kHeight = 720;
  RenderSettings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  const Trajectory walk = ReferenceWalk(2.0, 60.0);
  Renderer renderer(settings);
  Overlay none;
  none.enabled = false;
  auto context = CreateOsMesaContext();
  SceneRenderer scene(settings.style);
  Framebuffer whole(kWidth, kHeight, settings.samples);
  auto multisampled = [&](const std::vector<BodyInstance>& bodies, const Camera& camera) {
    context->MakeCurrent();
    whole.Bind();
    scene.Draw(walk.slope_deg, walk.geoms, bodies, camera, kWidth, kHeight);
    whole.Resolve(kWidth, kHeight);
    Image out(kWidth, kHeight);
    whole.ReadResolvedInto(out, kWidth, kHeight, 0, 0);
    return out;
  };
  long seams = 0;  // pixels more than 8 levels apart, all frames
  for (CameraMode mode : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
    const CameraRig rig(walk, mode, double(kWidth) / kHeight);
    for (double t : {0.4, 1.1, 1.7}) {
      const Image pasted = renderer.Frame(walk, rig, t, none);
      const Image full = multisampled({BodyInstance{PosesAt(walk, t), 0}}, rig.At(t));
      const Image empty = multisampled({}, rig.At(t));
      long touched = 0, over = 0;
      int largest = 0;
      for (std::size_t i = 0; i < full.rgb.size(); i += 3) {
        if (std::equal(&full.rgb[i], &full.rgb[i] + 3, &empty.rgb[i])) continue;
        ++touched;
        int m = 0;
        for (std::size_t k = 0; k < 3; ++k) m = std::max(m, std::abs(int(pasted.rgb[i + k]) - int(full.rgb[i + k])));
        largest = std::max(largest, m);
        over += m > 8;
      }
      std::cout << ToString(mode) << " t = " << t << ": " << touched << " pixels of bodies and shadows, largest channel difference " << largest << ", " << over << " more than 8 levels apart\n";
      EXPECT_GT(touched, 2000) << ToString(mode) << " at t = " << t;
      seams += over;
    }
  }
  EXPECT_LE(seams, 10);
}

// NOTE: the shader averages the checker over a box as wide as the pixel's footprint; the texture
// over a box of the nearest power of two texels (its mip level), so the two differ by a few levels
// along tile edges at some distances. Seen at 720p: at most 16 levels in a channel, and at most
// 1,297 of 921,600 pixels (0.14%) more than 8 levels apart. A box twice as wide puts 4.2% of the
// pixels more than 8 apart; channels in the wrong order, 45%.
TEST(SceneRenderer, CheckerShaderDrawsTheMipmappedTexture) {
  constexpr int kWidth = 1280, kHeight = 720;
  constexpr int kLargest = 24;                          // the goldens' tolerance (golden_test.cpp)
  constexpr long kMaxOver8 = kWidth * kHeight / 200;    // 0.5%: 3.5 times the most seen
  RenderSettings shader;
  shader.width = kWidth;
  shader.height = kHeight;
  RenderSettings texture = shader;
  texture.style.checker = CheckerKind::kTexture;
  const Trajectory walk = ReferenceWalk(2.0, 60.0);
  Renderer with(shader), without(texture);
  Overlay none;
  none.enabled = false;
  for (CameraMode mode : {CameraMode::kTracking, CameraMode::kSide, CameraMode::kFront, CameraMode::kThreeQuarter}) {
    const CameraRig rig(walk, mode, double(kWidth) / kHeight);
    for (double t : {0.4, 1.7}) {
      const Image a = with.Frame(walk, rig, t, none);
      const Image b = without.Frame(walk, rig, t, none);
      const Difference d = ChannelDifference(a, b, 8);
      std::cout << ToString(mode) << " t = " << t << ": largest channel difference " << d.largest << ", " << d.over
                << " pixels more than 8 levels apart\n";
      EXPECT_LE(d.largest, kLargest) << ToString(mode) << " at t = " << t;
      EXPECT_LE(d.over, kMaxOver8) << ToString(mode) << " at t = " << t;
    }
  }
}

}  // namespace
}  // namespace pdw::render
