#include "render/renderer.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <condition_variable>
#include <map>
#include <exception>
#include <mutex>
#include <thread>
#include <cstdio>
#include <ostream>

#include "render/chronophotograph.hpp"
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
  if (r) {
    lines.push_back("fitness " + Format("%.4g", r->fitness));
    // The whole life's gait and pace, from the evaluation (sim/gait.hpp, sim/metrics.hpp).
    const double speed = r->lifetime > 0 ? r->distance / r->lifetime : 0.0;
    lines.push_back(std::string(ToString(r->gait.gait)) + "   " + Format("%.2f m/s", speed) + "   Fr " +
                    Format("%.3g", r->froude));
  }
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
  caption_font_ = std::make_unique<Font>(std::max(9, settings.height / 36));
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
                         Image& out, int w, int h) {
  context_->MakeCurrent();
  assert(w <= settings_.width && h <= settings_.height);
  if (out.width != w || out.height != h) out = Image(w, h);
  plain_->Bind();
  if (!multisample_) {
    scene_->Draw(trajectory.slope_deg, trajectory.geoms, bodies, camera, w, h);
    plain_->ReadInto(out, w, h, 0, 0);
    return;
  }
  // NOTE: only the bodies and their shadows have hard edges (the incline's checker is a filtered
  // texture, the horizon is fogged), so only the rectangle they cover is drawn multisampled and
  // pasted over the plain picture: multisampling the whole frame costs twice a plain one on
  // llvmpipe. The window keeps the pixel grid, so the paste has no seam.
  const PixelRect box = scene_->BodiesBounds(trajectory.slope_deg, trajectory.geoms, bodies, camera, w, h);
  const std::vector<BodyInstance> none;
  if (box.width <= 0 || box.height <= 0) {
    scene_->Draw(trajectory.slope_deg, trajectory.geoms, none, camera, w, h);
    plain_->ReadInto(out, w, h, 0, 0);
    return;
  }
  // The plain picture only around the rectangle (up to four scissored strips), so no pixel is
  // shaded twice; a scissor leaves the rasterisation, and so the pixels, as in a full draw.
  const PixelRect strips[] = {{0, 0, w, box.y},
                              {0, box.y + box.height, w, h - box.y - box.height},
                              {0, box.y, box.x, box.height},
                              {box.x + box.width, box.y, w - box.x - box.width, box.height}};
  for (const PixelRect& strip : strips) {
    if (strip.width > 0 && strip.height > 0) {
      scene_->Draw(trajectory.slope_deg, trajectory.geoms, none, camera, w, h, nullptr, &strip);
    }
  }
  multisample_->Bind();
  scene_->Draw(trajectory.slope_deg, trajectory.geoms, bodies, camera, w, h, &box);
  multisample_->Resolve(box.width, box.height);
  plain_->ReadResolvedInto(out, w, h, 0, 0);
  multisample_->ReadResolvedInto(out, box.width, box.height, box.x, box.y);
}

const Image& Renderer::Frame(const Trajectory& trajectory, const CameraRig& rig, double t, const Overlay& overlay) {
  DrawScene(trajectory, {BodyInstance{PosesAt(trajectory, t), 0}}, rig.At(t), image_, settings_.width, settings_.height);
  DrawOverlay(image_, trajectory, t, overlay);
  return image_;
}

PanelGrid LayoutPanels(int panels, int width, int height) {
  assert(panels >= 1);
  PanelGrid g;
  g.columns = panels <= 3 ? panels : int(std::ceil(std::sqrt(double(panels))));
  g.rows = (panels + g.columns - 1) / g.columns;
  // NOTE: even sizes, so a panel could itself be a yuv420p video; the picture keeps its size and
  // any leftover pixels stay black.
  g.width = std::max(2, width / g.columns / 2 * 2);
  g.height = std::max(2, height / g.rows / 2 * 2);
  return g;
}

const Image& Renderer::Frame(const std::vector<PanelView>& panels, double t) {
  if (panels.size() == 1) {
    const PanelView& p = panels.front();
    return Frame(*p.trajectory, *p.rig, std::min(t, p.trajectory->frames.back().time), p.overlay);
  }
  const PanelGrid g = LayoutPanels(int(panels.size()), settings_.width, settings_.height);
  if (image_.width != settings_.width || image_.height != settings_.height) image_ = Image(settings_.width, settings_.height);
  std::fill(image_.rgb.begin(), image_.rgb.end(), std::uint8_t{0});
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const PanelView& p = panels[i];
    // One clock: a life that has ended shows its last moment.
    const double tp = std::min(t, p.trajectory->frames.back().time);
    DrawScene(*p.trajectory, {BodyInstance{PosesAt(*p.trajectory, tp), 0}}, p.rig->At(tp), panel_, g.width, g.height);
    DrawOverlay(panel_, *p.trajectory, tp, p.overlay);
    Blit(panel_, image_, int(i % g.columns) * g.width, int(i / g.columns) * g.height);
  }
  return image_;
}

Image Renderer::Scene(const Trajectory& trajectory, const std::vector<BodyInstance>& bodies, const Camera& camera) {
  Image out;
  DrawScene(trajectory, bodies, camera, out, settings_.width, settings_.height);
  return out;
}

Image Renderer::Filmstrip(const Trajectory& trajectory, int count, const Overlay& overlay) {
  const ChronophotographPlan plan = PlanChronophotograph(trajectory, count, double(settings_.width) / settings_.height);
  Image out = Scene(trajectory, plan.bodies, plan.camera);
  DrawOverlay(out, trajectory, plan.times.back(), overlay);
  if (overlay.enabled) DrawPanel(out, *caption_font_, {plan.caption}, /*bottom=*/true);
  return out;
}

Image Renderer::ContactSheet(const Trajectory& trajectory, CameraMode mode, int grid, const Overlay& overlay) {
  grid = std::max(1, grid);
  const CameraRig rig(trajectory, mode, double(settings_.width) / settings_.height);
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
  if (overlay.enabled) {
    DrawPanel(sheet, *font_, OverlayLines(trajectory, t0 + span, overlay));
    DrawPanel(sheet, *caption_font_,
              {"t = " + Format("%.2f", t0) + " to " + Format("%.2f s", t0 + span) + ", " + std::to_string(cells) +
               " frames evenly spaced in time"},
              /*bottom=*/true);
  }
  return sheet;
}

long long Renderer::Video(const Trajectory& trajectory, CameraMode mode, const std::string& path,
                          VideoSettings settings, const Overlay& overlay, double hold) {
  return Video({VideoSource{&trajectory, overlay}}, mode, path, settings, hold);
}

long long Renderer::Video(const std::vector<VideoSource>& sources, CameraMode mode, const std::string& path,
                          VideoSettings settings, double hold) {
  assert(!sources.empty());
  settings.width = settings_.width;
  settings.height = settings_.height;
  Mp4Encoder encoder(path, settings);
  const PanelGrid grid = LayoutPanels(int(sources.size()), settings_.width, settings_.height);
  const double aspect = sources.size() == 1 ? double(settings_.width) / settings_.height : double(grid.width) / grid.height;
  std::vector<CameraRig> rigs;
  std::vector<PanelView> panels;
  const Trajectory* longest = sources.front().trajectory;
  for (const VideoSource& s : sources) {
    rigs.emplace_back(*s.trajectory, mode, aspect);
    if (s.trajectory->frames.back().time > longest->frames.back().time) longest = s.trajectory;
  }
  for (std::size_t i = 0; i < sources.size(); ++i) panels.push_back({sources[i].trajectory, &rigs[i], sources[i].overlay});
  const std::vector<double> times = FrameTimes(*longest, settings.fps, hold);
  const long long total = static_cast<long long>(times.size());
  // The held frames repeat the last one exactly: render it once and encode it again.
  long long rendered = total;
  while (rendered > 1 && times[rendered - 1] == times[rendered - 2]) --rendered;

  // llvmpipe leaves a core idle while one thread transforms and bins a frame, and x264 waits for
  // frames; so frames are rendered by `workers` GL contexts on their own threads (this renderer
  // takes frames 0, k, 2k, ..., helper renderers the others) and encoded in order on another,
  // with at most kAhead frames finished but not yet encoded.
  const int workers = std::max(1, std::min(settings_.video_threads, int(std::max(1u, std::thread::hardware_concurrency()))));
  const long long kAhead = 2 * workers + 2;
  std::mutex mutex;
  std::condition_variable changed;
  std::map<long long, Image> ready;
  // Encoded frames' buffers, drawn into again: a new 720p buffer a frame cost a copy and the page
  // faults of fresh memory (about 1% of a video's CPU in a profile, besides the copy).
  std::vector<Image> spare;
  long long next = 0;  // the next frame to encode
  std::exception_ptr failure;
  auto fail = [&] {
    std::lock_guard lock(mutex);
    if (!failure) failure = std::current_exception();
    changed.notify_all();
  };
  auto render_frames = [&](Renderer& r, int first) {
    for (long long i = first; i < rendered; i += workers) {
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return i < next + kAhead || failure; });
        if (failure) return;
      }
      {
        std::lock_guard lock(mutex);
        if (!spare.empty()) {
          std::swap(r.image_, spare.back());
          spare.pop_back();
        }
      }
      r.Frame(panels, times[i]);
      Image frame;
      std::swap(frame, r.image_);  // handed over whole; the renderer gets a spare or a new one next time
      std::lock_guard lock(mutex);
      ready.emplace(i, std::move(frame));
      changed.notify_all();
    }
  };
  std::thread encode([&] {
    try {
      Image frame;
      for (;;) {
        if (next >= rendered) {
          // The hold: the last rendered frame again.
          if (next == total) return;
          encoder.Add(frame);
          std::lock_guard lock(mutex);
          ++next;
          continue;
        }
        {
          std::unique_lock lock(mutex);
          changed.wait(lock, [&] { return ready.count(next) || failure; });
          if (failure) return;
          if (!frame.rgb.empty()) spare.push_back(std::move(frame));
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
