#pragma once
// An off-screen render target (colour + depth/stencil) in the current GL context: multisampled with
// a single-sampled resolve target (llvmpipe offers 4 samples), or plain when samples <= 1. The
// renderer uses one of each (see Renderer::DrawScene).

#include <cstdint>

#include "render/image.hpp"

namespace pdw::render {

/// Owns the GL framebuffer and renderbuffer objects; needs a current GlContext for its lifetime.
class Framebuffer {
 public:
  /// `samples` is clamped to GL_MAX_SAMPLES; 1 or less means no multisampling.
  /// Throws std::runtime_error if the framebuffer is incomplete.
  Framebuffer(int width, int height, int samples);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  /// Binds the multisampled target for drawing and sets the viewport.
  void Bind();
  /// Resolves the samples and reads the pixels into `out` (resized as needed), top row first.
  /// NOTE: llvmpipe hands a framebuffer's drawing to its rasteriser threads when another one is
  /// bound, and a read waits for it; so Renderer::DrawScene draws both framebuffers and resolves
  /// before it reads either (the plain picture rasterises while the multisampled pass is binned).
  void Read(Image& out);
  /// Resolves and reads the `width` x `height` rectangle at the framebuffer's origin into `out`
  /// with its top-left corner at (x, y); `out` must hold it. Resolve() then ReadResolvedInto().
  void ReadInto(Image& out, int width, int height, int x, int y);
  /// Queues the multisample resolve of the `width` x `height` rectangle at the origin (a blit);
  /// nothing for a plain framebuffer. It does not wait: the next read does.
  void Resolve(int width, int height);
  /// Reads the rectangle as ReadInto does, from the resolve target of the last Resolve() (or the
  /// plain colour buffer); waits for the drawing queued before it.
  /// NOTE: this is the one place where OpenGL's bottom-up rows are flipped.
  void ReadResolvedInto(Image& out, int width, int height, int x, int y);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void Release();
  int width_, height_, samples_;
  unsigned ms_fbo_ = 0, ms_color_ = 0, ms_depth_ = 0;
  unsigned resolve_fbo_ = 0, resolve_color_ = 0;
};

}  // namespace pdw::render
