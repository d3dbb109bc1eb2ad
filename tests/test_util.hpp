#pragma once
// Shared helpers for trike's tests: one tolerance helper, one random source.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace trike::test {

// |actual - expected| <= abs_tol + rel_tol * |expected|
inline ::testing::AssertionResult Near(double actual, double expected, double rel_tol, double abs_tol = 0.0) {
  const double err = std::abs(actual - expected);
  if (err <= abs_tol + rel_tol * std::abs(expected)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " vs expected " << expected << " (error " << err
                                       << ", allowed " << abs_tol + rel_tol * std::abs(expected) << ")";
}

// Deterministic uniform samples.
class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

 private:
  std::mt19937_64 rng_;
};

}  // namespace trike::test
