# Output files: one atomic-write helper for every file trike writes, and the
# checks of output locations. Depends on nothing of trike's, so that the
# renderer writes its images and videos the same way.
add_library(trike_output_files
  atomic_file.cpp
  output_path.cpp
)
target_include_directories(trike_output_files PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(trike_output_files PRIVATE trike_warnings)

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
target_include_directories(trike_recording PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_recording PUBLIC trike_output_files trike_runner trike_scene trike_controller
                                             nlohmann_json::nlohmann_json PRIVATE trike_warnings)
