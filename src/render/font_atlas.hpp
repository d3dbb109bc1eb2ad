#pragma once
// Glyphs of a TrueType font (DejaVu Sans by default) rasterised once into an
// 8-bit coverage atlas with stb_truetype, at a few pixel sizes. Text is then
// drawn as textured quads (see Canvas2D::text).

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace trike::render {

// Default font: Debian's fonts-dejavu-core. TRIKE_FONT overrides it.
std::filesystem::path default_font_path();

struct GlyphQuad {
  float x0, y0, x1, y1;  // pixels, y down
  float u0, v0, u1, v1;  // atlas texture coordinates
};

class FontAtlas {
 public:
  // pixel_sizes: the text heights that will be drawn (one baked face each).
  // Throws RenderError naming the font file and the package to install.
  FontAtlas(const std::filesystem::path& font_file, const std::vector<float>& pixel_sizes);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<unsigned char>& coverage() const { return pixels_; }
  int size_count() const { return static_cast<int>(sizes_.size()); }
  float pixel_size(int face) const { return sizes_[face]; }
  // Ascent above the baseline of face `face`, pixels.
  float ascent(int face) const { return ascent_[face]; }
  float text_width(int face, const std::string& text) const;
  // Quads of `text` with its baseline starting at (x, y); pen advanced.
  void layout(int face, const std::string& text, float x, float y, std::vector<GlyphQuad>& out) const;

 private:
  struct PackedChar {
    unsigned short x0, y0, x1, y1;
    float xoff, yoff, xadvance, xoff2, yoff2;
  };
  static constexpr int kFirst = 32, kCount = 95;  // printable ASCII
  static constexpr int kMaxAtlasSide = 4096;
  int width_ = 1024, height_ = 512;
  std::vector<unsigned char> pixels_;
  std::vector<float> sizes_, ascent_;
  std::vector<std::array<PackedChar, kCount>> chars_;
  // Extra glyphs outside ASCII drawn by the figures (degree sign, Greek).
  std::vector<std::vector<std::pair<int, PackedChar>>> extra_;
  const PackedChar* find(int face, int codepoint) const;
};

}  // namespace trike::render
