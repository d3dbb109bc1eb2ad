#pragma once
#include <CLI/CLI.hpp>

namespace trike::cli {
// `trike replay SCENE --commands FILE --plant NAME --out DIR`: an open-loop
// run driven by a command file (any trajectory.csv is one).
void add_replay_command(CLI::App& app);
}  // namespace trike::cli
