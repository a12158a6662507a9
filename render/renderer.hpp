#pragma once
// The renderer: pictures and videos of a recorded trajectory. It owns an off-screen GL context
// (OSMesa), a multisampled framebuffer of the output size, the scene's display lists and the
// overlay font. It reads poses only; it never steps physics.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/video_encoder.hpp"
#include "sim/trajectory.hpp"

namespace pdw::render {

class GlContext;
class Framebuffer;
class Font;

struct RenderSettings {
  int width = 1280;     ///< (unit: px)
  int height = 720;     ///< (unit: px)
  int samples = 4;      ///< multisample antialiasing samples for the bodies (clamped to what the driver offers)
  int video_threads = 2;  ///< GL contexts rendering a video's frames in parallel (at most the cores)
  SceneStyle style;
};

/// What the overlay says. Empty fields are left out; `enabled = false` draws no overlay at all.
struct Overlay {
  bool enabled = true;
  std::string title;       ///< run name or --title
  std::string generation;  ///< e.g. "12" or "champion"
};

/// Owns the GL context and everything drawn with it. Not thread-safe; one per thread.
class Renderer {
 public:
  /// Creates the OSMesa context; if `log` is given, writes the GL renderer and version to it.
  explicit Renderer(const RenderSettings& settings, std::ostream* log = nullptr);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// One frame at simulated time `t` (unit: s) seen by `rig`, with the overlay.
  const Image& Frame(const Trajectory& trajectory, const CameraRig& rig, double t, const Overlay& overlay);

  /// A chronophotograph: `count` poses evenly spaced in time drawn on one picture from a fixed side
  /// camera that frames them all; earlier poses are paler.
  Image Filmstrip(const Trajectory& trajectory, int count, const Overlay& overlay);

  /// A `grid` x `grid` sheet of frames evenly spaced in time, each labelled with its time; the sheet
  /// is about the output size (each cell is a frame shrunk `grid` times).
  Image ContactSheet(const Trajectory& trajectory, CameraMode mode, int grid, const Overlay& overlay);

  /// Renders the whole life (plus `hold` seconds on the last frame) to an MP4 file, frames
  /// scheduled by simulated time at settings.fps. Returns the number of frames. The video size
  /// is the renderer's. Uses settings().video_threads - 1 helper contexts on their own threads
  /// and one encoding thread; frames are identical to Frame()'s whatever the thread count.
  long long Video(const Trajectory& trajectory, CameraMode mode, const std::string& path, VideoSettings settings,
                  const Overlay& overlay, double hold = 1.0);

  const std::string& gl_renderer() const { return gl_renderer_; }
  const std::string& gl_version() const { return gl_version_; }
  const RenderSettings& settings() const { return settings_; }

 private:
  void DrawOverlay(Image& img, const Trajectory& trajectory, double t, const Overlay& overlay);
  RenderSettings settings_;
  std::unique_ptr<GlContext> context_;
  void DrawScene(const Trajectory& trajectory, const std::vector<BodyInstance>& bodies, const Camera& camera,
                 Image& out);
  std::unique_ptr<Framebuffer> plain_;        ///< single-sampled, the whole picture
  std::unique_ptr<Framebuffer> multisample_;  ///< multisampled, the part the bodies cover (null: samples <= 1)
  std::unique_ptr<SceneRenderer> scene_;
  std::unique_ptr<Font> font_;
  std::string gl_renderer_, gl_version_;
  Image image_;
};

/// The overlay lines at time `t`: title and generation, fitness, steps and time, and the death
/// reason once `t` reaches the end of the life.
std::vector<std::string> OverlayLines(const Trajectory& trajectory, double t, const Overlay& overlay);

}  // namespace pdw::render
