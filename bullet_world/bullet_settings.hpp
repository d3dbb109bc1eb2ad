#pragma once
// Settings of the Bullet plant (bullet_plant.hpp) and its world
// (bullet_world.hpp): the scene's [bullet] table. Header-only, without
// Bullet's headers, so that the scene can hold them in any build.

namespace trike {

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

}  // namespace trike
