# Exporting the scene's robot and obstacles: URDF (ROS, Gazebo, PyBullet) and
# MJCF (MuJoCo). Writes text only; MuJoCo is needed by the tests alone.
add_library(trike_export
  tricycle_bodies.cpp
  xml_text.cpp
  urdf_export.cpp
  mjcf_export.cpp
)
target_include_directories(trike_export PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
target_link_libraries(trike_export PUBLIC trike_scene PRIVATE trike_recording trike_warnings)
