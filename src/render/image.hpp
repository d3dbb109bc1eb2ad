#pragma once
// An 8-bit RGB image, rows top to bottom, and its PNG writer.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace trike::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 at the top

  Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// A video frame in the layout x264 encodes (yuv420p, BT.601 limited range,
// the matrix ffmpeg's swscale applies to untagged RGB): the Y plane, then Cb
// and Cr at half width and height, each chroma sample the rounded mean of a
// 2x2 block. `rgba` holds GL's readback, row 0 at the bottom; `yuv` gets
// width * height * 3 / 2 bytes, row 0 at the top. Width and height even.
void yuv420p_from_gl_rgba(const std::uint8_t* rgba, int width, int height, std::vector<std::uint8_t>& yuv);

// Throws RenderError when the file cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace trike::render
