#include "render/font_atlas.hpp"

#include <stb_truetype.h>

#include <cstdlib>
#include <fstream>
#include <iterator>

#include "render/offscreen_context.hpp"

namespace trike::render {
namespace {

// Decodes one UTF-8 code point at s[i], advancing i (invalid bytes map to '?').
int next_codepoint(const std::string& s, std::size_t& i) {
  const auto c = static_cast<unsigned char>(s[i++]);
  if (c < 0x80) return c;
  int extra = (c >= 0xF0) ? 3 : (c >= 0xE0) ? 2 : (c >= 0xC0) ? 1 : -1;
  if (extra < 0) return '?';
  int cp = c & (0x3F >> extra);
  while (extra-- > 0 && i < s.size()) cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  return cp;
}

const int kExtraCodepoints[] = {0xB0, 0x3B4, 0x3B8, 0x3C4, 0x394, 0x2212};  // ° δ θ τ Δ −

}  // namespace

std::filesystem::path default_font_path() {
  if (const char* env = std::getenv("TRIKE_FONT"); env && *env) return env;
  return "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

FontAtlas::FontAtlas(const std::filesystem::path& font_file, const std::vector<float>& pixel_sizes)
    : sizes_(pixel_sizes) {
  std::ifstream in(font_file, std::ios::binary);
  if (!in)
    throw RenderError("cannot read font " + font_file.string() +
                      " (install Debian's fonts-dejavu-core, or point TRIKE_FONT at a .ttf)");
  const std::vector<unsigned char> ttf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  stbtt_fontinfo info;
  if (!stbtt_InitFont(&info, ttf.data(), stbtt_GetFontOffsetForIndex(ttf.data(), 0)))
    throw RenderError("not a TrueType font: " + font_file.string());

  int ascent_units = 0, descent_units = 0, gap_units = 0;
  stbtt_GetFontVMetrics(&info, &ascent_units, &descent_units, &gap_units);
  // The glyphs of every size into one atlas: 1024 x 512 covers frames up to
  // about 2200 pixels high; larger text (up to the 4096-pixel frames that
  // --size allows) doubles the atlas, up to 4096 x 4096, until it fits.
  const auto pack_all = [&]() -> bool {
    pixels_.assign(static_cast<std::size_t>(width_) * height_, 0);
    chars_.assign(sizes_.size(), {});
    extra_.assign(sizes_.size(), {});
    ascent_.clear();
    stbtt_pack_context pack;
    if (!stbtt_PackBegin(&pack, pixels_.data(), width_, height_, 0, 1, nullptr))
      throw RenderError("stb_truetype: cannot start the glyph atlas");
    // 2x horizontal oversampling keeps small tick labels crisp with linear filtering.
    stbtt_PackSetOversampling(&pack, 2, 1);
    for (std::size_t f = 0; f < sizes_.size(); ++f) {
      stbtt_packedchar packed[kCount];
      if (!stbtt_PackFontRange(&pack, ttf.data(), 0, sizes_[f], kFirst, kCount, packed)) {
        stbtt_PackEnd(&pack);
        return false;
      }
      for (int i = 0; i < kCount; ++i) {
        const stbtt_packedchar& p = packed[i];
        chars_[f][i] = {p.x0, p.y0, p.x1, p.y1, p.xoff, p.yoff, p.xadvance, p.xoff2, p.yoff2};
      }
      for (int cp : kExtraCodepoints) {
        stbtt_packedchar p;
        if (stbtt_FindGlyphIndex(&info, cp) == 0) continue;
        if (!stbtt_PackFontRange(&pack, ttf.data(), 0, sizes_[f], cp, 1, &p)) {
          stbtt_PackEnd(&pack);
          return false;
        }
        extra_[f].push_back({cp, {p.x0, p.y0, p.x1, p.y1, p.xoff, p.yoff, p.xadvance, p.xoff2, p.yoff2}});
      }
      ascent_.push_back(static_cast<float>(ascent_units) * stbtt_ScaleForPixelHeight(&info, sizes_[f]));
    }
    stbtt_PackEnd(&pack);
    return true;
  };
  while (!pack_all()) {
    if (width_ >= kMaxAtlasSide && height_ >= kMaxAtlasSide)
      throw RenderError("stb_truetype: glyph atlas too small for the requested text sizes");
    if (height_ < width_)
      height_ *= 2;
    else
      width_ *= 2;
  }
}

const FontAtlas::PackedChar* FontAtlas::find(int face, int codepoint) const {
  if (codepoint >= kFirst && codepoint < kFirst + kCount) return &chars_[face][codepoint - kFirst];
  for (const auto& [cp, pc] : extra_[face])
    if (cp == codepoint) return &pc;
  return &chars_[face]['?' - kFirst];
}

float FontAtlas::text_width(int face, const std::string& text) const {
  float w = 0.0f;
  for (std::size_t i = 0; i < text.size();) w += find(face, next_codepoint(text, i))->xadvance;
  return w;
}

void FontAtlas::layout(int face, const std::string& text, float x, float y, std::vector<GlyphQuad>& out) const {
  const float iw = 1.0f / width_, ih = 1.0f / height_;
  for (std::size_t i = 0; i < text.size();) {
    const PackedChar* p = find(face, next_codepoint(text, i));
    // Snap the pen to whole pixels so that glyph stems stay sharp.
    const float px = static_cast<float>(static_cast<int>(x + 0.5f));
    const float py = static_cast<float>(static_cast<int>(y + 0.5f));
    if (p->x1 > p->x0)
      out.push_back({px + p->xoff, py + p->yoff, px + p->xoff2, py + p->yoff2, p->x0 * iw, p->y0 * ih, p->x1 * iw,
                     p->y1 * ih});
    x += p->xadvance;
  }
}

}  // namespace trike::render
