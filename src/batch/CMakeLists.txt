# Batch runs: run lists from scenes and sweep files, random obstacle fields,
# the thread pool with shards and resume, results tables, regression bounds.
add_library(trike_batch
  batch_plan.cpp
  random_obstacles.cpp
  batch_results.cpp
  batch_runner.cpp
  bounds.cpp
)
trike_package_library(trike_batch batch)
target_link_libraries(trike_batch PUBLIC trike_runner trike_recording nlohmann_json::nlohmann_json Threads::Threads
                                  PRIVATE PkgConfig::TOMLPP $<BUILD_INTERFACE:trike_warnings>)
