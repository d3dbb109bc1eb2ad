#include "bullet_world/bullet_world.hpp"

#include <cmath>
#include <string>

#include <BulletDynamics/MLCPSolvers/btDantzigSolver.h>
#include <BulletDynamics/MLCPSolvers/btLemkeSolver.h>

#include "model/input_error.hpp"

namespace trike {

BulletWorld::BulletWorld(const std::vector<Obstacle>& obstacles, const BulletSettings& settings)
    : settings_(settings) {
  if (!(settings.physics_step_s > 0.0) || !std::isfinite(settings.physics_step_s))
    throw InputError("bullet.physics_step_s: must be a positive number of seconds");
  if (settings.solver_iterations < 1) throw InputError("bullet.solver_iterations: must be at least 1");
  if (!(settings.residual_threshold_m2ps2 >= 0.0))
    throw InputError("bullet.residual_threshold_m2ps2: must be non-negative");
  if (!(settings.friction >= 0.0)) throw InputError("bullet.friction: must be non-negative");

  collision_config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<btCollisionDispatcher>(collision_config_.get());
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  switch (settings.solver) {
    case BulletSolver::Pgs: solver_ = std::make_unique<btMultiBodyConstraintSolver>(); break;
    case BulletSolver::MlcpDantzig:
      mlcp_ = std::make_unique<btDantzigSolver>();
      solver_ = std::make_unique<btMultiBodyMLCPConstraintSolver>(mlcp_.get());
      break;
    case BulletSolver::MlcpLemke:
      mlcp_ = std::make_unique<btLemkeSolver>();
      solver_ = std::make_unique<btMultiBodyMLCPConstraintSolver>(mlcp_.get());
      break;
  }
  world_ = std::make_unique<btMultiBodyDynamicsWorld>(dispatcher_.get(), broadphase_.get(), solver_.get(),
                                                       collision_config_.get());
  world_->setGravity(btVector3(0, 0, -kGravity_mps2));
  world_->getSolverInfo().m_numIterations = settings.solver_iterations;
  world_->getSolverInfo().m_leastSquaresResidualThreshold = settings.residual_threshold_m2ps2;

  // Ground: the plane z = 0. Its friction is 1 so that the combined
  // coefficient (Bullet multiplies the two) is the wheels' settings.friction.
  ground_shape_ = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  ground_ = std::make_unique<btRigidBody>(0.0, nullptr, ground_shape_.get());
  ground_->setFriction(1.0);
  world_->addRigidBody(ground_.get(), collision_group::ground, collision_group::ground_mask);

  for (size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (!(o.radius_m > 0.0))
      throw InputError("obstacles[" + std::to_string(i) + "].radius_m: must be positive");
    const double height_m = o.height_m > 0.0 ? o.height_m : settings.obstacle_height_m;
    if (!(height_m > 0.0))
      throw InputError("obstacles[" + std::to_string(i) + "].height_m: must be positive");
    auto shape = std::make_unique<btCylinderShapeZ>(btVector3(o.radius_m, o.radius_m, 0.5 * height_m));
    // Bullet keeps the cylinder's outer surface at the half extents whatever
    // its collision margin (the margin only rounds the rim).
    auto body = std::make_unique<btRigidBody>(0.0, nullptr, shape.get());
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(btVector3(o.center_m.x(), o.center_m.y(), 0.5 * height_m));
    body->setWorldTransform(pose);
    body->setFriction(1.0);
    body->setUserIndex(static_cast<int>(i));
    world_->addRigidBody(body.get(), collision_group::obstacle, collision_group::obstacle_mask);
    obstacle_shapes_.push_back(std::move(shape));
    obstacles_.push_back(std::move(body));
    obstacle_heights_m_.push_back(height_m);
  }
}

BulletWorld::~BulletWorld() {
  for (auto& body : obstacles_) world_->removeRigidBody(body.get());
  world_->removeRigidBody(ground_.get());
}

int BulletWorld::mlcp_fallbacks() const {
  if (!mlcp_) return 0;
  return static_cast<const btMultiBodyMLCPConstraintSolver&>(*solver_).getNumFallbacks();
}

void BulletWorld::step() {
  // maxSubSteps = 0: one step of exactly physics_step_s, no interpolation.
  world_->stepSimulation(settings_.physics_step_s, 0, settings_.physics_step_s);
}

}  // namespace trike
