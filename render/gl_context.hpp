#pragma once
// An off-screen OpenGL context. The scene code only needs "a current GL 3.0+ compatibility
// context"; this interface hides where it comes from, so that a second backend (EGL surfaceless)
// can be added beside OSMesa without touching the scene code.

#include <memory>
#include <string>

namespace pdw::render {

/// A current OpenGL context. Owns the native context; not thread-safe: use it from the thread
/// that created it. One GlContext per thread at a time.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes this context current on the calling thread (several contexts may exist at once).
  virtual void MakeCurrent() = 0;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string renderer() const = 0;
  /// GL_VERSION, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
  virtual std::string version() const = 0;
};

/// Creates an OSMesa (software, llvmpipe) compatibility-profile context and makes it current.
/// The scene draws into its own framebuffer objects, so the context's window-system buffer is
/// tiny. Throws std::runtime_error if OSMesa cannot create a context.
std::unique_ptr<GlContext> CreateOsMesaContext();

}  // namespace pdw::render
