#include "recording/run_dir.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "recording/atomic_file.hpp"
#include "recording/scene_toml.hpp"
#include "recording/summary_json.hpp"
#include "recording/trajectory_csv.hpp"
#include "runner/outcome.hpp"

namespace trike {

void write_run_dir(const std::string& dir, const Scene& scene, const RunResult& result, const nlohmann::json& settings,
                   bool with_trajectory) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the output directory " + dir + ": " + ec.message());
  const fs::path d(dir);
  if (with_trajectory) write_file_atomically((d / "trajectory.csv").string(), trajectory_csv(result.rows));
  write_file_atomically((d / "scene.toml").string(), scene_to_toml(scene));
  // summary.json last: its presence says the run directory is complete.
  const nlohmann::json summary =
      summary_json(scene, result.summary, settings, check_expectations(scene.expect, result.summary));
  write_file_atomically((d / "summary.json").string(), summary.dump(2) + "\n");
}

}  // namespace trike
