#pragma once
// Small owners of GL objects: a shader program, a vertex buffer with its
// vertex array, and the render target (multisampled colour + depth, resolved
// into a single-sample buffer and read back as an Image).

#include <cstddef>
#include <string>
#include <vector>

#include "render/gl_api.hpp"
#include "render/image.hpp"

namespace trike::render {

struct VertexAttribute {
  GLuint index;
  GLint components;
  GLenum type;
  GLboolean normalized;
  std::size_t offset_bytes;
};

class ShaderProgram {
 public:
  // attribute_names[i] is bound to location i. Throws RenderError with the
  // compiler's log on failure.
  ShaderProgram(const GlApi& gl, const char* vertex_source, const char* fragment_source,
                const std::vector<std::string>& attribute_names);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;
  void use() const { gl_.UseProgram(id_); }
  GLint uniform(const char* name) const { return gl_.GetUniformLocation(id_, name); }

 private:
  const GlApi& gl_;
  GLuint id_ = 0;
};

class VertexBuffer {
 public:
  VertexBuffer(const GlApi& gl, std::size_t stride_bytes, const std::vector<VertexAttribute>& attributes);
  ~VertexBuffer();
  VertexBuffer(const VertexBuffer&) = delete;
  VertexBuffer& operator=(const VertexBuffer&) = delete;
  // Replaces the contents (GL_STREAM_DRAW when dynamic, GL_STATIC_DRAW otherwise).
  void upload(const void* data, std::size_t vertex_count, bool dynamic);
  template <class Vertex>
  void upload(const std::vector<Vertex>& vertices, bool dynamic) {
    upload(vertices.data(), vertices.size(), dynamic);
  }
  // Draws vertices [first, first + count) as triangles (or `mode`).
  void draw(std::size_t first, std::size_t count, GLenum mode = GL_TRIANGLES) const;
  void draw_all(GLenum mode = GL_TRIANGLES) const { draw(0, count_, mode); }
  std::size_t size() const { return count_; }

 private:
  const GlApi& gl_;
  std::size_t stride_;
  GLuint vao_ = 0, vbo_ = 0;
  std::size_t count_ = 0;
};

class RenderTarget {
 public:
  // samples = 1 renders straight into the resolve buffer.
  RenderTarget(const GlApi& gl, int width, int height, int samples);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  void bind() const;
  // Copies `other`'s colour samples (same size and sample count) into this
  // target and binds it: a cached background instead of a clear.
  void copy_from(const RenderTarget& other) const;
  // Resolves the samples and reads the pixels into `image`, top row first.
  void read(Image& image);
  // The same pixels as a yuv420p video frame (see yuv420p_from_gl_rgba).
  void read_yuv420p(std::vector<std::uint8_t>& yuv);
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  const GlApi& gl_;
  int width_, height_, samples_;
  GLuint draw_fbo_ = 0, resolve_fbo_ = 0;
  GLuint draw_color_ = 0, draw_depth_ = 0, resolve_color_ = 0, resolve_depth_ = 0;
  std::vector<std::uint8_t> scratch_;
  // Resolves and reads GL's RGBA rows, bottom first, into scratch_.
  void read_rgba();
};

}  // namespace trike::render
