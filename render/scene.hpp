#pragma once
// Draws a walker scene into the current OpenGL context: a sky gradient, the incline as a large
// finite checkerboard (tiles of SceneStyle::tile metres, so it shows scale and slope), the bodies
// from their ODE geometry (boxes, capsules, spheres), and their shadows projected onto the incline.
// Fixed-function OpenGL 1.x-3.0 compatibility calls, but for one small fragment shader that
// computes the checker (faster on llvmpipe than the texture it replaces; CheckerKind).

#include <array>
#include <vector>

#include "render/camera.hpp"
#include "sim/trajectory.hpp"

namespace pdw::render {

using Rgb = std::array<float, 3>;  ///< linear 0..1

/// How the incline's checker is coloured: computed per pixel by a fragment shader (what pdw draws)
/// or looked up in a mipmapped texture (what it drew before session 5; kept to test the shader
/// against, tests/render/scene_test.cpp). The two give the same picture to a level or two.
enum class CheckerKind { kShader, kTexture };

/// Colours and sizes of the scene. Defaults give the pictures in docs/renderer.md.
struct SceneStyle {
  Rgb left{0.16f, 0.40f, 0.86f};     ///< limbs on the walker's left (blue)
  Rgb right{0.92f, 0.42f, 0.10f};    ///< limbs on the walker's right (orange)
  Rgb centre{0.80f, 0.80f, 0.76f};   ///< the torso
  Rgb sky_top{0.30f, 0.50f, 0.82f};
  Rgb sky_horizon{0.86f, 0.90f, 0.95f};
  Rgb tile_light{0.72f, 0.74f, 0.68f};
  Rgb tile_dark{0.52f, 0.55f, 0.49f};
  double tile = 0.5;            ///< checker tile edge on the incline (unit: m)
  float shadow_alpha = 0.45f;   ///< how much a shadow darkens the incline (0..1)
  bool fog = true;              ///< fade the far incline into the horizon colour
  /// Skip the bodies' back faces (hidden behind their front faces: the same picture for half the
  /// triangles). Off only to test that claim (tests/render/scene_test.cpp).
  bool cull_back_faces = true;
  CheckerKind checker = CheckerKind::kShader;
  /// Draw the sky only in the rows where the incline may leave a pixel uncovered (the same picture
  /// for fewer rasterised pixels). Off only to test that claim (tests/render/scene_test.cpp).
  bool sky_where_uncovered = true;
  /// Draw a picture without bodies (the plain pass around the bodies' rectangle) with no depth
  /// buffer: the sky, then the incline over it (the same picture for less per-pixel work). Off only
  /// to test that claim (tests/render/scene_test.cpp).
  bool depthless_background = true;
};

/// One body to draw: its poses (one per Part) and how much it fades to white (0 = full colour).
struct BodyInstance {
  std::vector<Pose> poses;
  float fade = 0;
};

/// A rectangle of the picture in pixels, top-left origin (x right, y down).
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

/// Owns the display lists for the meshes and the incline; needs the current GlContext for its whole
/// lifetime. Not thread-safe.
class SceneRenderer {
 public:
  explicit SceneRenderer(SceneStyle style = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Clears the bound framebuffer and draws the scene of `geoms` on an incline of `slope_deg`,
  /// one walker per entry of `bodies`, seen by `camera`, into a `width` x `height` viewport.
  /// With `window`, only that part of the `width` x `height` picture is drawn, into a viewport of
  /// the window's size at the framebuffer's origin; its pixels match the full picture's.
  /// With `scissor` (and no window), the whole picture's viewport is used but only the pixels of
  /// that rectangle are cleared and drawn: exactly the full picture's pixels there.
  void Draw(double slope_deg, const std::vector<GeomInfo>& geoms, const std::vector<BodyInstance>& bodies,
            const Camera& camera, int width, int height, const PixelRect* window = nullptr,
            const PixelRect* scissor = nullptr) const;

  /// The pixels that the bodies and their shadows may cover in a `width` x `height` picture (the
  /// projections of their meshes' vertices), padded by 3 pixels and clipped to it; the whole picture
  /// if a body reaches behind the camera.
  PixelRect BodiesBounds(double slope_deg, const std::vector<GeomInfo>& geoms, const std::vector<BodyInstance>& bodies,
                         const Camera& camera, int width, int height) const;

  const SceneStyle& style() const { return style_; }

 private:
  void DrawBodies(const std::vector<GeomInfo>& geoms, const std::vector<BodyInstance>& bodies, bool shadow) const;
  SceneStyle style_;
  unsigned lists_ = 0;    ///< first of kListCount consecutive display lists
  unsigned checker_ = 0;          ///< the incline's checker texture (CheckerKind::kTexture), or 0
  unsigned checker_program_ = 0;  ///< the incline's checker shader (CheckerKind::kShader), or 0
};

}  // namespace pdw::render
