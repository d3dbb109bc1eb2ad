# Recording a run: trajectory.csv, summary.json and scene.toml writers, and
# atomic file writes. Uses the runner's record types (header-only).
add_library(trike_recording
  text_format.cpp
  output_path.cpp
  trajectory_csv.cpp
  summary_json.cpp
  scene_toml.cpp
  trajectory_table.cpp
)
trike_package_library(trike_recording recording)
target_link_libraries(trike_recording PUBLIC trike_scene trike_controller nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:trike_warnings>)
