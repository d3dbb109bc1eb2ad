#pragma once
// A headless OpenGL 3.3 core context. Two backends: OSMesa (Debian's
// libosmesa6, the default) and EGL on Mesa's surfaceless platform (the
// replacement since Mesa removed OSMesa in 25.1). The context only provides
// the GL entry points; all drawing goes into framebuffer objects.

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl_api.hpp"

namespace trike::render {

// Failure of the rendering environment (no GL context, no ffmpeg, ...), as
// opposed to bad user input (InputError).
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

enum class GlBackend { OSMesa, Egl };

const char* backend_name(GlBackend backend);
// "osmesa" or "egl"; throws InputError otherwise.
GlBackend parse_backend(const std::string& name);
// Backends compiled into this build.
std::vector<GlBackend> available_backends();

class OffscreenContext {
 public:
  virtual ~OffscreenContext() = default;
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  GlBackend backend() const { return backend_; }
  // Makes this context current on the calling thread.
  virtual void make_current() = 0;
  const GlApi& gl() const { return gl_; }
  // GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  std::string renderer_description() const;

 protected:
  explicit OffscreenContext(GlBackend backend) : backend_(backend) {}
  // Fills gl_ through the backend's proc-address function; throws RenderError
  // naming the first missing entry point.
  void load_gl(void* (*get_proc)(const char* name));

 private:
  GlBackend backend_;
  GlApi gl_;
};

// Creates a current context on the calling thread; throws RenderError with the
// backend's name and the Debian package to install when that fails.
std::unique_ptr<OffscreenContext> create_offscreen_context(GlBackend backend);

}  // namespace trike::render
