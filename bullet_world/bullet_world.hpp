#pragma once
// The Bullet world of a scene: a btMultiBodyDynamicsWorld in double precision
// (bullet-float64 defines BT_USE_DOUBLE_PRECISION), gravity along -z, a static
// ground plane z = 0 and each scene obstacle as a static vertical cylinder
// standing on the ground. The tricycle (tricycle_multibody.hpp) is added to it.
//
// Collision filter groups keep the three kinds of contact apart: wheels touch
// the ground and obstacles, the frame touches obstacles only, and range rays
// see obstacles only (never the robot's own links, never the ground).

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyMLCPConstraintSolver.h>
#include <BulletDynamics/MLCPSolvers/btMLCPSolverInterface.h>

#include <memory>
#include <vector>

#include "bullet_world/bullet_settings.hpp"
#include "model/obstacle.hpp"

namespace trike {

// Collision filter bits (Bullet's own default bits 1..32 are left unused).
namespace collision_group {
constexpr int ground = 1 << 6;
constexpr int obstacle = 1 << 7;
constexpr int robot_wheel = 1 << 8;
constexpr int robot_frame = 1 << 9;
constexpr int range_ray = 1 << 10;

constexpr int ground_mask = robot_wheel;
constexpr int obstacle_mask = robot_wheel | robot_frame | range_ray;
constexpr int robot_wheel_mask = ground | obstacle;
constexpr int robot_frame_mask = obstacle;
constexpr int range_ray_mask = obstacle;
}  // namespace collision_group

constexpr double kGravity_mps2 = 9.81;  // standard gravity, along -z

class BulletWorld {
 public:
  // Ground plus the obstacles; an obstacle's height_m <= 0 takes
  // settings.obstacle_height_m. Throws InputError on a non-positive radius.
  BulletWorld(const std::vector<Obstacle>& obstacles, const BulletSettings& settings);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  btMultiBodyDynamicsWorld& dynamics() { return *world_; }
  const btMultiBodyDynamicsWorld& dynamics() const { return *world_; }
  const BulletSettings& settings() const { return settings_; }

  const btCollisionObject* ground() const { return ground_.get(); }
  // Scene obstacle i's collision object; its user index is i.
  const btCollisionObject* obstacle(int i) const { return obstacles_[static_cast<size_t>(i)].get(); }
  int obstacle_count() const { return static_cast<int>(obstacles_.size()); }
  // Height actually used for obstacle i, m.
  double obstacle_height_m(int i) const { return obstacle_heights_m_[static_cast<size_t>(i)]; }

  // Steps on which the MLCP solver (settings().solver mlcp_*) failed and
  // Bullet solved the step by PGS instead; 0 for PGS.
  int mlcp_fallbacks() const;

  // One physics step of settings().physics_step_s (exactly one substep, so
  // that joint torques added before it act for the whole step).
  void step();

 private:
  BulletSettings settings_;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<btDbvtBroadphase> broadphase_;
  std::unique_ptr<btMLCPSolverInterface> mlcp_;  // the MLCP solver's pivoting method (null for PGS)
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  std::unique_ptr<btMultiBodyDynamicsWorld> world_;
  std::unique_ptr<btStaticPlaneShape> ground_shape_;
  std::unique_ptr<btRigidBody> ground_;
  std::vector<std::unique_ptr<btCylinderShapeZ>> obstacle_shapes_;
  std::vector<std::unique_ptr<btRigidBody>> obstacles_;
  std::vector<double> obstacle_heights_m_;
};

}  // namespace trike
