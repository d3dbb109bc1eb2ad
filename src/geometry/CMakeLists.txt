# Planar obstacle shapes: validation, nearest points, footprint clearance and
# convex decomposition. Above src/model (it uses its planar types), below the
# plants, sensors and runner that ask it questions.
add_library(trike_geometry planar_shapes.cpp)
trike_package_library(trike_geometry geometry)
target_link_libraries(trike_geometry PUBLIC trike_model PRIVATE $<BUILD_INTERFACE:trike_warnings>)
