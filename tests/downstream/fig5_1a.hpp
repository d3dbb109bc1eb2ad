#pragma once
// Thesis Fig. 5.1a as the consumer sets it up by hand: scenes/fig5_1a.toml's
// values, everything it does not set left at trike's default.
// fig5_1a_scene_check.cpp loads that file and checks these against it.
#include <trike/controller/thesis_controller.hpp>
#include <trike/model/steering_servo.hpp>
#include <trike/model/tricycle_params.hpp>

namespace fig5_1a {

inline const trike::Vec2 kStart_m(1.0, 1.0);  // I
inline constexpr double kStartHeading_rad = 0.0;
inline const trike::Vec2 kGoal_m(10.0, 10.0);  // D
inline constexpr double kGoalTolerance_m = 0.1;
inline constexpr double kControlPeriod_s = 0.01;  // dt_c
inline constexpr double kDuration_s = 200.0;

inline trike::TricycleParams robot() { return {}; }  // Appendix D's tricycle

inline trike::SteeringServoParams steering() {
  trike::SteeringServoParams s;
  s.mode = trike::SteeringMode::Ideal;  // delta = delta_r
  s.stiffness_Nm_per_rad = 0.5;         // k_s
  return s;
}

inline trike::ControllerParams controller() {
  trike::ControllerParams p;
  p.attraction.stiffness_N_per_m = 1.5;                // K
  p.attraction.damping_Ns_per_m = 10.954451150103322;  // B = 2 sqrt(K m), m = 20 kg
  p.goal_m = kGoal_m;
  p.control_period_s = kControlPeriod_s;
  return p;
}

}  // namespace fig5_1a
