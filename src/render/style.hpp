#pragma once
// Colours and text sizes shared by the views, chosen for print: white paper,
// light grid, grey obstacles, one colour-blind-safe hue per plant.

#include <algorithm>
#include <string>

#include "render/canvas2d.hpp"

namespace trike::render::style {

inline const Color kPaper = rgb_hex(0xFFFFFF);
inline const Color kInk = rgb_hex(0x222222);
inline const Color kGrid = rgb_hex(0xE4E4E4);
inline const Color kFrame = rgb_hex(0x404040);
inline const Color kObstacle = rgb_hex(0x8C8C8C);
inline const Color kObstacleEdge = rgb_hex(0x5A5A5A);
inline const Color kInfluence = rgb_hex(0x8C8C8C, 0.10f);
inline const Color kInfluenceEdge = rgb_hex(0x8C8C8C, 0.55f);
inline const Color kSensed = rgb_hex(0xC0392B);

// thesis blue, exact orange, bullet green (matplotlib's tab10 order), then more.
inline Color plant_color(const std::string& plant, int index) {
  if (plant == "thesis") return rgb_hex(0x1F77B4);
  if (plant == "exact") return rgb_hex(0xFF7F0E);
  if (plant == "bullet") return rgb_hex(0x2CA02C);
  static const std::uint32_t others[] = {0x9467BD, 0x8C564B, 0xE377C2, 0x17BECF, 0xBCBD22};
  return rgb_hex(others[static_cast<std::size_t>(index) % 5]);
}

// Text faces baked into the atlas, in this order.
enum Face { kTick = 0, kLabel = 1, kTitle = 2 };
// Pixel heights of the faces for an image of the given height.
inline std::vector<float> face_sizes(int image_height) {
  const float s = std::max(0.75f, static_cast<float>(image_height) / 720.0f);
  return {15.0f * s, 17.0f * s, 20.0f * s};
}

}  // namespace trike::render::style
