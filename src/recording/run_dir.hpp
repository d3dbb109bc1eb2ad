#pragma once
// A run directory: the files `trike run` writes for one run.

#include <nlohmann/json.hpp>
#include <string>

#include "runner/runner.hpp"
#include "scene/scene.hpp"

namespace trike {

// Writes DIR/trajectory.csv (unless `with_trajectory` is false),
// DIR/summary.json and DIR/scene.toml (each to a temporary file in DIR, then
// renamed), creating DIR if needed. `settings` becomes summary.json's
// "settings". Throws std::runtime_error on I/O failure.
void write_run_dir(const std::string& dir, const Scene& scene, const RunResult& result, const nlohmann::json& settings,
                   bool with_trajectory = true);

}  // namespace trike
