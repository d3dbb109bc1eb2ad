#pragma once
// The scene's tricycle as URDF (ROS, Gazebo, PyBullet), and its obstacles as
// a second, static URDF: URDF describes one tree of links, and a free-moving
// robot cannot share its tree with bodies fixed to the world.
//
// The robot file (tricycle_bodies.hpp for the bodies): links frame,
// steering_fork, front_wheel, rear_wheel_2, rear_wheel_3; joints steering
// (vertical axis, frame -> fork), front_axle, rear_axle_2, rear_axle_3. All
// four are of type "continuous": revolute joints without angle limits, as
// trike's plants model them (the steering turns the short way to any
// command in (-pi, pi], and may wind past +-pi). Inertials at each body's CM;
// visual and collision geometry (the wheel colliders are [bullet]
// wheel_shape: spheres by default, as trike's Bullet plant); the wheels'
// friction as PyBullet's <contact> and Gazebo's <gazebo> extensions; the two
// actuators as ros_control transmissions, the servo law in a comment. No
// effort or velocity limits are written: trike's model has none.
//
// The obstacle file: a root link "world" and one link per obstacle, fixed to
// it, a vertical cylinder standing on the ground z = 0.

#include <string>

#include "export/tricycle_bodies.hpp"
#include "scene/scene.hpp"

namespace trike {

std::string export_urdf_robot(const Scene& scene);
std::string export_urdf_obstacles(const Scene& scene);

}  // namespace trike
