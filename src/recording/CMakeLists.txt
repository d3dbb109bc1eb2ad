# Output files: one atomic-write helper for every file trike writes, and the
# checks of output locations. Depends on nothing of trike's, so that the
# renderer writes its images and videos the same way.
add_library(trike_output_files
  atomic_file.cpp
  output_path.cpp
)
trike_package_library(trike_output_files output_files)
target_link_libraries(trike_output_files PRIVATE $<BUILD_INTERFACE:trike_warnings>)

# Recording a run: trajectory.csv, summary.json and scene.toml writers and
# the run directory. Above the runner, whose record types it writes.
add_library(trike_recording
  text_format.cpp
  trajectory_csv.cpp
  summary_json.cpp
  scene_toml.cpp
  trajectory_table.cpp
  run_dir.cpp
)
trike_package_library(trike_recording recording)
target_link_libraries(trike_recording PUBLIC trike_output_files trike_runner trike_scene trike_controller
                                             nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:trike_warnings>)
