// Block B (the thesis's inverse dynamics) against the engine: over a slow
// turn, Block B's drive torque applied to the Bullet tricycle realizes the
// commanded CM acceleration, and Block B's friction forces G match the
// contact forces Bullet reads out of its manifolds.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "model/thesis_dynamics.hpp"
#include "controller_drive.hpp"

namespace trike {
namespace {

// A slow turn at constant delta = 0.1 rad (ideal servo), speeding up at
// v_x-dot = 0.1 m/s^2 from rest for 8 s. The command is one the no-slip
// constraints allow: with v_y = c theta-dot and theta-dot = v_x tan(delta)/b
// (eqs. 3.30, 3.31), the CM's inertial acceleration in body axes is
//   a_x = v_x-dot - theta-dot v_y,   a_y = (c tan(delta)/b) v_x-dot + theta-dot v_x.
// (A command that breaks the constraints, e.g. a lateral acceleration from
// rest at delta = 0, cannot be realized by any plant with rolling wheels;
// that is compared run by run in `trike compare`, not here.)
TEST(BulletBlockB, DriveTorqueRealizesTheCommandedAccelerationOverASlowTurn) {
  Scene scene;
  scene.start_position_m = Vec2(0.0, 0.0);
  scene.steering.mode = SteeringMode::Ideal;
  BulletPlant plant(bullet_plant_setup(scene));
  const TricycleParams& p = scene.robot;
  const double delta = 0.1, v_x_dot = 0.1, dt = 0.01;
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m;

  ControlOutput steer_only;
  steer_only.actuation.steer_cmd_rad = delta;
  for (int k = 0; k < 20; ++k) advance_with(plant, steer_only, dt);  // turn the wheel at rest

  double max_accel_error = 0.0, sum_sq_error = 0.0, sum_sq_cmd = 0.0;
  double max_G_error_front = 0.0, max_Gx_error_rear = 0.0, max_Gy_sum_error_rear = 0.0, max_G = 0.0;
  const int periods = 800;
  for (int k = 0; k < periods; ++k) {
    const PlanarState s = plant.state();
    const Vec2 v = s.body_velocity_mps();
    const double w = s.yaw_rate_radps;
    const Vec2 a_body(v_x_dot - w * v.y(), c * std::tan(delta) / b * v_x_dot + w * v.x());
    ControlOutput out;
    out.actuation.steer_cmd_rad = delta;
    out.block_b = thesis_inverse_dynamics(p, {a_body, s.wheel_rate_radps[1], w, s.steer_rad});
    ASSERT_TRUE(out.block_b.solved);
    out.actuation.drive_torque_Nm = out.block_b.drive_torque_Nm;
    const Vec2 a_cmd_world = body_to_world(s.heading_rad) * a_body;
    const StepReport r = advance_with(plant, out, dt);

    const Vec2 a_real = r.contact->accel_realized_world_mps2;
    const double e = (a_real - a_cmd_world).norm();
    max_accel_error = std::max(max_accel_error, e);
    sum_sq_error += e * e;
    sum_sq_cmd += a_cmd_world.squaredNorm();

    const WheelForces& bb = out.block_b.forces;
    const WheelForces& engine = *r.forces;
    max_G = std::max(max_G, bb.friction_N[0].norm());
    max_G_error_front = std::max(max_G_error_front, (engine.friction_N[0] - bb.friction_N[0]).norm());
    for (size_t i : {size_t{1}, size_t{2}})
      max_Gx_error_rear = std::max(max_Gx_error_rear, std::abs(engine.friction_N[i].x() - bb.friction_N[i].x()));
    // Eq. 3.55 takes F_y2 = F_y3: the planar model cannot split the rear
    // axle's side force between two wheels on one rigid axle (statically
    // indeterminate); the engine's contact solver splits it its own way. Only
    // their sum is comparable.
    max_Gy_sum_error_rear =
        std::max(max_Gy_sum_error_rear, std::abs((engine.friction_N[1].y() + engine.friction_N[2].y()) -
                                                 (bb.friction_N[1].y() + bb.friction_N[2].y())));
  }
  const PlanarState end = plant.state();
  ASSERT_GT(end.body_velocity_mps().x(), 0.75);  // the turn really happened: 0.8 m/s, yaw rate 0.2 rad/s
  ASSERT_GT(end.yaw_rate_radps, 0.18);
  ASSERT_GT(max_G, 2.0);

  // The command is computed at the start of each 10 ms period and held; the
  // realized acceleration is the period's average. The world-frame command
  // turns with the heading (|a| ~ 0.2 m/s^2 at theta-dot ~ 0.2 rad/s) and
  // grows with v, so over half a period it moves by about
  // 0.05 m/s^3 * 5 ms = 2.5e-4 m/s^2. Bound: 1e-3 m/s^2 per period (4x that),
  // and 1% of the command in RMS.
  EXPECT_LT(max_accel_error, 1e-3);
  EXPECT_LT(std::sqrt(sum_sq_error / sum_sq_cmd), 0.01);
  // Forces: the same hold error is 0.15% of the 2.3 N drive force (3e-3 N);
  // Bullet's 3-D bodies add what the planar model leaves out (wheel yaw and
  // gyroscopic inertia, frame roll), below 1e-3 N here. Bound: 0.02 N,
  // under 1% of the front wheel's force.
  EXPECT_LT(max_G_error_front, 0.02);
  EXPECT_LT(max_Gx_error_rear, 0.02);
  EXPECT_LT(max_Gy_sum_error_rear, 0.02);
  RecordProperty("max_accel_error_mps2", std::to_string(max_accel_error));
  RecordProperty("max_G_error_front_N", std::to_string(max_G_error_front));
}

}  // namespace
}  // namespace trike
