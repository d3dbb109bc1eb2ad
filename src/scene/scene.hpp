#pragma once
// A scene: everything one run needs, loaded from a TOML file (scenes/*.toml).
// Keys are documented in scenes/README.md; unknown keys are an error.

#include <optional>
#include <string>
#include <vector>

#include "controller/control_law.hpp"
#include "controller/impedance.hpp"
#include "controller/repulsion.hpp"
#include "controller/steering_servo.hpp"
#include "model/actuator_limits.hpp"
#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

struct Obstacle {
  Vec2 center_m = Vec2::Zero();  // world frame
  double radius_m = 1.0;
  double height_m = 0.5;         // used by Bullet and the renderer
};

// Options of the thesis loop plant (src/model/thesis_plant.hpp).
enum class ThesisPositionIntegration {
  World,        // integrate the world-frame velocity (consistent with the text; default)
  LiteralBody,  // TRAJ.C as printed: accumulate body-frame x, y, rotate by the current heading
};
struct ThesisLoopOptions {
  ThesisPositionIntegration position = ThesisPositionIntegration::World;
};

struct ExactPlantOptions {
  double substep_s = 0.001;  // RK4 step inside each control period
};

enum class WheelShape { Sphere, Cylinder };
// Bullet's contact and joint-motor solver: projected Gauss-Seidel
// (btMultiBodyConstraintSolver), or one direct MLCP solve per step
// (btMultiBodyMLCPConstraintSolver) by Dantzig's or Lemke's pivoting method.
enum class BulletSolver { Pgs, MlcpDantzig, MlcpLemke };
// The scene-file spelling of a solver ([bullet] solver).
inline const char* bullet_solver_name(BulletSolver s) {
  return s == BulletSolver::Pgs ? "pgs" : s == BulletSolver::MlcpDantzig ? "mlcp_dantzig" : "mlcp_lemke";
}
struct BulletSettings {
  double physics_step_s = 0.001;
  BulletSolver solver = BulletSolver::Pgs;
  int solver_iterations = 50;  // PGS sweeps per step (MLCP: only if it falls back to PGS)
  // PGS stops after a sweep whose largest squared constraint-velocity
  // correction is at most this, (m/s)^2 (rad/s for the steering motor's row):
  // Bullet's m_leastSquaresResidualThreshold. 0: every sweep runs.
  double residual_threshold_m2ps2 = 0.0;
  double friction = 1.0;           // Coulomb coefficient, wheels on ground
  WheelShape wheel_shape = WheelShape::Sphere;
  double cm_height_m = 0.15;       // frame CM above the ground
  double obstacle_height_m = 0.5;  // default for obstacles without height_m
};

enum class SensorKind { Exact, Raycast };
struct SensorSettings {
  SensorKind kind = SensorKind::Exact;
  int rays = 24;
  double range_m = 6.0;
  double noise_std_m = 0.0;  // Gaussian range noise (raycast)
  unsigned seed = 1;
};

// Expected outcome of a run ([expect]); checked by tests and by batch runs.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool contains(double v) const { return v >= lo && v <= hi; }
};
struct Expectations {
  std::optional<std::string> plant;  // the plant they are for ("thesis", ...); unset: every plant
  std::optional<std::string> outcome;
  std::optional<Range> reach_time_s;
  std::optional<Range> min_clearance_m;
};

struct Scene {
  std::string name;
  std::string description;
  std::string source_path;  // file it was loaded from ("" when built in code)

  double duration_s = 120.0;
  double control_period_s = 0.01;

  Vec2 start_position_m = Vec2(1.0, 1.0);
  double start_heading_deg = 0.0;
  Vec2 goal_position_m = Vec2(10.0, 10.0);
  double goal_tolerance_m = 0.1;

  ImpedanceGains attraction;
  SteeringServoParams steering;
  ControlLawParams law;  // controller.law and its settings
  RepulsionParams repulsion;
  std::vector<Obstacle> obstacles;
  TricycleParams robot;
  ActuatorLimits actuator_limits;  // robot.max_drive_torque_Nm, max_steer_torque_Nm, max_steer_rate_radps

  ThesisLoopOptions thesis;
  ExactPlantOptions exact;
  BulletSettings bullet;
  SensorSettings sensor;

  Expectations expect;
};

}  // namespace trike
