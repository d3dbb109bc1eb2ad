#pragma once
// The sine and cosine of one angle, taken once and handed to every block
// evaluated at that angle (the thesis loop evaluates Blocks B, C and D at
// the same delta). Bit for bit what each block would compute itself.

#include <cmath>

namespace trike {

struct SinCos {
  double sin = 0.0;
  double cos = 1.0;
  SinCos() = default;
  explicit SinCos(double angle_rad) : sin(std::sin(angle_rad)), cos(std::cos(angle_rad)) {}
};

}  // namespace trike
