#pragma once
// Draws Canvas2D batches in pixel coordinates (y down) with "over" blending:
// solid triangles with a flat shader, glyphs with one that samples the atlas.

#include <memory>

#include "render/canvas2d.hpp"
#include "render/gl_resources.hpp"

namespace trike::render {

// One uploaded canvas: its solids first, then its glyphs, in one buffer.
struct Layer2D {
  std::unique_ptr<VertexBuffer> buffer;
  std::size_t solids = 0, glyphs = 0;
};

class Painter2D {
 public:
  Painter2D(const GlApi& gl, const FontAtlas& font);
  ~Painter2D();
  Painter2D(const Painter2D&) = delete;
  Painter2D& operator=(const Painter2D&) = delete;

  Layer2D make_layer() const;
  void upload(Layer2D& layer, const Canvas2D& canvas, bool dynamic) const;
  // Sets the target size for the following draws.
  void begin(int width, int height) const;
  // All solids, then all glyphs.
  void draw(const Layer2D& layer) const;
  // Solid vertices [first, first + count) only.
  void draw_solids(const Layer2D& layer, std::size_t first, std::size_t count) const;

 private:
  const GlApi& gl_;
  ShaderProgram solid_, text_;
  GLuint atlas_ = 0;
  GLint solid_viewport_ = -1, text_viewport_ = -1;
  mutable std::vector<Vertex2D> staging_;
};

}  // namespace trike::render
