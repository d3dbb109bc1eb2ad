#include "render/painter2d.hpp"

namespace trike::render {
namespace {

const char* kVertex = R"(#version 330 core
in vec2 a_pos;
in vec2 a_uv;
in vec4 a_color;
uniform vec2 u_viewport;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pos.x / u_viewport.x * 2.0 - 1.0, 1.0 - a_pos.y / u_viewport.y * 2.0, 0.0, 1.0);
}
)";

const char* kSolidFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
out vec4 frag;
void main() { frag = v_color; }
)";

const char* kTextFragment = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 frag;
void main() { frag = vec4(v_color.rgb, v_color.a * texture(u_atlas, v_uv).r); }
)";

}  // namespace

Painter2D::Painter2D(const GlApi& gl, const FontAtlas& font)
    : gl_(gl),
      solid_(gl, kVertex, kSolidFragment, {"a_pos", "a_uv", "a_color"}),
      text_(gl, kVertex, kTextFragment, {"a_pos", "a_uv", "a_color"}) {
  gl.GenTextures(1, &atlas_);
  gl.BindTexture(GL_TEXTURE_2D, atlas_);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.width(), font.height(), 0, GL_RED, GL_UNSIGNED_BYTE,
                font.coverage().data());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  text_.use();
  gl.Uniform1i(text_.uniform("u_atlas"), 0);
  text_viewport_ = text_.uniform("u_viewport");
  solid_viewport_ = solid_.uniform("u_viewport");
}

Painter2D::~Painter2D() { gl_.DeleteTextures(1, &atlas_); }

Layer2D Painter2D::make_layer() const {
  Layer2D layer;
  layer.buffer = std::make_unique<VertexBuffer>(
      gl_, sizeof(Vertex2D),
      std::vector<VertexAttribute>{{0, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex2D, x)},
                                   {1, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex2D, u)},
                                   {2, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex2D, r)}});
  return layer;
}

void Painter2D::upload(Layer2D& layer, const Canvas2D& canvas, bool dynamic) const {
  staging_.assign(canvas.vertices().begin(), canvas.vertices().end());
  staging_.insert(staging_.end(), canvas.glyph_vertices().begin(), canvas.glyph_vertices().end());
  layer.buffer->upload(staging_, dynamic);
  layer.solids = canvas.vertices().size();
  layer.glyphs = canvas.glyph_vertices().size();
}

void Painter2D::begin(int width, int height) const {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  solid_.use();
  gl_.Uniform2f(solid_viewport_, w, h);
  text_.use();
  gl_.Uniform2f(text_viewport_, w, h);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindTexture(GL_TEXTURE_2D, atlas_);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Enable(GL_BLEND);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void Painter2D::draw(const Layer2D& layer) const {
  draw_solids(layer, 0, layer.solids);
  if (layer.glyphs == 0) return;
  text_.use();
  layer.buffer->draw(layer.solids, layer.glyphs);
}

void Painter2D::draw_solids(const Layer2D& layer, std::size_t first, std::size_t count) const {
  if (count == 0) return;
  solid_.use();
  layer.buffer->draw(first, count);
}

}  // namespace trike::render
