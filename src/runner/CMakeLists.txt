# The runner: closed- and open-loop runs, outcome and metrics, the exact
# obstacle sensor, command files, the plant registry and factory. A plant's
# library is linked here beside its registry entry (plant_registry.cpp).
add_library(trike_runner
  runner.cpp
  outcome.cpp
  exact_sensor.cpp
  command_file.cpp
  plant_registry.cpp
  plant_factory.cpp
  compare.cpp
)
trike_package_library(trike_runner runner)
target_link_libraries(trike_runner
  PUBLIC trike_controller trike_model trike_geometry trike_scene nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:trike_warnings>)
if(TRIKE_WITH_BULLET)
  # plant_registry.cpp registers the "bullet" plant, plant_factory.cpp the raycast sensor.
  target_link_libraries(trike_runner PUBLIC trike_bullet)
  target_compile_definitions(trike_runner PRIVATE TRIKE_HAVE_BULLET=1)
endif()
