#include "render/renderer.hpp"

#include <cmath>
#include <condition_variable>
#include <map>
#include <exception>
#include <mutex>
#include <thread>
#include <cstdio>
#include <ostream>

#include "render/framebuffer.hpp"
#include "render/gl_context.hpp"
#include "render/playback.hpp"
#include "render/text_overlay.hpp"

namespace pdw::render {

namespace {
std::string Format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
}  // namespace

std::vector<std::string> OverlayLines(const Trajectory& trajectory, double t, const Overlay& overlay) {
  std::vector<std::string> lines;
  std::string head = overlay.title;
  if (!overlay.generation.empty()) head += (head.empty() ? "" : " \u00b7 ") + std::string("generation ") + overlay.generation;
  if (!head.empty()) lines.push_back(head);
  const std::optional<Evaluation>& r = trajectory.result;
  if (r) lines.push_back("fitness " + Format("%.4g", r->fitness));
  const TrajectoryFrame& f = trajectory.frames[FrameIndexAt(trajectory, t)];
  lines.push_back("steps " + std::to_string(f.steps) + "   t = " + Format("%.2f s", t));
  const bool at_end = t >= trajectory.frames.back().time - 1e-9;
  if (at_end && r) lines.push_back("end: " + std::string(ToString(r->death)));
  return lines;
}

Renderer::Renderer(const RenderSettings& settings, std::ostream* log)
    : settings_(settings), context_(CreateOsMesaContext()) {
  gl_renderer_ = context_->renderer();
  gl_version_ = context_->version();
  plain_ = std::make_unique<Framebuffer>(settings.width, settings.height, 1);
  if (settings.samples > 1) {
    multisample_ = std::make_unique<Framebuffer>(settings.width, settings.height, settings.samples);
  }
  if (log) {
    *log << "pdw render: OpenGL " << gl_version_ << " on " << gl_renderer_ << ", "
         << (multisample_ ? multisample_->samples() : 1) << "x multisampling, " << settings.width << "x"
         << settings.height << "\n";
  }
  scene_ = std::make_unique<SceneRenderer>(settings.style);
  // Text about 1/28 of the picture high: readable at 720p, still legible on a 160x120 thumbnail.
  font_ = std::make_unique<Font>(std::max(9, settings.height / 28));
}

Renderer::~Renderer() {
  // GL objects go before the context that owns them, deleted while it is current.
  context_->MakeCurrent();
  scene_.reset();
  multisample_.reset();
  plain_.reset();
  context_.reset();
}

void Renderer::DrawOverlay(Image& img, const Trajectory& trajectory, double t, const Overlay& overlay) {
  if (overlay.enabled) DrawPanel(img, *font_, OverlayLines(trajectory, t, overlay));
}

void Renderer::DrawScene(const Trajectory& trajectory, const std::vector<BodyInstance>& bodies, const Camera& camera,
                         Image& out) {
  context_->MakeCurrent();
  const int w = settings_.width, h = settings_.height;
  plain_->Bind();
  // With multisampling the bodies are drawn only in the multisampled pass below: every pixel they
  // touch lies in its rectangle.
  scene_->Draw(trajectory.slope_deg, trajectory.geoms, multisample_ ? std::vector<BodyInstance>{} : bodies, camera, w, h);
  plain_->Read(out);
  if (!multisample_) return;
  // NOTE: only the bodies and their shadows have hard edges (the incline's checker is a filtered
  // texture, the horizon is fogged), so only the rectangle they cover is drawn again multisampled
  // and pasted over the plain picture: multisampling the whole frame costs twice a plain one on
  // llvmpipe. The window keeps the pixel grid, so the paste has no seam.
  const PixelRect box = scene_->BodiesBounds(trajectory.slope_deg, trajectory.geoms, bodies, camera, w, h);
  if (box.width <= 0 || box.height <= 0) return;
  multisample_->Bind();
  scene_->Draw(trajectory.slope_deg, trajectory.geoms, bodies, camera, w, h, &box);
  multisample_->ReadInto(out, box.width, box.height, box.x, box.y);
}

const Image& Renderer::Frame(const Trajectory& trajectory, const CameraRig& rig, double t, const Overlay& overlay) {
  DrawScene(trajectory, {BodyInstance{PosesAt(trajectory, t), 0}}, rig.At(t), image_);
  DrawOverlay(image_, trajectory, t, overlay);
  return image_;
}

Image Renderer::Filmstrip(const Trajectory& trajectory, int count, const Overlay& overlay) {
  count = std::max(2, count);
  const double t0 = trajectory.frames.front().time, span = Duration(trajectory);
  std::vector<double> times;
  std::vector<BodyInstance> bodies;
  for (int i = 0; i < count; ++i) {
    times.push_back(t0 + span * i / (count - 1));
    bodies.push_back({PosesAt(trajectory, times.back()), 0.55f * float(count - 1 - i) / float(count - 1)});
  }
  const Camera cam = FramePath(trajectory, times, double(settings_.width) / settings_.height);
  Image out;
  DrawScene(trajectory, bodies, cam, out);
  DrawOverlay(out, trajectory, times.back(), overlay);
  return out;
}

Image Renderer::ContactSheet(const Trajectory& trajectory, CameraMode mode, int grid, const Overlay& overlay) {
  grid = std::max(1, grid);
  const CameraRig rig(trajectory, mode);
  const int cw = settings_.width / grid, ch = settings_.height / grid;
  Image sheet(cw * grid, ch * grid);
  const double t0 = trajectory.frames.front().time, span = Duration(trajectory);
  const int cells = grid * grid;
  Overlay none;
  none.enabled = false;
  Font label(std::max(9, ch / 9));
  for (int i = 0; i < cells; ++i) {
    const double t = t0 + (cells > 1 ? span * i / (cells - 1) : span);
    Image cell = Downsample(Frame(trajectory, rig, t, none), grid);
    DrawPanel(cell, label, {Format("t = %.2f s", t)}, /*bottom=*/true);
    Blit(cell, sheet, (i % grid) * cw, (i / grid) * ch);
  }
  if (overlay.enabled) DrawPanel(sheet, *font_, OverlayLines(trajectory, t0 + span, overlay));
  return sheet;
}

long long Renderer::Video(const Trajectory& trajectory, CameraMode mode, const std::string& path,
                          VideoSettings settings, const Overlay& overlay, double hold) {
  settings.width = settings_.width;
  settings.height = settings_.height;
  Mp4Encoder encoder(path, settings);
  const CameraRig rig(trajectory, mode);
  const std::vector<double> times = FrameTimes(trajectory, settings.fps, hold);
  const long long total = static_cast<long long>(times.size());

  // llvmpipe leaves a core idle while one thread transforms and bins a frame, and x264 waits for
  // frames; so frames are rendered by `workers` GL contexts on their own threads (this renderer
  // takes frames 0, k, 2k, ..., helper renderers the others) and encoded in order on another,
  // with at most kAhead frames finished but not yet encoded.
  const int workers = std::max(1, std::min(settings_.video_threads, int(std::max(1u, std::thread::hardware_concurrency()))));
  const long long kAhead = 2 * workers + 2;
  std::mutex mutex;
  std::condition_variable changed;
  std::map<long long, Image> ready;
  long long next = 0;  // the next frame to encode
  std::exception_ptr failure;
  auto fail = [&] {
    std::lock_guard lock(mutex);
    if (!failure) failure = std::current_exception();
    changed.notify_all();
  };
  auto render_frames = [&](Renderer& r, int first) {
    for (long long i = first; i < total; i += workers) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return i < next + kAhead || failure; });
        if (failure) return;
      }
      Image frame = r.Frame(trajectory, rig, times[i], overlay);
      std::lock_guard lock(mutex);
      ready.emplace(i, std::move(frame));
      changed.notify_all();
    }
  };
  std::thread encode([&] {
    try {
      for (;;) {
        Image frame;
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return next == total || ready.count(next) || failure; });
          if (next == total || failure) return;
          frame = std::move(ready.at(next));
          ready.erase(next);
        }
        encoder.Add(frame);
        std::lock_guard lock(mutex);
        ++next;
        changed.notify_all();
      }
    } catch (...) {
      fail();
    }
  });
  std::vector<std::thread> helpers;
  for (int w = 1; w < workers; ++w) {
    helpers.emplace_back([&, w] {
      try {
        Renderer helper(settings_);
        render_frames(helper, w);
      } catch (...) {
        fail();
      }
    });
  }
  try {
    render_frames(*this, 0);
  } catch (...) {
    fail();
  }
  for (std::thread& h : helpers) h.join();
  encode.join();
  if (failure) std::rethrow_exception(failure);
  encoder.Finish();
  return encoder.frames();
}

}  // namespace pdw::render
