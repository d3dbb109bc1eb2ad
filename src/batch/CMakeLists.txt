# Batch runs: run lists from scenes and sweep files, random obstacle fields,
# the thread pool with shards and resume, results tables, regression bounds.
add_library(trike_batch
  batch_plan.cpp
  random_obstacles.cpp
  batch_results.cpp
  batch_runner.cpp
  bounds.cpp
)
target_include_directories(trike_batch PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_batch PUBLIC trike_runner trike_recording nlohmann_json::nlohmann_json Threads::Threads
                                  PRIVATE PkgConfig::TOMLPP trike_warnings)
