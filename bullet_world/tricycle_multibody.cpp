#include "bullet_world/tricycle_multibody.hpp"

#include <cmath>

namespace trike {
namespace {

Eigen::Vector3d to_eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btVector3 to_bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

int wheel_link(int wheel) { return tricycle_link::front_wheel + wheel; }

}  // namespace

TricycleMultiBody::TricycleMultiBody(BulletWorld& world, const TricycleParams& params, const Vec2& start_position_m,
                                     double start_heading_rad)
    : world_(world), params_(params) {
  const BulletSettings& settings = world.settings();
  const double h_cm = settings.cm_height_m;
  const double r1 = params.front_wheel_radius_m, r2 = params.rear_wheel_radius_m;
  const double c = params.rear_axle_to_cm_m, half_l = params.half_track_m();

  body_ = std::make_unique<btMultiBody>(4, params.frame_mass_kg, to_bt(frame_inertia_kgm2()), /*fixedBase=*/false,
                                        /*canSleep=*/false);
  const btQuaternion no_rotation = btQuaternion::getIdentity();
  const btVector3 axis_z(0, 0, 1), axis_y(0, 1, 0), at_pivot(0, 0, 0);
  // Steering fork: its pivot is the front wheel centre, so steering neither
  // lifts nor shifts the wheel (no trail, as in the planar model).
  body_->setupRevolute(tricycle_link::fork, kForkMass_kg,
                       btVector3(kForkInertia_kgm2, kForkInertia_kgm2, kForkInertia_kgm2), -1, no_rotation, axis_z,
                       btVector3(params.cm_to_front_m(), 0, r1 - h_cm), at_pivot, true);
  const double J_w1 = params.J_w1();
  body_->setupRevolute(tricycle_link::front_wheel, params.front_wheel_mass_kg, btVector3(J_w1, params.I_w1(), J_w1),
                       tricycle_link::fork, no_rotation, axis_y, at_pivot, at_pivot, true);
  const double I_w2 = params.I_w2();
  const btVector3 rear_inertia(0.5 * I_w2, I_w2, 0.5 * I_w2);
  body_->setupRevolute(tricycle_link::rear_wheel_2, params.rear_wheel_mass_kg, rear_inertia, -1, no_rotation, axis_y,
                       btVector3(-c, +half_l, r2 - h_cm), at_pivot, true);
  body_->setupRevolute(tricycle_link::rear_wheel_3, params.rear_wheel_mass_kg, rear_inertia, -1, no_rotation, axis_y,
                       btVector3(-c, -half_l, r2 - h_cm), at_pivot, true);
  body_->finalizeMultiDof();

  // A fair comparison with the analytic model: no damping, no speed clamp.
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setMaxCoordinateVelocity(kMaxJointSpeed_radps);
  body_->setHasSelfCollision(false);
  body_->setUseGyroTerm(true);

  body_->setBasePos(btVector3(start_position_m.x(), start_position_m.y(), h_cm));
  // Bullet stores the world-to-base rotation: the inverse of the heading.
  body_->setWorldToBaseRot(btQuaternion(axis_z, -start_heading_rad));
  body_->setBaseVel(btVector3(0, 0, 0));
  body_->setBaseOmega(btVector3(0, 0, 0));

  // Frame collider: the inertia box spanning rear axle to front wheel,
  // colliding with obstacles only (it hangs above the ground).
  {
    auto box = std::make_unique<btBoxShape>(btVector3(0.5 * params.wheelbase_m, half_l, 0.5 * kFrameBoxHeight_m));
    auto compound = std::make_unique<btCompoundShape>();
    btTransform offset;
    offset.setIdentity();
    offset.setOrigin(btVector3(0.5 * params.wheelbase_m - c, 0, 0));
    compound->addChildShape(offset, box.get());
    base_collider_ = std::make_unique<btMultiBodyLinkCollider>(body_.get(), -1);
    base_collider_->setCollisionShape(compound.get());
    shapes_.push_back(std::move(box));
    shapes_.push_back(std::move(compound));
    body_->setBaseCollider(base_collider_.get());
    world.dynamics().addCollisionObject(base_collider_.get(), collision_group::robot_frame,
                                        collision_group::robot_frame_mask);
  }
  for (int wheel = 0; wheel < 3; ++wheel) {
    const double r = wheel_radius_m(wheel);
    std::unique_ptr<btCollisionShape> shape;
    if (settings.wheel_shape == WheelShape::Sphere)
      shape = std::make_unique<btSphereShape>(r);
    else
      shape = std::make_unique<btCylinderShape>(btVector3(r, 0.5 * kWheelWidth_m, r));  // axis along the axle (y)
    const int link = wheel_link(wheel);
    auto col = std::make_unique<btMultiBodyLinkCollider>(body_.get(), link);
    col->setCollisionShape(shape.get());
    col->setFriction(settings.friction);
    col->setRollingFriction(0.0);
    col->setSpinningFriction(0.0);
    body_->getLink(link).m_collider = col.get();
    world.dynamics().addCollisionObject(col.get(), collision_group::robot_wheel, collision_group::robot_wheel_mask);
    shapes_.push_back(std::move(shape));
    link_colliders_[static_cast<size_t>(link)] = std::move(col);
  }
  world.dynamics().addMultiBody(body_.get());

  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  body_->forwardKinematics(scratch_q, scratch_m);
  body_->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  // The colliders entered the broadphase before their poses were set: refresh
  // their bounding boxes so that rays cast before the first step see them.
  world.dynamics().updateAabbs();
}

TricycleMultiBody::~TricycleMultiBody() {
  world_.dynamics().removeMultiBody(body_.get());
  for (auto& col : link_colliders_)
    if (col) world_.dynamics().removeCollisionObject(col.get());
  world_.dynamics().removeCollisionObject(base_collider_.get());
}

double TricycleMultiBody::total_mass_kg() const {
  double m = body_->getBaseMass();
  for (int i = 0; i < body_->getNumLinks(); ++i) m += body_->getLinkMass(i);
  return m;
}

Eigen::Vector3d TricycleMultiBody::frame_inertia_kgm2() const {
  const double m = params_.frame_mass_kg, b = params_.wheelbase_m, l = params_.track_width_m;
  const double h = kFrameBoxHeight_m;
  return {m * (l * l + h * h) / 12.0, m * (b * b + h * h) / 12.0, params_.I_cm()};
}

Eigen::Vector3d TricycleMultiBody::cm_position_m() const { return to_eigen(body_->getBasePos()); }
Eigen::Vector3d TricycleMultiBody::cm_velocity_mps() const { return to_eigen(body_->getBaseVel()); }
Eigen::Vector3d TricycleMultiBody::angular_velocity_radps() const { return to_eigen(body_->getBaseOmega()); }

Eigen::Matrix3d TricycleMultiBody::frame_rotation() const {
  const btMatrix3x3 R(body_->getWorldToBaseRot().inverse());
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out(i, j) = R[i][j];
  return out;
}

const btMultiBodyLinkCollider* TricycleMultiBody::collider(int link) const {
  return link_colliders_[static_cast<size_t>(link)].get();
}

Eigen::Vector3d TricycleMultiBody::wheel_centre_m(int wheel) const {
  return to_eigen(link_colliders_[static_cast<size_t>(wheel_link(wheel))]->getWorldTransform().getOrigin());
}

Eigen::Vector3d TricycleMultiBody::wheel_axle_world(int wheel) const {
  const btMatrix3x3& basis = link_colliders_[static_cast<size_t>(wheel_link(wheel))]->getWorldTransform().getBasis();
  return to_eigen(basis.getColumn(1));
}

Eigen::Vector3d TricycleMultiBody::wheel_centre_velocity_mps(int wheel) const {
  // Every wheel centre lies on its own joint axes (and the front one on the
  // steering axis too), so it moves with the frame as a rigid point.
  return cm_velocity_mps() + angular_velocity_radps().cross(wheel_centre_m(wheel) - cm_position_m());
}

Eigen::Vector3d TricycleMultiBody::wheel_angular_velocity_radps(int wheel) const {
  Eigen::Vector3d omega = angular_velocity_radps() + joint_rate_radps(wheel_link(wheel)) * wheel_axle_world(wheel);
  if (wheel == 0) omega += joint_rate_radps(tricycle_link::fork) * (frame_rotation() * Eigen::Vector3d::UnitZ());
  return omega;
}

Vec2 TricycleMultiBody::contact_slip_mps(int wheel) const {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d lever = -wheel_radius_m(wheel) * up;  // centre to the ground contact
  const Eigen::Vector3d v_contact =
      wheel_centre_velocity_mps(wheel) + wheel_angular_velocity_radps(wheel).cross(lever);
  const Eigen::Vector3d rolling_dir = wheel_axle_world(wheel).cross(up).normalized();
  const Eigen::Vector3d lateral_dir = up.cross(rolling_dir);
  return {v_contact.dot(rolling_dir), v_contact.dot(lateral_dir)};
}

std::array<WheelContact, 3> TricycleMultiBody::ground_contacts() const {
  std::array<WheelContact, 3> out{};
  const double h = world_.settings().physics_step_s;
  btDispatcher* dispatcher = world_.dynamics().getDispatcher();
  const int n = dispatcher->getNumManifolds();
  for (int k = 0; k < n; ++k) {
    const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(k);
    const btCollisionObject* a = manifold->getBody0();
    const btCollisionObject* b = manifold->getBody1();
    for (int wheel = 0; wheel < 3; ++wheel) {
      const btCollisionObject* col = link_colliders_[static_cast<size_t>(wheel_link(wheel))].get();
      double sign = 0.0;  // the normal points from body 1 toward body 0
      if (a == col && b == world_.ground()) sign = +1.0;
      if (b == col && a == world_.ground()) sign = -1.0;
      if (sign == 0.0) continue;
      for (int j = 0; j < manifold->getNumContacts(); ++j) {
        const btManifoldPoint& pt = manifold->getContactPoint(j);
        const btVector3 impulse = pt.m_appliedImpulse * pt.m_normalWorldOnB +
                                  pt.m_appliedImpulseLateral1 * pt.m_lateralFrictionDir1 +
                                  pt.m_appliedImpulseLateral2 * pt.m_lateralFrictionDir2;
        out[static_cast<size_t>(wheel)].force_N += sign * to_eigen(impulse) / h;
        if (pt.m_appliedImpulse > 0.0) out[static_cast<size_t>(wheel)].touching = true;
      }
    }
  }
  return out;
}

}  // namespace trike
