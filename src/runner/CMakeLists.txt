# The runner: closed- and open-loop runs, outcome and metrics, the exact
# obstacle sensor, command files, and the plant factory. A plant area links
# its library here when it adds its branch to plant_factory.cpp.
add_library(trike_runner
  runner.cpp
  outcome.cpp
  exact_sensor.cpp
  command_file.cpp
  plant_factory.cpp
  compare.cpp
)
target_include_directories(trike_runner PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_runner
  PUBLIC trike_controller trike_model trike_geometry trike_scene nlohmann_json::nlohmann_json trike_bullet
  PRIVATE trike_warnings)
