// EGL backend: a surfaceless OpenGL 3.3 core context on Mesa's surfaceless
// platform (EGL_MESA_platform_surfaceless), which on a machine without a GPU
// runs llvmpipe. No window system, no pbuffer: drawing goes to FBOs.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <memory>
#include <string>

#include "render/offscreen_context.hpp"

namespace trike::render {
namespace {

void* egl_proc(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }

std::string egl_error_text() {
  const EGLint e = eglGetError();
  char buf[32];
  std::snprintf(buf, sizeof buf, "0x%04X", static_cast<unsigned>(e));
  return buf;
}

class EglContextImpl final : public OffscreenContext {
 public:
  EglContextImpl() : OffscreenContext(GlBackend::Egl) {
    const std::string install = " (install Debian's libegl1 and libegl-mesa0, or try --gl osmesa)";
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!get_platform_display)
      throw RenderError("egl: eglGetPlatformDisplayEXT is unavailable" + install);
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display_ == EGL_NO_DISPLAY)
      throw RenderError("egl: no surfaceless Mesa display (EGL_MESA_platform_surfaceless)" + install);
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display_, &major, &minor))
      throw RenderError("egl: eglInitialize failed, error " + egl_error_text() + install);
    if (!eglBindAPI(EGL_OPENGL_API))
      throw RenderError("egl: desktop OpenGL is not offered by this EGL" + install);
    const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    // Surfaceless: a config is optional with EGL_KHR_no_config_context, but
    // asking for one keeps older drivers happy.
    if (!eglChooseConfig(display_, config_attribs, &config, 1, &count) || count < 1) config = EGL_NO_CONFIG_KHR;
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT)
      throw RenderError("egl: could not create an OpenGL 3.3 core context, error " + egl_error_text() + install);
    make_current();
    load_gl(&egl_proc);
  }
  ~EglContextImpl() override {
    if (display_ != EGL_NO_DISPLAY) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
      eglTerminate(display_);
    }
  }
  void make_current() override {
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RenderError("egl: eglMakeCurrent without a surface failed (EGL_KHR_surfaceless_context), error " +
                        egl_error_text());
  }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

std::unique_ptr<OffscreenContext> create_egl_context() { return std::make_unique<EglContextImpl>(); }

}  // namespace trike::render
