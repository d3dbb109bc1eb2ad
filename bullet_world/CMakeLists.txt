# The Bullet world: multibody tricycle, obstacles, contact readout, range ring.
add_library(trike_bullet
  bullet_world.cpp
  extruded_polygon.cpp
  tricycle_multibody.cpp
  bullet_plant.cpp
  range_ring.cpp
)
trike_package_library(trike_bullet bullet)
target_link_libraries(trike_bullet
  PUBLIC trike_model trike_geometry PkgConfig::BULLET nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:trike_warnings>)
