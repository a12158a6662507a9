#include "render/framebuffer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cassert>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/vector_clones.hpp"

namespace pdw::render {

namespace {
// One row of RGBA pixels to RGB, alpha dropped: a loop the compiler vectorises (for AVX2).
PDW_VECTOR_CLONES void RgbaRowToRgb(const std::uint8_t* __restrict src, std::uint8_t* __restrict dst, int w) {
  for (int c = 0; c < w; ++c) {
    dst[3 * c] = src[4 * c];
    dst[3 * c + 1] = src[4 * c + 1];
    dst[3 * c + 2] = src[4 * c + 2];
  }
}
}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples) : width_(width), height_(height) {
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 1, std::max(1, int(max_samples)));

  glGenFramebuffers(1, &ms_fbo_);
  glGenRenderbuffers(1, &ms_color_);
  glGenRenderbuffers(1, &ms_depth_);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  glBindRenderbuffer(GL_RENDERBUFFER, ms_color_);
  // NOTE: one sample means a plain renderbuffer: a "multisample" buffer of one sample still costs a
  // resolve blit on llvmpipe.
  const bool ms = samples_ > 1;
  auto storage = [&](GLenum format) {
    if (ms) {
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, format, width, height);
    } else {
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    }
  };
  storage(GL_RGBA8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color_);
  // The stencil bits keep planar shadows from darkening a pixel twice.
  glBindRenderbuffer(GL_RENDERBUFFER, ms_depth_);
  storage(GL_DEPTH24_STENCIL8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ms_depth_);
  const GLenum ms_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

  glGenFramebuffers(1, &resolve_fbo_);
  glGenRenderbuffers(1, &resolve_color_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolve_color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
  const GLenum resolve_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (ms_status != GL_FRAMEBUFFER_COMPLETE || resolve_status != GL_FRAMEBUFFER_COMPLETE) {
    Release();
    throw std::runtime_error("OpenGL: incomplete framebuffer " + std::to_string(width) + "x" + std::to_string(height));
  }
}

Framebuffer::~Framebuffer() { Release(); }

void Framebuffer::Release() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &ms_fbo_);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteRenderbuffers(1, &ms_color_);
  glDeleteRenderbuffers(1, &ms_depth_);
  glDeleteRenderbuffers(1, &resolve_color_);
  ms_fbo_ = resolve_fbo_ = ms_color_ = ms_depth_ = resolve_color_ = 0;
}

void Framebuffer::Bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::Read(Image& out) {
  if (out.width != width_ || out.height != height_) out = Image(width_, height_);
  ReadInto(out, width_, height_, 0, 0);
}

void Framebuffer::ReadInto(Image& out, int w, int h, int x, int y) {
  Resolve(w, h);
  ReadResolvedInto(out, w, h, x, y);
}

void Framebuffer::Resolve(int w, int h) {
  assert(w <= width_ && h <= height_);
  if (samples_ <= 1) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  // NOTE: the scissor test clips a blit too: whatever scissor the last draw left would keep part of
  // the rectangle from being resolved.
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
}

void Framebuffer::ReadResolvedInto(Image& out, int w, int h, int x, int y) {
  assert(w <= width_ && h <= height_ && x >= 0 && y >= 0 && x + w <= out.width && y + h <= out.height);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? resolve_fbo_ : ms_fbo_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // NOTE: RGBA is the renderbuffer's own layout, so Mesa copies it without a conversion pass;
  // dropping alpha here is cheaper than asking GL for RGB.
  static thread_local std::vector<std::uint8_t> rows;
  const std::size_t stride = std::size_t(w) * 4;
  rows.resize(stride * h);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // GL row 0 is the bottom: it becomes the last row of the rectangle.
  for (int r = 0; r < h; ++r) RgbaRowToRgb(&rows[stride * (h - 1 - r)], out.At(x, y + r), w);
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
}

}  // namespace pdw::render
