#pragma once
// Driving the exported MJCF (src/export/mjcf_export.hpp) in MuJoCo the way
// trike drives its Bullet plant (bullet_world/bullet_plant.hpp): per physics
// step the drive torque is held and the steering servo's set point is ramped
// from the previous command to the new one the short way round (ideal servo)
// or is the command taken within pi of delta (realistic servo, whose law is
// the MJCF's position actuator and joint damping). Test and benchmark
// support: MuJoCo is a test-only dependency.

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <string>

#include "model/planar_state.hpp"
#include "model/steering_servo.hpp"

namespace trike {

class MujocoTricycle {
 public:
  // Compiles the MJCF text (through MuJoCo's virtual file system, so nothing
  // is read from disk). Throws std::runtime_error with MuJoCo's message.
  MujocoTricycle(const std::string& mjcf_text, SteeringMode steering);
  ~MujocoTricycle();
  MujocoTricycle(const MujocoTricycle&) = delete;
  MujocoTricycle& operator=(const MujocoTricycle&) = delete;

  // One control period of dt_s (a whole number of physics steps).
  void advance(const Actuation& actuation, double dt_s);
  // One mj_step with the drive torque and the servo's set point given.
  void step(double drive_torque_Nm, double steer_target_rad);

  // The planar state, as trike's plants report it (heading unwrapped).
  PlanarState state() const;
  // Slip velocity of wheel w's material point at its ground contact
  // (directly below the centre): x along the rolling direction, y along
  // the horizontal axle, m/s; as TricycleMultiBody::contact_slip_mps.
  Vec2 contact_slip_mps(int wheel) const;
  double frame_height_m() const;
  int contact_count() const { return data_->ncon; }
  double physics_step_s() const { return model_->opt.timestep; }
  double total_mass_kg() const;

  const mjModel& model() const { return *model_; }
  mjData& data() { return *data_; }

 private:
  double wheel_radius_m(int wheel) const;

  SteeringMode steering_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  int frame_body_ = -1, wheel_body_[3] = {-1, -1, -1}, wheel_geom_[3] = {-1, -1, -1};
  int free_qpos_ = -1, free_qvel_ = -1, steer_qpos_ = -1, steer_qvel_ = -1, wheel_qvel_[3] = {-1, -1, -1};
  int drive_actuator_ = -1, servo_actuator_ = -1;
  double previous_steer_cmd_rad_ = 0.0;
  double heading_unwrapped_rad_ = 0.0;
};

}  // namespace trike
