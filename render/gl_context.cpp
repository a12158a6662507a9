#include "render/gl_context.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>

#include <stdexcept>
#include <vector>

namespace pdw::render {

namespace {

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext() {
    const int attribs[] = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE,      OSMESA_COMPAT_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.0 compatibility context");
    // NOTE: 16x16 is enough; every picture is drawn into a Framebuffer of its own size.
    buffer_.assign(kSide * kSide * 4, 0);
    try {
      MakeCurrent();
    } catch (...) {
      OSMesaDestroyContext(context_);
      throw;
    }
  }

  void MakeCurrent() override {
    if (OSMesaGetCurrentContext() == context_) return;
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(context_); }
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  std::string renderer() const override { return String(GL_RENDERER); }
  std::string version() const override { return String(GL_VERSION); }

 private:
  static std::string String(GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return s ? s : "unknown";
  }
  static constexpr int kSide = 16;
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> CreateOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace pdw::render
