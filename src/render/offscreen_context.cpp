#include "render/offscreen_context.hpp"

#include "scene/input_error.hpp"

namespace trike::render {

std::unique_ptr<OffscreenContext> create_osmesa_context();
#ifdef TRIKE_HAVE_EGL
std::unique_ptr<OffscreenContext> create_egl_context();
#endif

const char* backend_name(GlBackend backend) {
  switch (backend) {
    case GlBackend::OSMesa: return "osmesa";
    case GlBackend::Egl: return "egl";
  }
  return "?";
}

GlBackend parse_backend(const std::string& name) {
  if (name == "osmesa") return GlBackend::OSMesa;
  if (name == "egl") {
#ifdef TRIKE_HAVE_EGL
    return GlBackend::Egl;
#else
    throw InputError("--gl egl: this build has no EGL backend (install Debian's libegl-dev and rebuild)");
#endif
  }
  throw InputError("--gl: unknown backend '" + name + "' (expected osmesa or egl)");
}

std::vector<GlBackend> available_backends() {
  std::vector<GlBackend> backends{GlBackend::OSMesa};
#ifdef TRIKE_HAVE_EGL
  backends.push_back(GlBackend::Egl);
#endif
  return backends;
}

std::string OffscreenContext::renderer_description() const {
  auto str = [&](GLenum name) {
    const GLubyte* s = gl_.GetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

void OffscreenContext::load_gl(void* (*get_proc)(const char* name)) {
#define TRIKE_GL_LOAD(type, name)                                                              \
  gl_.name = reinterpret_cast<type>(get_proc("gl" #name));                                     \
  if (!gl_.name)                                                                               \
    throw RenderError(std::string(backend_name(backend_)) + ": OpenGL entry point gl" #name  \
                      " is missing (the driver does not offer OpenGL 3.3 core)");
  TRIKE_GL_FUNCTIONS(TRIKE_GL_LOAD)
#undef TRIKE_GL_LOAD
}

std::unique_ptr<OffscreenContext> create_offscreen_context(GlBackend backend) {
  switch (backend) {
    case GlBackend::OSMesa: return create_osmesa_context();
    case GlBackend::Egl:
#ifdef TRIKE_HAVE_EGL
      return create_egl_context();
#else
      throw RenderError("egl: this build has no EGL backend (install Debian's libegl-dev and rebuild)");
#endif
  }
  throw RenderError("unknown OpenGL backend");
}

}  // namespace trike::render
