# Recording a run: trajectory.csv, summary.json and scene.toml writers, and
# atomic file writes, and the run directory of them. Above the runner: it
# writes the runner's records.
add_library(trike_recording
  text_format.cpp
  output_path.cpp
  trajectory_csv.cpp
  summary_json.cpp
  scene_toml.cpp
  trajectory_table.cpp
  run_dir.cpp
)
trike_package_library(trike_recording recording)
target_link_libraries(trike_recording PUBLIC trike_runner trike_scene trike_controller nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:trike_warnings>)
