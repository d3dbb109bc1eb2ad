#include "render/canvas2d.hpp"

#include <algorithm>
#include <cmath>

namespace trike::render {
namespace {

std::uint8_t to_byte(float f) { return static_cast<std::uint8_t>(std::clamp(f, 0.0f, 1.0f) * 255.0f + 0.5f); }
constexpr float kTwoPi = 6.28318530718f;

}  // namespace

Color rgb_hex(std::uint32_t hex, float alpha) {
  return {((hex >> 16) & 0xFF) / 255.0f, ((hex >> 8) & 0xFF) / 255.0f, (hex & 0xFF) / 255.0f, alpha};
}

int circle_segments(float radius_px) { return std::clamp(static_cast<int>(radius_px * 1.5f), 12, 128); }

void Canvas2D::push(P2 p, Color c) {
  v_.push_back({p.x, p.y, 0.0f, 0.0f, to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)});
}

void Canvas2D::push_glyph(P2 p, Color c, float u, float v) {
  glyph_v_.push_back({p.x, p.y, u, v, to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)});
}

void Canvas2D::triangle(P2 a, P2 b, P2 c, Color color) {
  push(a, color);
  push(b, color);
  push(c, color);
}

void Canvas2D::rect(float x0, float y0, float x1, float y1, Color color) {
  triangle({x0, y0}, {x1, y0}, {x1, y1}, color);
  triangle({x0, y0}, {x1, y1}, {x0, y1}, color);
}

void Canvas2D::convex(const std::vector<P2>& points, Color color) {
  for (std::size_t i = 1; i + 1 < points.size(); ++i) triangle(points[0], points[i], points[i + 1], color);
}

void Canvas2D::line(P2 a, P2 b, float width_px, Color color) { polyline({a, b}, width_px, color, false); }

void Canvas2D::polyline(const std::vector<P2>& pts, float width_px, Color color, bool closed) {
  const std::size_t n = pts.size();
  if (n < 2) return;
  // Anti-aliasing without multisampling: a full-alpha core and a one-pixel
  // fringe on each side fading to transparent. Lines thinner than a pixel
  // keep a zero-width core and fade their alpha by their width instead.
  const float core = std::max(0.5f * width_px - 0.5f, 0.0f);
  const float fringe = core + 1.0f;
  const Color solid = width_px < 1.0f ? color.with_alpha(color.a * width_px) : color;
  const Color clear = solid.with_alpha(0.0f);
  // Unit offset direction at vertex i: along the bisector of the adjacent
  // segment normals, lengthened by 1/cos(half angle), clamped for sharp turns.
  auto normal = [&](std::size_t i, std::size_t j) {
    float dx = pts[j].x - pts[i].x, dy = pts[j].y - pts[i].y;
    const float len = std::hypot(dx, dy);
    if (len < 1e-6f) return P2{0, 0};
    return P2{-dy / len, dx / len};
  };
  std::vector<P2> offset(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = closed || i > 0, has_next = closed || i + 1 < n;
    P2 n0 = has_prev ? normal((i + n - 1) % n, i) : P2{0, 0};
    P2 n1 = has_next ? normal(i, (i + 1) % n) : P2{0, 0};
    if (!has_prev) n0 = n1;
    if (!has_next) n1 = n0;
    P2 m{n0.x + n1.x, n0.y + n1.y};
    const float ml = std::hypot(m.x, m.y);
    if (ml < 1e-6f) {
      offset[i] = n0;
      continue;
    }
    m = {m.x / ml, m.y / ml};
    const float cos_half = std::max(m.x * n1.x + m.y * n1.y, 0.25f);
    offset[i] = {m.x / cos_half, m.y / cos_half};
  }
  auto at = [&](std::size_t i, float d) { return P2{pts[i].x + offset[i].x * d, pts[i].y + offset[i].y * d}; };
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t s = 0; s < segments; ++s) {
    const std::size_t i = s, j = (s + 1) % n;
    // Core.
    triangle(at(i, core), at(j, core), at(j, -core), solid);
    triangle(at(i, core), at(j, -core), at(i, -core), solid);
    // Fringes, alpha interpolated from the core's edge to zero.
    for (float side : {1.0f, -1.0f}) {
      const P2 a0 = at(i, side * core), b0 = at(j, side * core), a1 = at(i, side * fringe), b1 = at(j, side * fringe);
      push(a0, solid), push(b0, solid), push(b1, clear);
      push(a0, solid), push(b1, clear), push(a1, clear);
    }
  }
}

void Canvas2D::dashed(const std::vector<P2>& pts, float width_px, float dash_px, float gap_px, Color color) {
  float phase = 0.0f;  // distance into the current dash+gap period
  const float period = dash_px + gap_px;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const P2 a = pts[i], b = pts[i + 1];
    const float len = std::hypot(b.x - a.x, b.y - a.y);
    float s = 0.0f;
    while (s < len) {
      const bool in_dash = phase < dash_px;
      const float step = std::min(len - s, in_dash ? dash_px - phase : period - phase);
      if (in_dash) {
        const float t0 = s / len, t1 = (s + step) / len;
        line({a.x + (b.x - a.x) * t0, a.y + (b.y - a.y) * t0}, {a.x + (b.x - a.x) * t1, a.y + (b.y - a.y) * t1},
             width_px, color);
      }
      s += step;
      phase = std::fmod(phase + step, period);
    }
  }
}

void Canvas2D::disc(P2 c, float r, Color color, int segments) {
  if (segments <= 0) segments = circle_segments(r);
  // Full-alpha core to r - 0.5 px, then a fringe fading out by r + 0.5 px.
  const float core = std::max(r - 0.5f, 0.0f), outer = r + 0.5f;
  const Color clear = color.with_alpha(0.0f);
  for (int i = 0; i < segments; ++i) {
    const float a0 = kTwoPi * i / segments, a1 = kTwoPi * (i + 1) / segments;
    const P2 u0{std::cos(a0), std::sin(a0)}, u1{std::cos(a1), std::sin(a1)};
    const P2 c0{c.x + core * u0.x, c.y + core * u0.y}, c1{c.x + core * u1.x, c.y + core * u1.y};
    const P2 o0{c.x + outer * u0.x, c.y + outer * u0.y}, o1{c.x + outer * u1.x, c.y + outer * u1.y};
    triangle(c, c0, c1, color);
    push(c0, color), push(c1, color), push(o1, clear);
    push(c0, color), push(o1, clear), push(o0, clear);
  }
}

void Canvas2D::ring(P2 c, float r, float width_px, Color color, int segments) {
  if (segments <= 0) segments = circle_segments(r);
  std::vector<P2> pts(segments);
  for (int i = 0; i < segments; ++i)
    pts[i] = {c.x + r * std::cos(kTwoPi * i / segments), c.y + r * std::sin(kTwoPi * i / segments)};
  polyline(pts, width_px, color, true);
}

void Canvas2D::text(const std::string& s, float x, float y, int face, Color color, Align align) {
  if (!font_) return;
  if (align != Align::Left) {
    const float w = font_->text_width(face, s);
    x -= (align == Align::Center) ? 0.5f * w : w;
  }
  glyphs_.clear();
  font_->layout(face, s, x, y, glyphs_);
  for (const GlyphQuad& q : glyphs_) {
    push_glyph({q.x0, q.y0}, color, q.u0, q.v0);
    push_glyph({q.x1, q.y0}, color, q.u1, q.v0);
    push_glyph({q.x1, q.y1}, color, q.u1, q.v1);
    push_glyph({q.x0, q.y0}, color, q.u0, q.v0);
    push_glyph({q.x1, q.y1}, color, q.u1, q.v1);
    push_glyph({q.x0, q.y1}, color, q.u0, q.v1);
  }
}

void Canvas2D::text_middle(const std::string& s, float x, float y, int face, Color color, Align align) {
  if (!font_) return;
  // Digits and capitals are about 0.72 of the pixel size tall in DejaVu Sans.
  text(s, x, y + 0.36f * font_->pixel_size(face), face, color, align);
}

}  // namespace trike::render
