#include "render/gl_resources.hpp"

#include <cstring>

#include "render/offscreen_context.hpp"

namespace trike::render {
namespace {

GLuint compile(const GlApi& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.DeleteShader(shader);
    throw RenderError(std::string("shader compilation failed: ") + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlApi& gl, const char* vertex_source, const char* fragment_source,
                             const std::vector<std::string>& attribute_names)
    : gl_(gl) {
  const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragment_source);
  id_ = gl.CreateProgram();
  gl.AttachShader(id_, vs);
  gl.AttachShader(id_, fs);
  for (std::size_t i = 0; i < attribute_names.size(); ++i)
    gl.BindAttribLocation(id_, static_cast<GLuint>(i), attribute_names[i].c_str());
  gl.LinkProgram(id_);
  gl.DeleteShader(vs);
  gl.DeleteShader(fs);
  GLint ok = 0;
  gl.GetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    gl.GetProgramInfoLog(id_, sizeof log, nullptr, log);
    gl.DeleteProgram(id_);
    throw RenderError(std::string("shader link failed: ") + log);
  }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(id_); }

VertexBuffer::VertexBuffer(const GlApi& gl, std::size_t stride_bytes, const std::vector<VertexAttribute>& attributes)
    : gl_(gl), stride_(stride_bytes) {
  gl.GenVertexArrays(1, &vao_);
  gl.GenBuffers(1, &vbo_);
  gl.BindVertexArray(vao_);
  gl.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (const VertexAttribute& a : attributes) {
    gl.EnableVertexAttribArray(a.index);
    gl.VertexAttribPointer(a.index, a.components, a.type, a.normalized, static_cast<GLsizei>(stride_),
                           reinterpret_cast<const void*>(a.offset_bytes));
  }
  gl.BindVertexArray(0);
}

VertexBuffer::~VertexBuffer() {
  gl_.DeleteBuffers(1, &vbo_);
  gl_.DeleteVertexArrays(1, &vao_);
}

void VertexBuffer::upload(const void* data, std::size_t vertex_count, bool dynamic) {
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo_);
  gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_count * stride_), data,
                 dynamic ? GL_STREAM_DRAW : GL_STATIC_DRAW);
  count_ = vertex_count;
}

void VertexBuffer::draw(std::size_t first, std::size_t count, GLenum mode) const {
  if (count == 0) return;
  gl_.BindVertexArray(vao_);
  gl_.DrawArrays(mode, static_cast<GLint>(first), static_cast<GLsizei>(count));
}

RenderTarget::RenderTarget(const GlApi& gl, int width, int height, int samples)
    : gl_(gl), width_(width), height_(height), samples_(samples) {
  auto make_rb = [&](GLenum format, int n) {
    GLuint rb = 0;
    gl.GenRenderbuffers(1, &rb);
    gl.BindRenderbuffer(GL_RENDERBUFFER, rb);
    if (n > 1)
      gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, n, format, width, height);
    else
      gl.RenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    return rb;
  };
  auto check = [&](const char* what) {
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RenderError(std::string("incomplete ") + what + " framebuffer at " + std::to_string(width) + "x" +
                        std::to_string(height));
  };
  resolve_color_ = make_rb(GL_RGBA8, 1);
  resolve_depth_ = make_rb(GL_DEPTH_COMPONENT24, 1);
  gl.GenFramebuffers(1, &resolve_fbo_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolve_color_);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, resolve_depth_);
  check("resolve");
  if (samples_ > 1) {
    draw_color_ = make_rb(GL_RGBA8, samples_);
    draw_depth_ = make_rb(GL_DEPTH_COMPONENT24, samples_);
    gl.GenFramebuffers(1, &draw_fbo_);
    gl.BindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, draw_color_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, draw_depth_);
    check("multisampled");
  }
  bind();
}

RenderTarget::~RenderTarget() {
  const GLuint fbos[] = {draw_fbo_, resolve_fbo_};
  gl_.DeleteFramebuffers(2, fbos);
  const GLuint rbs[] = {draw_color_, draw_depth_, resolve_color_, resolve_depth_};
  gl_.DeleteRenderbuffers(4, rbs);
}

void RenderTarget::bind() const {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, samples_ > 1 ? draw_fbo_ : resolve_fbo_);
  gl_.Viewport(0, 0, width_, height_);
}

void RenderTarget::copy_from(const RenderTarget& other) const {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, other.samples_ > 1 ? other.draw_fbo_ : other.resolve_fbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, samples_ > 1 ? draw_fbo_ : resolve_fbo_);
  gl_.BlitFramebuffer(0, 0, other.width_, other.height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  bind();
}

void RenderTarget::read_rgba() {
  if (samples_ > 1) {
    gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
    gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
    gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  // RGBA matches the buffer's layout, so the driver copies instead of converting.
  scratch_.resize(static_cast<std::size_t>(width_) * height_ * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
  bind();
}

void RenderTarget::read(Image& image) {
  read_rgba();
  // GL's row 0 is the bottom; images and video frames start at the top.
  const std::size_t w = static_cast<std::size_t>(width_);
  image.width = width_;
  image.height = height_;
  image.rgb.resize(w * height_ * 3);
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* src = scratch_.data() + (height_ - 1 - y) * w * 4;
    std::uint8_t* dst = image.rgb.data() + y * w * 3;
    for (std::size_t x = 0; x < w; ++x, src += 4, dst += 3) dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
  }
}

void RenderTarget::read_yuv420p(std::vector<std::uint8_t>& yuv) {
  read_rgba();
  yuv420p_from_gl_rgba(scratch_.data(), width_, height_, yuv);
}

}  // namespace trike::render
