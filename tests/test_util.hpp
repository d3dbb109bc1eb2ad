#pragma once
// Shared helpers for trike's tests: one tolerance helper, one random source,
// and one way to run a command as a user runs it.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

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

// The whole content of a file ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// `text` as one word for /bin/sh: in single quotes, a quote as '\''.
inline std::string shell_quoted(const std::string& text) {
  std::string q = "'";
  for (char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct CommandResult {
  int status = -1;  // the exit status; -1 when a signal ended it
  std::string out, err;
};

// Runs `command_line` (words quoted by the caller, shell_quoted) through
// /bin/sh with its stdout and stderr in LOG_DIR/stdout.txt and
// LOG_DIR/stderr.txt, and returns its status and both outputs.
inline CommandResult run_command(const std::string& command_line, const std::filesystem::path& log_dir) {
  const std::filesystem::path out = log_dir / "stdout.txt", err = log_dir / "stderr.txt";
  const std::string command = command_line + " >" + shell_quoted(out.string()) + " 2>" + shell_quoted(err.string());
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

}  // namespace trike::test
