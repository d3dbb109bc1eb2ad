# Exporting the scene's robot and obstacles: URDF (ROS, Gazebo, PyBullet) and
# MJCF (MuJoCo). Writes text only; MuJoCo is needed by the tests alone.
add_library(trike_export
  tricycle_bodies.cpp
  xml_text.cpp
  urdf_export.cpp
  mjcf_export.cpp
)
trike_package_library(trike_export export)
target_link_libraries(trike_export PUBLIC trike_scene PRIVATE trike_recording $<BUILD_INTERFACE:trike_warnings>)
