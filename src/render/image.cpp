#include "render/image.hpp"

#include <png.h>

#include <cstdio>
#include <memory>

#include "recording/atomic_file.hpp"
#include "render/offscreen_context.hpp"

namespace trike::render {

void yuv420p_from_gl_rgba(const std::uint8_t* rgba, int width, int height, std::vector<std::uint8_t>& yuv) {
  // Rec. ITU-R BT.601 in 8-bit limited range, scaled by 2^8 (the fixed point
  // swscale also uses): Y = 16 + (65.481 R + 128.553 G + 24.966 B) / 255,
  // Cb = 128 + (-37.797 R - 74.203 G + 112 B) / 255,
  // Cr = 128 + (112 R - 93.786 G - 18.214 B) / 255; coefficients * 256 rounded,
  // their sums kept exact so that grey maps to Cb = Cr = 128.
  const std::size_t w = static_cast<std::size_t>(width), h = static_cast<std::size_t>(height);
  yuv.resize(w * h * 3 / 2);
  std::uint8_t* y_plane = yuv.data();
  std::uint8_t* cb_plane = y_plane + w * h;
  std::uint8_t* cr_plane = cb_plane + (w / 2) * (h / 2);
  for (std::size_t y = 0; y < h; ++y) {
    const std::uint8_t* src = rgba + (h - 1 - y) * w * 4;
    std::uint8_t* dst = y_plane + y * w;
    for (std::size_t x = 0; x < w; ++x) {
      const int r = src[4 * x], g = src[4 * x + 1], b = src[4 * x + 2];
      dst[x] = static_cast<std::uint8_t>((66 * r + 129 * g + 25 * b + 128 + (16 << 8)) >> 8);
    }
  }
  for (std::size_t y = 0; y < h / 2; ++y) {
    const std::uint8_t* top = rgba + (h - 1 - 2 * y) * w * 4;
    const std::uint8_t* bottom = top - w * 4;
    for (std::size_t x = 0; x < w / 2; ++x) {
      const std::uint8_t* a = top + 8 * x;
      const std::uint8_t* c = bottom + 8 * x;
      const int r = a[0] + a[4] + c[0] + c[4], g = a[1] + a[5] + c[1] + c[5], b = a[2] + a[6] + c[2] + c[6];
      // Sums of four samples: divide by 4 * 256 with rounding.
      cb_plane[y * (w / 2) + x] = static_cast<std::uint8_t>((-38 * r - 74 * g + 112 * b + 512 + (128 << 10)) >> 10);
      cr_plane[y * (w / 2) + x] = static_cast<std::uint8_t>((112 * r - 94 * g - 18 * b + 512 + (128 << 10)) >> 10);
    }
  }
}

void write_png(const Image& image, const std::filesystem::path& path) {
  AtomicFile atomic(path);
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(atomic.temporary().c_str(), "wb"), &std::fclose);
  if (!file) throw RenderError("cannot write " + path.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError("libpng: out of memory writing " + path.string());
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError("libpng: failed writing " + path.string());
  }
  png_init_io(png, file.get());
  // Level 6 keeps figures small; frames of a sequence are written the same way.
  png_set_compression_level(png, 6);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(file.release()) != 0) throw RenderError("cannot write " + path.string());
  try {
    atomic.commit();
  } catch (const std::runtime_error& e) {
    throw RenderError(e.what());
  }
}

}  // namespace trike::render
