#pragma once
#include <CLI/CLI.hpp>

namespace trike::cli {
// `trike export SCENE --format urdf|mjcf --out FILE`: the scene's robot (and
// obstacles) for other simulators (src/export/).
void add_export_command(CLI::App& app);
}  // namespace trike::cli
