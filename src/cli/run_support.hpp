#pragma once
// What `trike run` and `trike replay` share: checking the --out directory,
// writing the run and printing its one-line summary.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike::cli {

// Exit statuses of every subcommand.
inline constexpr int kExitRan = 0;         // the run happened, whatever its outcome
inline constexpr int kExitInternal = 1;    // internal failure
inline constexpr int kExitBadInput = 2;    // bad input or usage

// --out must be a writable directory or one that can be made, and the run's
// files in it (trajectory.csv, summary.json, scene.toml) must not be any of
// `inputs`. Throws InputError naming the path; creates nothing.
void check_output_dir(const std::string& out_dir, const std::vector<std::string>& inputs = {});

// "fig5_4b on thesis: reached at t = 77.2 s; path 14.3 m; min clearance 0.41 m; 7721 steps; -> out/".
std::string one_line_summary(const Scene& scene, const RunSummary& summary, const std::string& out_dir);

// A --plant option whose valid values are the factory's plant names.
CLI::Option* add_plant_option(CLI::App& command, std::string& plant);

}  // namespace trike::cli
