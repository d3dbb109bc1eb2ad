#pragma once
// The scene as an MJCF model for MuJoCo: ground plane, obstacles as static
// cylinders of the world body, the tricycle (tricycle_bodies.hpp) as a
// floating body tree at the scene's start pose, and its two actuators.
//
//   bodies    frame (free joint "frame_free"), steering_fork (hinge
//             "steering", z), front_wheel (hinge "front_axle", y),
//             rear_wheel_2, rear_wheel_3 (hinges "rear_axle_2/3", y). Explicit
//             inertials; geoms carry no mass.
//   geoms     wheel colliders ([bullet] wheel_shape: one sphere per wheel by
//             default, so one contact per wheel), wheel cylinders for the
//             eye (no contact), the frame box (touches obstacles only, as in
//             trike's Bullet world), the ground plane and the obstacles.
//   actuators "drive": a motor on front_axle, ctrl = tau_1 in N m.
//             "steering_servo": a position servo on steering, ctrl = delta_r
//             in rad: realistic, kp = k_s with the joint's damping b_s, the
//             scene's servo law exactly; ideal, a critically damped servo of
//             natural frequency kIdealServoFrequencyTimesStep / physics step about
//             J_w1, which a driver ramps to each command as trike's plants do.
//   contact   MjcfContact below: the choices that make MuJoCo's soft contact
//             roll as the rigid, rolling model does.

#include <string>

#include "scene/scene.hpp"

namespace trike {

// Natural frequency of the ideal steering servo times the physics step: the
// stiffest the explicit step keeps well inside its stability bound (2), so
// that the servo follows its ramp within a few steps, as Bullet's one-step
// motor does (at 0.5 the ideal turn of src/export/README.md ends 1.4 mm
// from the exact plant, at 1.0 0.8 mm, at 1.5 0.8 mm).
constexpr double kIdealServoFrequencyTimesStep = 1.0;

// MuJoCo's settings for the wheel-ground contact. Only solref's time
// constant and solimp depart from MuJoCo's defaults: src/export/README.md
// measures each choice (MuJoCo's defaults leave 0.4 mm of penetration, a
// rolling speed 0.3 % too high and 4.8 cm of drift over a 15 m run).
struct MjcfContact {
  int condim = 3;                      // normal and two tangential friction directions; no torsional friction
  const char* cone = "pyramidal";      // friction cone (MuJoCo's default; elliptic measured no better here)
  double impratio = 1.0;               // friction-to-normal impedance ratio (MuJoCo's default)
  double timeconst_in_steps = 2.0;     // solref time constant in physics steps: MuJoCo's stiffest safe value
  double dampratio = 1.0;              // solref damping ratio (critical, MuJoCo's default)
  double solimp_dmin = 0.99;           // solimp: impedance at zero penetration (MuJoCo: 0.9)
  double solimp_dmax = 0.99;           // solimp: impedance at solimp_width_m and beyond (MuJoCo: 0.95)
  double solimp_width_m = 0.001;       // solimp: penetration over which it goes from dmin to dmax
  int noslip_iterations = 0;           // MuJoCo's post-solve that removes friction slip: not needed here
  const char* integrator = "Euler";    // semi-implicit Euler, damping implicit (MuJoCo's default; Bullet's scheme)
  int solver_iterations = 100;         // main constraint solver iterations (MuJoCo's default)
  double solver_tolerance = 1e-8;      // main solver tolerance (MuJoCo's default)
};

// The MJCF text. Throws InputError (naming the scene and key) on robot
// parameters that are not physically meaningful.
std::string export_mjcf(const Scene& scene, const MjcfContact& contact = {});

}  // namespace trike
