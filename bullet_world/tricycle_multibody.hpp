#pragma once
// The tricycle as a floating-base btMultiBody, built from the same
// TricycleParams as the analytic plants so that a difference between plants
// is physics, not bookkeeping.
//
//   base   frame: mass m, yaw inertia I_cm about its CM (Izz); roll and pitch
//          inertias from a solid box b long, l wide, kFrameBoxHeight_m high
//          (Ixx = m (l^2 + h^2)/12, Iyy = m (b^2 + h^2)/12); CM at
//          BulletSettings::cm_height_m above the ground.
//   link 0 steering fork: revolute about the body z axis through the front
//          wheel centre (x = b - c, y = 0, z = r_w1); a token mass
//          kForkMass_kg so that Featherstone's link inertia is non-singular.
//   link 1 front wheel (wheel 1): revolute about its axle (the fork's y
//          axis); mass m_w1, spin inertia I_w1, and J_w1 about the two
//          diametral axes (axisymmetric, so that J_w1 is its inertia about
//          the steering axis whatever its spin angle).
//   link 2 rear wheel 2 at (-c, +l/2, r_w2), link 3 rear wheel 3 at
//          (-c, -l/2, r_w2): revolute about the body y axis; mass m_w2, spin
//          inertia I_w2, diametral inertia I_w2/2 (thin disc).
//
// Positive joint rates roll the wheels forward (axles along +y). Damping is
// zero, the joint-speed clamp is raised far above any rate a run reaches,
// and no motor acts on a wheel. Wheel colliders are spheres of the wheel
// radius (default) or cylinders kWheelWidth_m wide.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <Eigen/Geometry>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <array>
#include <memory>
#include <vector>

#include "bullet_world/bullet_world.hpp"
#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"

namespace trike {

constexpr double kFrameBoxHeight_m = 0.1;    // frame box for roll/pitch inertia and its collider
constexpr double kForkMass_kg = 1e-4;        // token fork mass (5e-6 of the vehicle's)
constexpr double kForkInertia_kgm2 = 1e-9;   // token fork inertia (1e-6 of J_w1)
constexpr double kWheelWidth_m = 0.03;       // cylinder wheel colliders only
constexpr double kMaxJointSpeed_radps = 1e4; // Bullet's default clamp is 100 rad/s

// Link indices of the multibody.
namespace tricycle_link {
constexpr int fork = 0;
constexpr int front_wheel = 1;
constexpr int rear_wheel_2 = 2;  // left, y = +l/2
constexpr int rear_wheel_3 = 3;  // right, y = -l/2
}  // namespace tricycle_link

// One wheel's contact with the ground, world frame.
struct WheelContact {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();  // total ground force on the wheel (normal + friction)
  bool touching = false;                              // a manifold point carried load
};

class TricycleMultiBody {
 public:
  // Builds the multibody and adds it with its colliders to `world`, standing
  // on the ground with its CM at start_position_m, heading start_heading_rad,
  // at rest. `world` must outlive this object.
  TricycleMultiBody(BulletWorld& world, const TricycleParams& params, const Vec2& start_position_m,
                    double start_heading_rad);
  ~TricycleMultiBody();
  TricycleMultiBody(const TricycleMultiBody&) = delete;
  TricycleMultiBody& operator=(const TricycleMultiBody&) = delete;

  btMultiBody& body() { return *body_; }
  const btMultiBody& body() const { return *body_; }
  const TricycleParams& params() const { return params_; }

  // Total mass in the engine (frame, three wheels and the token fork), kg.
  double total_mass_kg() const;
  // Frame inertia about its CM in the body frame (diagonal), kg m^2.
  Eigen::Vector3d frame_inertia_kgm2() const;

  // Kinematic readout.
  Eigen::Vector3d cm_position_m() const;      // frame CM, world
  Eigen::Vector3d cm_velocity_mps() const;    // frame CM, world
  Eigen::Vector3d angular_velocity_radps() const;  // frame, world
  Eigen::Matrix3d frame_rotation() const;     // body -> world
  double joint_angle_rad(int link) const { return body_->getJointPos(link); }
  double joint_rate_radps(int link) const { return body_->getJointVel(link); }
  // Wheel i (0 front, 1 rear 2, 2 rear 3): centre position and velocity,
  // angular velocity and axle direction, world frame.
  Eigen::Vector3d wheel_centre_m(int wheel) const;
  Eigen::Vector3d wheel_centre_velocity_mps(int wheel) const;
  Eigen::Vector3d wheel_angular_velocity_radps(int wheel) const;
  Eigen::Vector3d wheel_axle_world(int wheel) const;
  double wheel_radius_m(int wheel) const { return wheel == 0 ? params_.front_wheel_radius_m : params_.rear_wheel_radius_m; }

  // Slip velocity of the wheel's material point at its ground contact
  // (directly below the centre): x along the rolling direction, y along the
  // horizontal axle, m/s. Zero for pure rolling.
  Vec2 contact_slip_mps(int wheel) const;

  // Ground contact forces on the three wheels during the last physics step,
  // from the persistent manifolds' applied impulses over the step.
  std::array<WheelContact, 3> ground_contacts() const;

  const btMultiBodyLinkCollider* collider(int link) const;  // nullptr for the fork
  const btMultiBodyLinkCollider* frame_collider() const { return base_collider_.get(); }

 private:
  BulletWorld& world_;
  TricycleParams params_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::unique_ptr<btMultiBodyLinkCollider> base_collider_;
  std::array<std::unique_ptr<btMultiBodyLinkCollider>, 4> link_colliders_;
};

}  // namespace trike
