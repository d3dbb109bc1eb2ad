#pragma once
#include <CLI/CLI.hpp>

namespace trike::cli {
// `trike render RUN_DIR --out FILE.mp4|FILE.gif|FILE.png|DIR/ [--view top|chase]
// [--size WxH] [--fps N] [--gl osmesa|egl] [--time T]`: figures and videos of
// a recorded run or of every plant of a compare directory; never reruns physics.
void add_render_command(CLI::App& app);
}  // namespace trike::cli
