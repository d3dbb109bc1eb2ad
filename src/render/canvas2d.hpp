#pragma once
// A CPU-side batch of 2-D triangles in pixel coordinates (origin top left,
// y down): filled shapes and thick lines, and text quads kept apart so that
// solid fills never pay for a texture fetch. Text is drawn over the solids.

#include <cstdint>
#include <string>
#include <vector>

#include "render/font_atlas.hpp"

namespace trike::render {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  // Mix towards white by `amount` in [0, 1].
  Color lighter(float amount) const {
    return {r + (1 - r) * amount, g + (1 - g) * amount, b + (1 - b) * amount, a};
  }
};
Color rgb_hex(std::uint32_t hex, float alpha = 1.0f);

struct P2 {
  float x = 0, y = 0;
};

struct Vertex2D {
  float x, y, u, v;
  std::uint8_t r, g, b, a;
};

enum class Align { Left, Center, Right };

class Canvas2D {
 public:
  explicit Canvas2D(const FontAtlas* font = nullptr) : font_(font) {}
  // Solid triangles, in drawing order.
  std::vector<Vertex2D>& vertices() { return v_; }
  const std::vector<Vertex2D>& vertices() const { return v_; }
  // Glyph quads (two triangles each), textured from the font atlas.
  const std::vector<Vertex2D>& glyph_vertices() const { return glyph_v_; }
  void clear() { v_.clear(), glyph_v_.clear(); }

  void triangle(P2 a, P2 b, P2 c, Color color);
  void rect(float x0, float y0, float x1, float y1, Color color);
  // Convex polygon, filled.
  void convex(const std::vector<P2>& points, Color color);
  // Line of width `width_px`; joints of a polyline are mitred (clamped).
  void line(P2 a, P2 b, float width_px, Color color);
  void polyline(const std::vector<P2>& points, float width_px, Color color, bool closed = false);
  // Dashed polyline, dash and gap lengths in pixels.
  void dashed(const std::vector<P2>& points, float width_px, float dash_px, float gap_px, Color color);
  void disc(P2 center, float radius_px, Color color, int segments = 0);
  void ring(P2 center, float radius_px, float width_px, Color color, int segments = 0);
  // Text with its baseline at y; `face` indexes the atlas sizes.
  void text(const std::string& s, float x, float y, int face, Color color, Align align = Align::Left);
  // Text whose box is centred vertically on y.
  void text_middle(const std::string& s, float x, float y, int face, Color color, Align align = Align::Left);

  const FontAtlas* font() const { return font_; }

 private:
  const FontAtlas* font_;
  std::vector<Vertex2D> v_, glyph_v_;
  std::vector<GlyphQuad> glyphs_;
  void push(P2 p, Color c);
  void push_glyph(P2 p, Color c, float u, float v);
};

// Segments that make a circle of `radius_px` look round.
int circle_segments(float radius_px);

}  // namespace trike::render
