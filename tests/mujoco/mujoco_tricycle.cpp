#include "mujoco_tricycle.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "model/angle.hpp"

namespace trike {
namespace {

int id_of(const mjModel* m, mjtObj type, const char* name) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) throw std::runtime_error(std::string("MJCF: no element named ") + name);
  return id;
}

const char* const kWheelBodies[3] = {"front_wheel", "rear_wheel_2", "rear_wheel_3"};
const char* const kWheelColliders[3] = {"front_wheel_collider", "rear_wheel_2_collider", "rear_wheel_3_collider"};
const char* const kAxles[3] = {"front_axle", "rear_axle_2", "rear_axle_3"};

Eigen::Vector3d column(const mjtNum* xmat, int j) { return {xmat[j], xmat[3 + j], xmat[6 + j]}; }

// Body-to-world rotation of a free joint's quaternion (w, x, y, z) in qpos.
Eigen::Matrix3d rotation(const mjtNum* q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix(); }

double heading_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

MujocoTricycle::MujocoTricycle(const std::string& mjcf_text, SteeringMode steering) : steering_(steering) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "trike.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_text.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot make the virtual file");
  const int index = mj_findFileVFS(vfs.get(), name);
  std::copy(mjcf_text.begin(), mjcf_text.end(), static_cast<char*>(vfs->filedata[index]));
  char error[1000] = "";
  model_ = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!model_) throw std::runtime_error(std::string("MuJoCo: cannot load the MJCF: ") + error);
  data_ = mj_makeData(model_);

  frame_body_ = id_of(model_, mjOBJ_BODY, "frame");
  const int free_joint = id_of(model_, mjOBJ_JOINT, "frame_free");
  free_qpos_ = model_->jnt_qposadr[free_joint];
  free_qvel_ = model_->jnt_dofadr[free_joint];
  const int steer_joint = id_of(model_, mjOBJ_JOINT, "steering");
  steer_qpos_ = model_->jnt_qposadr[steer_joint];
  steer_qvel_ = model_->jnt_dofadr[steer_joint];
  for (int w = 0; w < 3; ++w) {
    wheel_body_[w] = id_of(model_, mjOBJ_BODY, kWheelBodies[w]);
    wheel_geom_[w] = id_of(model_, mjOBJ_GEOM, kWheelColliders[w]);
    wheel_qvel_[w] = model_->jnt_dofadr[id_of(model_, mjOBJ_JOINT, kAxles[w])];
  }
  drive_actuator_ = id_of(model_, mjOBJ_ACTUATOR, "drive");
  servo_actuator_ = id_of(model_, mjOBJ_ACTUATOR, "steering_servo");

  mj_forward(model_, data_);
  heading_unwrapped_rad_ = heading_of(rotation(data_->qpos + free_qpos_ + 3));
}

MujocoTricycle::~MujocoTricycle() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

double MujocoTricycle::total_mass_kg() const {
  double m = 0.0;
  for (int b = 1; b < model_->nbody; ++b) m += model_->body_mass[b];
  return m;
}

double MujocoTricycle::wheel_radius_m(int wheel) const { return model_->geom_size[3 * wheel_geom_[wheel]]; }

void MujocoTricycle::step(double drive_torque_Nm, double steer_target_rad) {
  data_->ctrl[drive_actuator_] = drive_torque_Nm;
  data_->ctrl[servo_actuator_] = steer_target_rad;
  mj_step(model_, data_);
  // After mj_step, qpos and qvel are the new state; xpos, xmat, cvel still
  // belong to the state before the step. Read the frame from qpos.
  heading_unwrapped_rad_ += wrap_to_pi(heading_of(rotation(data_->qpos + free_qpos_ + 3)) - heading_unwrapped_rad_);
}

void MujocoTricycle::advance(const Actuation& actuation, double dt_s) {
  const int steps = std::max(1, static_cast<int>(std::lround(dt_s / physics_step_s())));
  const double from = previous_steer_cmd_rad_;
  const double to = from + wrap_to_pi(actuation.steer_cmd_rad - from);
  for (int k = 0; k < steps; ++k) {
    double target = to;
    if (steering_ == SteeringMode::Ideal) {
      target = from + (to - from) * (k + 1) / steps;
    } else {
      const double delta = data_->qpos[steer_qpos_];
      target = delta + wrap_to_pi(actuation.steer_cmd_rad - delta);
    }
    step(actuation.drive_torque_Nm, target);
  }
  previous_steer_cmd_rad_ = to;
}

PlanarState MujocoTricycle::state() const {
  PlanarState s;
  s.position_m = {data_->qpos[free_qpos_], data_->qpos[free_qpos_ + 1]};
  // A free joint's linear velocity is in the world frame, its angular
  // velocity in the body's own frame.
  s.velocity_mps = {data_->qvel[free_qvel_], data_->qvel[free_qvel_ + 1]};
  const Eigen::Matrix3d R = rotation(data_->qpos + free_qpos_ + 3);
  const Eigen::Vector3d omega_body(data_->qvel[free_qvel_ + 3], data_->qvel[free_qvel_ + 4],
                                   data_->qvel[free_qvel_ + 5]);
  s.yaw_rate_radps = (R * omega_body).z();
  s.heading_rad = heading_unwrapped_rad_;
  s.steer_rad = wrap_to_pi(data_->qpos[steer_qpos_]);
  s.steer_rate_radps = data_->qvel[steer_qvel_];
  for (int w = 0; w < 3; ++w) s.wheel_rate_radps[static_cast<size_t>(w)] = data_->qvel[wheel_qvel_[w]];
  return s;
}

double MujocoTricycle::frame_height_m() const { return data_->qpos[free_qpos_ + 2]; }

Vec2 MujocoTricycle::contact_slip_mps(int wheel) const {
  // Positions and velocities of the bodies for the current qpos, qvel (see step()).
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);
  mj_comVel(model_, data_);
  mjtNum v6[6];  // rotational then linear, world orientation, at the wheel centre (its CM)
  mj_objectVelocity(model_, data_, mjOBJ_BODY, wheel_body_[wheel], v6, 0);
  const Eigen::Vector3d omega(v6[0], v6[1], v6[2]), v_centre(v6[3], v6[4], v6[5]);
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d v_contact = v_centre + omega.cross(-wheel_radius_m(wheel) * up);
  const Eigen::Vector3d axle = column(data_->xmat + 9 * wheel_body_[wheel], 1);
  const Eigen::Vector3d rolling_dir = axle.cross(up).normalized();
  const Eigen::Vector3d lateral_dir = up.cross(rolling_dir);
  return {v_contact.dot(rolling_dir), v_contact.dot(lateral_dir)};
}

}  // namespace trike
