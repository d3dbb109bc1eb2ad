#pragma once
// The range ring: N horizontal rays, like a sonar ring, from the robot's CM
// at the sensor height, fanned evenly round the heading (ray k at heading +
// 2 pi k / N), out to range_m. Each obstacle a ray hits contributes its
// closest hit; the ring reports at most one SensedPoint per obstacle, ordered
// by obstacle index, with range_m the distance from the CM to the hit point
// (|M - B| of eq. 4.2, the ray starting at M).
//
// Two casters answer the rays:
//   ObstacleRayWorld   Bullet's rayTestSingle per obstacle after a 2-D
//                      bounding test, every shape (obstacle_ray_world.hpp);
//                      the sensor of every plant (make_raycast_sensor).
//   CylinderRayCaster  exact ray vs vertical finite cylinder, closed form;
//                      the test oracle of circle scenes.
//   BulletRayCaster    btCollisionWorld::rayTest against a Bullet world,
//                      filtered by collision groups to obstacles only (never
//                      the robot's links or the ground); the engine's own
//                      answer, kept to check the fast path against.
//
// Conventions: a ray starting inside an obstacle hits it at distance 0 (the
// robot's CM is inside: the most urgent reading there is, not a blind spot);
// hits beyond range_m are not reported; with noise_std_m > 0 each ray's range
// gets independent Gaussian noise (seeded, reproducible), clamped to
// [0, range_m], and the point moves along the ray with it.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "bullet_world/bullet_world.hpp"
#include "model/obstacle.hpp"
#include "model/obstacle_sensor.hpp"

namespace trike {

struct RayHit {
  double distance_m = 0.0;                          // along the ray from its origin
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  // world frame
  int obstacle_index = -1;
};

class RayCaster {
 public:
  virtual ~RayCaster() = default;
  // Closest obstacle hit of the ray origin + t dir, 0 <= t <= max_range_m
  // (dir a unit vector), or nothing.
  virtual std::optional<RayHit> cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                     double max_range_m) const = 0;
};

// A vertical cylinder standing on the ground z = 0.
struct VerticalCylinder {
  Vec2 center_m = Vec2::Zero();
  double radius_m = 1.0;
  double height_m = 0.5;
};

// Exact ray-cylinder intersection (side and top cap), one cylinder.
// Returns the entry distance, 0 when the origin is inside.
std::optional<double> ray_vertical_cylinder(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                            double max_range_m, const VerticalCylinder& cylinder);

class CylinderRayCaster : public RayCaster {
 public:
  explicit CylinderRayCaster(std::vector<VerticalCylinder> cylinders) : cylinders_(std::move(cylinders)) {}
  std::optional<RayHit> cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                             double max_range_m) const override;
  const std::vector<VerticalCylinder>& cylinders() const { return cylinders_; }

 private:
  std::vector<VerticalCylinder> cylinders_;
};

// Scene obstacles as cylinders (height_m <= 0 takes obstacle_height_m).
std::vector<VerticalCylinder> scene_cylinders(const std::vector<Obstacle>& obstacles, double default_height_m);

class BulletRayCaster : public RayCaster {
 public:
  // `world` must outlive the caster. Obstacles are recognised by the user
  // index BulletWorld gives them.
  explicit BulletRayCaster(const BulletWorld& world) : world_(world) {}
  std::optional<RayHit> cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                             double max_range_m) const override;

 private:
  const BulletWorld& world_;
};

struct RangeRingSettings {
  int rays = 24;
  double range_m = 6.0;
  double noise_std_m = 0.0;
  // Each ring direction as a cone of this full width (degrees), sampled by
  // beam_rays sub-rays spread evenly edge to edge; the cone's return is the
  // nearest sub-ray hit (an ultrasonic ranger reports its first echo).
  double beam_width_deg = 0.0;
  int beam_rays = 1;  // odd, so the centre ray is always one of them
  double dropout_probability = 0.0;  // each return lost with this probability
  unsigned seed = 1;
  double sensor_height_m = 0.15;  // ring height above the ground
};

class RangeRing : public ObstacleSensor {
 public:
  // Throws InputError for rays < 1, range_m <= 0, noise_std_m < 0, a
  // beam_width_deg outside [0, 360 / rays], an even or non-positive
  // beam_rays, or a dropout_probability outside [0, 1).
  // Random draws, from one generator seeded by `seed`, per sense() call and
  // ring direction in ring order, for each direction whose cone returns a hit:
  // first the noise draw (only when noise_std_m > 0), then the dropout draw
  // (only when dropout_probability > 0). A lost return still consumes both.
  RangeRing(std::shared_ptr<const RayCaster> caster, const RangeRingSettings& settings);
  std::vector<SensedPoint> sense(const PlanarState& state) override;
  const RangeRingSettings& settings() const { return settings_; }

 private:
  std::shared_ptr<const RayCaster> caster_;
  RangeRingSettings settings_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_{0.0, 1.0};
  std::uniform_real_distribution<double> dropout_{0.0, 1.0};
  std::vector<std::optional<RayHit>> closest_;  // per obstacle, reused
};

// The raycast sensor for any plant: ObstacleRayWorld over the obstacles (height_m <= 0 takes default_height_m), posed from
// PlanarState (the CM position, heading). The scene's version is
// runner/plant_factory.hpp's make_raycast_sensor.
std::unique_ptr<ObstacleSensor> make_raycast_sensor(const std::vector<Obstacle>& obstacles, double default_height_m,
                                                    const RangeRingSettings& settings);

// Sensor settings for summary.json "settings".
nlohmann::json raycast_sensor_settings_json(const RangeRingSettings& settings);

}  // namespace trike
