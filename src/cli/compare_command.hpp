#pragma once
// `trike compare SCENE --out DIR [--plants thesis,exact,bullet]`: the same
// scene and controller on several plants, side by side.

#include <CLI/CLI.hpp>

namespace trike::cli {

void add_compare_command(CLI::App& app);

}  // namespace trike::cli
