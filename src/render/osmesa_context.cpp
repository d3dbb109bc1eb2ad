// OSMesa backend: Mesa's off-screen context on the llvmpipe rasteriser.
// <GL/glcorearb.h> (through offscreen_context.hpp) comes first: it marks the
// legacy <GL/gl.h> that <GL/osmesa.h> includes as already seen.

#include "render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include <memory>
#include <string>

namespace trike::render {
namespace {

void* osmesa_proc(const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }

class OSMesaContextImpl final : public OffscreenContext {
 public:
  OSMesaContextImpl() : OffscreenContext(GlBackend::OSMesa) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                           OSMESA_DEPTH_BITS, 0,
                           OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 3,
                           OSMESA_CONTEXT_MINOR_VERSION, 3,
                           0};
    context_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context_)
      throw RenderError(
          "osmesa: could not create an OpenGL 3.3 core context (install Debian's libosmesa6 / "
          "libosmesa6-dev, or try --gl egl)");
    make_current();
    load_gl(&osmesa_proc);
  }
  ~OSMesaContextImpl() override {
    if (context_) OSMesaDestroyContext(context_);
  }
  void make_current() override {
    // Drawing goes to framebuffer objects; the context's own buffer is 1x1.
    if (!OSMesaMakeCurrent(context_, buffer_, GL_UNSIGNED_BYTE, 1, 1))
      throw RenderError("osmesa: OSMesaMakeCurrent failed");
  }

 private:
  OSMesaContext context_ = nullptr;
  unsigned char buffer_[4] = {0, 0, 0, 0};
};

}  // namespace

std::unique_ptr<OffscreenContext> create_osmesa_context() { return std::make_unique<OSMesaContextImpl>(); }

}  // namespace trike::render
