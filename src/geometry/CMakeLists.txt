# Planar obstacle shapes: validation, nearest points, footprint clearance and
# convex decomposition. Above src/model (it uses its planar types), below the
# plants, sensors and runner that ask it questions.
add_library(trike_geometry planar_shapes.cpp)
target_include_directories(trike_geometry PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(trike_geometry PUBLIC trike_model PRIVATE trike_warnings)
