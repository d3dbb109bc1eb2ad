#pragma once
#include <CLI/CLI.hpp>

namespace trike::cli {
// `trike batch SCENE... [--sweep FILE] [--plants ...] [--jobs N] [--shard I/N] [--resume] --out DIR`
// and `trike batch --merge DIR... --out DIR`: many runs, results tables, regression bounds.
void add_batch_command(CLI::App& app);
}  // namespace trike::cli
