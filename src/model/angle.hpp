#pragma once
// Angles on the circle.

#include <cmath>
#include <numbers>

namespace trike {

// `angle_rad` wrapped to [-pi, pi]: the short way round, for differences of
// headings and steering angles (an angle 2 pi away is the same direction).
// std::remainder rounds the quotient to the nearest integer, so the result is
// exact (no round-off beyond that of 2 pi itself) and ties go to the even
// multiple; every caller relies on this exact formula for byte-identical runs.
inline double wrap_to_pi(double angle_rad) { return std::remainder(angle_rad, 2.0 * std::numbers::pi); }

}  // namespace trike
