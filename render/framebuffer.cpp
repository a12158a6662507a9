#include "render/framebuffer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdw::render {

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
  if (samples_ > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo_);
  }
  if (out.width != width_ || out.height != height_) out = Image(width_, height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Read bottom-up rows into a staging buffer, then store them top row first.
  static thread_local std::vector<std::uint8_t> rows;
  // NOTE: RGBA is the renderbuffer's own layout, so Mesa copies it without a conversion pass;
  // dropping alpha here is cheaper than asking GL for RGB.
  const std::size_t stride = std::size_t(width_) * 4;
  rows.resize(stride * height_);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = &rows[stride * (height_ - 1 - y)];
    std::uint8_t* dst = out.At(0, y);
    for (int x = 0; x < width_; ++x, src += 4, dst += 3) {
      dst[0] = src[0];
      dst[1] = src[1];
      dst[2] = src[2];
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo_);
}

}  // namespace pdw::render
