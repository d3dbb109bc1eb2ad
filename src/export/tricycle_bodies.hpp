#pragma once
// The tricycle as 3-D rigid bodies and joints, the description the exporters
// (urdf_export.hpp, mjcf_export.hpp) write. It is the robot trike's Bullet
// plant builds (bullet_world/tricycle_multibody.hpp), from the same inputs:
// the scene's [robot] parameters for everything the planar model defines,
// and the scene's [bullet] settings for what it leaves open in 3-D (the
// frame CM's height above the ground, the wheel collider, the friction).
// tests/export_test.cpp holds this description equal to Bullet's multibody.
//
// Frames (body frame of trike: x forward, y toward rear wheel 2, z up):
//   frame         origin at the frame's CM, which is the planar model's body
//                 origin; it stands cm_height_m above the ground. Mass m,
//                 yaw inertia I_cm; roll and pitch inertias of a solid box
//                 b long, l wide, kFrameBoxHeight_m high (the planar model has
//                 none). The same box, from the rear axle to the front wheel,
//                 is its collision and visual shape.
//   steering_fork revolute about the frame's z axis through the front wheel
//                 centre (x = b - c, y = 0, z = r_w1 - h): no trail, as in
//                 the planar model. A token mass, so that every moving body
//                 of a multibody has a non-singular inertia.
//   front_wheel   revolute about the fork's y axis (axle) at the fork origin;
//                 mass m_w1, spin inertia I_w1, J_w1 about both diametral
//                 axes (so that J_w1 is its inertia about the steering axis).
//   rear_wheel_2, rear_wheel_3
//                 revolute about the frame's y axis at (-c, +-l/2, r_w2 - h);
//                 mass m_w2, spin inertia I_w2, diametral I_w2/2 (thin disc).
// Positive joint rates roll the wheels forward and steer to the left.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace trike {

// The 3-D choices, equal to bullet_world's (tests/export_test.cpp checks).
constexpr double kExportFrameBoxHeight_m = 0.1;    // frame box: roll/pitch inertia and collider
constexpr double kExportForkMass_kg = 1e-4;        // token fork mass (5e-6 of the vehicle's)
constexpr double kExportForkInertia_kgm2 = 1e-9;   // token fork inertia (1e-6 of J_w1)
constexpr double kExportWheelWidth_m = 0.03;       // wheel cylinders (visual; collider when wheel_shape = cylinder)
constexpr double kExportGravity_mps2 = 9.81;       // standard gravity, along -z (MJCF)

// Mass and inertia of one body about its CM, principal axes along the body's
// own axes (every body of the tricycle is symmetric about them).
struct BodyInertia {
  double mass_kg = 0.0;
  Eigen::Vector3d principal_kgm2 = Eigen::Vector3d::Zero();  // I_xx, I_yy, I_zz about the CM
};

struct WheelBody {
  std::string link_name;            // "front_wheel", "rear_wheel_2", "rear_wheel_3"
  std::string joint_name;           // "front_axle", "rear_axle_2", "rear_axle_3"
  Eigen::Vector3d joint_origin_m;   // wheel centre in the parent's frame (fork or frame)
  double radius_m = 0.0;
  BodyInertia inertia;              // CM at the wheel centre
};

struct TricycleBodies {
  BodyInertia frame;                        // CM at the frame origin
  double cm_height_m = 0.0;                 // frame origin above the ground
  Eigen::Vector3d frame_box_size_m;         // full side lengths
  Eigen::Vector3d frame_box_centre_m;       // in the frame's coordinates
  BodyInertia fork;                         // CM at the steering pivot
  Eigen::Vector3d steering_pivot_m;         // fork origin in the frame's coordinates (front wheel centre)
  WheelBody front;                          // child of the fork
  WheelBody rear_2;                         // child of the frame, left
  WheelBody rear_3;                         // child of the frame, right
  double wheel_width_m = kExportWheelWidth_m;
  WheelShape wheel_collider = WheelShape::Sphere;
  double friction = 1.0;                    // Coulomb coefficient, wheels on ground

  double total_mass_kg() const {
    return frame.mass_kg + fork.mass_kg + front.inertia.mass_kg + rear_2.inertia.mass_kg + rear_3.inertia.mass_kg;
  }
};

// The bodies of the scene's robot. Throws InputError (naming the scene and
// the key) when the parameters are not physically meaningful.
TricycleBodies tricycle_bodies(const Scene& scene);

// Obstacle i as a static vertical cylinder standing on the ground; a
// height_m <= 0 takes [bullet] obstacle_height_m, as in the Bullet world.
double obstacle_height_m(const Scene& scene, const Obstacle& obstacle);

}  // namespace trike
