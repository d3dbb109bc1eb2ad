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

// Throws RenderError when the file cannot be written.
void write_png(const Image& image, const std::filesystem::path& path);

}  // namespace trike::render
