#pragma once
#include <CLI/CLI.hpp>

namespace trike::cli {
// `trike run SCENE --plant NAME --out DIR`: one closed-loop run of a scene.
void add_run_command(CLI::App& app);
}  // namespace trike::cli
