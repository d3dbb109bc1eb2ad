// The range ring and its two ray casters: the exact ray-cylinder cast against
// hand-worked distances, the conventions (inside, beyond range, over the
// top), Bullet's filtered rayTest (the robot and the ground are invisible to
// it), and the fast path against Bullet's rayTest over random rays.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_factory.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "bullet_world/range_ring.hpp"
#include "runner/command_file.hpp"
#include "runner/runner.hpp"
#include "scene/input_error.hpp"

namespace trike {
namespace {

const Eigen::Vector3d kAlongX(1.0, 0.0, 0.0);

TEST(RayCylinder, HeadOnDistanceIsExact) {
  const VerticalCylinder cyl{Vec2(5.0, 0.0), 1.0, 0.5};
  const auto t = ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.15), kAlongX, 6.0, cyl);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.0, 1e-9);  // 5 - 1
}

TEST(RayCylinder, OffAxisDistanceIsExact) {
  // Ray y = 0.6 along +x meets the circle (x-5)^2 + y^2 = 1 at x = 5 - 0.8.
  const VerticalCylinder cyl{Vec2(5.0, 0.0), 1.0, 0.5};
  const auto t = ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.6, 0.15), kAlongX, 6.0, cyl);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.2, 1e-9);
  // Oblique: from the origin toward (3, 4) a unit circle at (3, 4) is 5 - 1 away.
  const VerticalCylinder cyl2{Vec2(3.0, 4.0), 1.0, 0.5};
  const auto t2 = ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.2), Eigen::Vector3d(0.6, 0.8, 0.0), 6.0, cyl2);
  ASSERT_TRUE(t2.has_value());
  EXPECT_NEAR(*t2, 4.0, 1e-9);
}

TEST(RayCylinder, InsideBeyondRangeOverTheTopAndMissing) {
  const VerticalCylinder cyl{Vec2(5.0, 0.0), 1.0, 0.5};
  // Origin inside: distance 0 (convention of range_ring.hpp).
  const auto inside = ray_vertical_cylinder(Eigen::Vector3d(5.5, 0.0, 0.15), kAlongX, 6.0, cyl);
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(*inside, 0.0);
  // Surface 4 m away, range 3.999: nothing; range 4.001: the hit.
  EXPECT_FALSE(ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.15), kAlongX, 3.999, cyl).has_value());
  EXPECT_TRUE(ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.15), kAlongX, 4.001, cyl).has_value());
  // A ring above the obstacle's top sees over it.
  EXPECT_FALSE(ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.6), kAlongX, 6.0, cyl).has_value());
  // Pointing away, or passing beside.
  EXPECT_FALSE(ray_vertical_cylinder(Eigen::Vector3d(0.0, 0.0, 0.15), -kAlongX, 6.0, cyl).has_value());
  EXPECT_FALSE(ray_vertical_cylinder(Eigen::Vector3d(0.0, 1.01, 0.15), kAlongX, 6.0, cyl).has_value());
  // From above, tilted down onto the top cap: from (5, 0, 1.5) straight down, 1 m.
  const auto cap = ray_vertical_cylinder(Eigen::Vector3d(5.0, 0.0, 1.5), Eigen::Vector3d(0, 0, -1), 6.0, cyl);
  ASSERT_TRUE(cap.has_value());
  EXPECT_NEAR(*cap, 1.0, 1e-12);
}

Scene two_obstacle_scene() {
  Scene s;
  s.start_position_m = Vec2(0.0, 0.0);
  s.start_heading_deg = 0.0;
  s.obstacles = {Obstacle{Vec2(5.0, 0.0), 1.0, 0.5}, Obstacle{Vec2(0.0, -3.0), 0.5, 0.5}};
  s.sensor.kind = SensorKind::Raycast;
  s.sensor.rays = 4;  // along +x, +y, -x, -y of the heading
  s.sensor.range_m = 6.0;
  return s;
}

// The ring's logic on the closed-form caster, so that distances are exact to
// round-off (Bullet's cylinder casts stop at GJK's 1e-3 m tolerance, tested
// below).
std::unique_ptr<ObstacleSensor> cylinder_ring(const Scene& scene) {
  const RangeRingSettings settings = range_ring_settings(scene);
  return std::make_unique<RangeRing>(
      std::make_shared<const CylinderRayCaster>(scene_cylinders(scene.obstacles, scene.bullet.obstacle_height_m)),
      settings);
}

TEST(RangeRing, ClosestHitPerObstacleInIndexOrder) {
  const Scene scene = two_obstacle_scene();
  auto ring = cylinder_ring(scene);
  PlanarState at_origin;
  const auto points = ring->sense(at_origin);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].obstacle_index, 0);
  EXPECT_NEAR(points[0].range_m, 4.0, 1e-9);
  EXPECT_NEAR(points[0].point_m.x(), 4.0, 1e-9);
  EXPECT_NEAR(points[0].point_m.y(), 0.0, 1e-12);
  EXPECT_EQ(points[1].obstacle_index, 1);
  EXPECT_NEAR(points[1].range_m, 2.5, 1e-9);  // the -y ray, 3 - 0.5
  EXPECT_NEAR(points[1].point_m.y(), -2.5, 1e-9);
  // Turned by 90 degrees the ring's rays still cover the four directions.
  PlanarState turned = at_origin;
  turned.heading_rad = std::numbers::pi / 2;
  EXPECT_EQ(ring->sense(turned).size(), 2u);
  // Moved 1.5 m toward +x: the -y ray passes 1.5 m beside obstacle 1
  // (radius 0.5), which drops out; obstacle 0 is 2.5 m ahead.
  PlanarState moved = at_origin;
  moved.position_m = Vec2(1.5, 0.0);
  const auto moved_points = ring->sense(moved);
  ASSERT_EQ(moved_points.size(), 1u);
  EXPECT_NEAR(moved_points[0].range_m, 2.5, 1e-9);
}

TEST(RangeRing, InsideAnObstacleEveryRaySeesItAtZero) {
  const Scene scene = two_obstacle_scene();
  auto ring = make_raycast_sensor(scene);
  PlanarState inside;
  inside.position_m = Vec2(5.2, 0.1);
  const auto points = ring->sense(inside);
  ASSERT_FALSE(points.empty());
  EXPECT_EQ(points[0].obstacle_index, 0);
  EXPECT_EQ(points[0].range_m, 0.0);
  EXPECT_NEAR((points[0].point_m - inside.position_m).norm(), 0.0, 1e-12);
}

TEST(RangeRing, NoiseIsSeededAndHasTheStatedSpread) {
  Scene scene = two_obstacle_scene();
  scene.sensor.noise_std_m = 0.05;
  scene.sensor.rays = 1;  // the +x ray only: obstacle 0 at 4 m
  auto ring_a = cylinder_ring(scene);
  auto ring_b = cylinder_ring(scene);
  PlanarState at_origin;
  const int n = 4000;
  double sum = 0.0, sum_sq = 0.0;
  for (int k = 0; k < n; ++k) {
    const auto a = ring_a->sense(at_origin), b = ring_b->sense(at_origin);
    ASSERT_EQ(a.size(), 1u);
    ASSERT_EQ(b.size(), 1u);
    EXPECT_EQ(a[0].range_m, b[0].range_m);  // same seed, same sequence
    const double e = a[0].range_m - 4.0;
    sum += e;
    sum_sq += e * e;
  }
  const double mean = sum / n, std_dev = std::sqrt(sum_sq / n - mean * mean);
  // Standard errors over n = 4000: mean 0.05/sqrt(n) = 8e-4, std about
  // 0.05/sqrt(2n) = 5.6e-4; the bounds are five of them.
  EXPECT_NEAR(mean, 0.0, 4e-3);
  EXPECT_NEAR(std_dev, 0.05, 2.8e-3);
}

TEST(RangeRing, RejectsBadSettings) {
  Scene scene = two_obstacle_scene();
  scene.sensor.rays = 0;
  EXPECT_THROW(make_raycast_sensor(scene), InputError);
  scene.sensor.rays = 4;
  scene.sensor.range_m = 0.0;
  EXPECT_THROW(make_raycast_sensor(scene), InputError);
}

// A wall whose face is the line x = 2 m, 10 m long, seen from the origin
// through the scene's ObstacleRayWorld (triangle meshes: the cast is closed
// form, exact to round-off).
std::vector<Obstacle> wall_at_x2() {
  Obstacle w;
  w.shape = ObstacleKind::Wall;
  w.from_m = Vec2(2.2, -5.0);
  w.to_m = Vec2(2.2, 5.0);
  w.thickness_m = 0.4;
  return {w};
}

TEST(RangeRing, ConeReturnsTheSubRayNearestTheWallNormal) {
  RangeRingSettings settings;
  settings.rays = 1;
  settings.beam_width_deg = 40.0;
  settings.beam_rays = 5;  // sub-rays at -20, -10, 0, +10, +20 degrees off the centre
  PlanarState facing;
  facing.heading_rad = 17.0 * std::numbers::pi / 180.0;  // the centre ray is 17 degrees off the normal
  const double deg = std::numbers::pi / 180.0;
  // Without a cone the single ray meets the wall at 2 / cos 17deg.
  RangeRingSettings thin = settings;
  thin.beam_width_deg = 0.0;
  thin.beam_rays = 1;
  const auto centre = make_raycast_sensor(wall_at_x2(), 0.5, thin)->sense(facing);
  ASSERT_EQ(centre.size(), 1u);
  EXPECT_NEAR(centre[0].range_m, 2.0 / std::cos(17.0 * deg), 1e-9);
  // The cone's sub-rays lie at -3, 7, 17, 27, 37 degrees off the normal; the
  // nearest return is the one closest to the normal, 2 / cos 3deg, hit at
  // (2, -2 tan 3deg): shorter than the centre ray's, longer than the true
  // nearest point's 2 m.
  const auto cone = make_raycast_sensor(wall_at_x2(), 0.5, settings)->sense(facing);
  ASSERT_EQ(cone.size(), 1u);
  EXPECT_NEAR(cone[0].range_m, 2.0 / std::cos(3.0 * deg), 1e-9);
  EXPECT_NEAR(cone[0].point_m.x(), 2.0, 1e-9);
  EXPECT_NEAR(cone[0].point_m.y(), -2.0 * std::tan(3.0 * deg), 1e-9);
  // 9 sub-rays over 34 degrees, 4.25 degrees apart, put the edge one on the
  // normal: the cone then reads the true nearest distance.
  RangeRingSettings normal = settings;
  normal.beam_width_deg = 34.0;
  normal.beam_rays = 9;
  const auto on_normal = make_raycast_sensor(wall_at_x2(), 0.5, normal)->sense(facing);
  ASSERT_EQ(on_normal.size(), 1u);
  EXPECT_NEAR(on_normal[0].range_m, 2.0, 1e-9);
}

TEST(RangeRing, ZeroDropoutAndNoConeLeaveTheNoisyReadingsBitIdentical) {
  // The defaults against the keys written out at their neutral values, with
  // noise on so that the generator is in use: every reading equal, bit for bit.
  Scene scene = two_obstacle_scene();
  scene.sensor.rays = 24;
  scene.sensor.noise_std_m = 0.05;
  Scene explicit_keys = scene;
  explicit_keys.sensor.dropout_probability = 0.0;
  explicit_keys.sensor.beam_width_deg = 0.0;
  explicit_keys.sensor.beam_rays = 1;
  auto a = make_raycast_sensor(scene), b = make_raycast_sensor(explicit_keys);
  PlanarState pose;
  for (int k = 0; k < 200; ++k) {
    pose.position_m = Vec2(0.01 * k, 0.005 * k);
    pose.heading_rad = 0.03 * k;
    const auto pa = a->sense(pose), pb = b->sense(pose);
    ASSERT_EQ(pa.size(), pb.size());
    for (size_t i = 0; i < pa.size(); ++i) {
      EXPECT_EQ(pa[i].range_m, pb[i].range_m);
      EXPECT_EQ(pa[i].point_m, pb[i].point_m);
      EXPECT_EQ(pa[i].obstacle_index, pb[i].obstacle_index);
    }
  }
}

TEST(RangeRing, DropoutLosesTheStatedFractionReproducibly) {
  RangeRingSettings settings;
  settings.rays = 1;  // one direction, one wall: at most one return per reading
  settings.dropout_probability = 0.3;
  settings.noise_std_m = 0.01;
  settings.seed = 11;
  auto ring_a = make_raycast_sensor(wall_at_x2(), 0.5, settings);
  auto ring_b = make_raycast_sensor(wall_at_x2(), 0.5, settings);
  PlanarState facing;
  const int n = 20000;
  int lost = 0;
  for (int k = 0; k < n; ++k) {
    const auto a = ring_a->sense(facing), b = ring_b->sense(facing);
    ASSERT_EQ(a.size(), b.size());  // same seed, same losses
    if (!a.empty()) {
      EXPECT_EQ(a[0].range_m, b[0].range_m);  // and the same noise
    }
    lost += a.empty();
  }
  // Each reading is an independent Bernoulli(p) loss, so the count is
  // binomial: mean n p = 6000, sigma sqrt(n p (1 - p)) = 64.8. Five sigma
  // would be exceeded by chance with probability 6e-7 per seed.
  const double p = settings.dropout_probability;
  const double sigma = std::sqrt(n * p * (1.0 - p));
  EXPECT_NEAR(lost, n * p, 5.0 * sigma);
  RecordProperty("lost_of_20000", std::to_string(lost));
}

TEST(RangeRing, RejectsBadConeAndDropoutSettings) {
  RangeRingSettings settings;
  settings.rays = 24;
  settings.beam_rays = 3;
  settings.beam_width_deg = 15.1;  // wider than the 15 degree spacing
  EXPECT_THROW(make_raycast_sensor(wall_at_x2(), 0.5, settings), InputError);
  settings.beam_width_deg = 15.0;
  EXPECT_NO_THROW(make_raycast_sensor(wall_at_x2(), 0.5, settings));
  settings.beam_rays = 4;
  EXPECT_THROW(make_raycast_sensor(wall_at_x2(), 0.5, settings), InputError);
  settings.beam_rays = 3;
  settings.dropout_probability = 1.0;
  EXPECT_THROW(make_raycast_sensor(wall_at_x2(), 0.5, settings), InputError);
  settings.dropout_probability = -0.1;
  EXPECT_THROW(make_raycast_sensor(wall_at_x2(), 0.5, settings), InputError);
}

// Bullet's own rayTest in the plant's world, filtered to obstacles only.
TEST(BulletRayCaster, SeesThroughTheRobotAndIgnoresTheGround) {
  Scene scene = two_obstacle_scene();
  scene.steering.mode = SteeringMode::Ideal;
  BulletPlant plant(bullet_plant_setup(scene));
  BulletRayCaster caster(plant.world());
  // From the CM forward along +x: the ray runs through the frame's box
  // collider and past the front wheel before it reaches obstacle 0.
  const Eigen::Vector3d cm = plant.tricycle().cm_position_m();
  const Eigen::Vector3d front_wheel = plant.tricycle().wheel_centre_m(0);
  const auto hit = caster.cast(cm, kAlongX, 6.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->obstacle_index, 0);
  // Bullet casts rays at convex shapes by GJK, which stops within its
  // tolerance of the surface; 1e-3 m is far below anything the repulsive
  // field resolves (its influence radius is metres).
  EXPECT_NEAR(hit->distance_m, 4.0, 1e-3);
  // A ray aimed at the front wheel's centre from behind the robot, with no
  // obstacle beyond: the wheel (and the frame) are not seen.
  const Eigen::Vector3d behind = cm - Eigen::Vector3d(1.0, 0.0, 0.0) + Eigen::Vector3d(0, 0, front_wheel.z() - cm.z());
  const Eigen::Vector3d to_wheel = (front_wheel - behind).normalized();
  const auto through_robot = caster.cast(behind, to_wheel, 2.0);  // ends 0.3 m past the wheel
  EXPECT_FALSE(through_robot.has_value());
  // Straight down into the ground: not an obstacle.
  EXPECT_FALSE(caster.cast(cm, Eigen::Vector3d(0, 0, -1), 1.0).has_value());
  // The same segment cast as if it were the ground (the one group wheels
  // collide with) does hit the front wheel: the test above is not vacuous.
  const btVector3 from(behind.x(), behind.y(), behind.z());
  const Eigen::Vector3d end = behind + 2.0 * to_wheel;
  const btVector3 to(end.x(), end.y(), end.z());
  btCollisionWorld::ClosestRayResultCallback unfiltered(from, to);
  unfiltered.m_collisionFilterGroup = collision_group::ground;
  unfiltered.m_collisionFilterMask = -1;
  plant.world().dynamics().rayTest(from, to, unfiltered);
  ASSERT_TRUE(unfiltered.hasHit());
  EXPECT_EQ(unfiltered.m_collisionObject, plant.tricycle().collider(tricycle_link::front_wheel));
}

TEST(BulletRayCaster, ExactCasterAgreesWithBulletOverRandomRays) {
  Scene scene;
  scene.start_position_m = Vec2(-20.0, -20.0);  // robot out of the way
  scene.steering.mode = SteeringMode::Ideal;
  scene.obstacles = {Obstacle{Vec2(2.0, 1.0), 0.8, 0.5}, Obstacle{Vec2(-1.5, 2.5), 0.5, 0.7},
                     Obstacle{Vec2(0.5, -2.0), 1.2, 0.4}, Obstacle{Vec2(-2.5, -1.0), 0.3, 0.5}};
  BulletPlant plant(bullet_plant_setup(scene));
  BulletRayCaster bullet(plant.world());
  CylinderRayCaster exact(scene_cylinders(scene.obstacles, scene.bullet.obstacle_height_m));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), ang(0.0, 2.0 * std::numbers::pi), z(0.05, 0.35);
  int hits = 0, compared = 0;
  double max_error_m = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d o(pos(rng), pos(rng), z(rng));
    bool inside = false;
    for (const auto& c : exact.cylinders()) inside |= (o.head<2>() - c.center_m).norm() <= c.radius_m;
    if (inside) continue;  // Bullet reports no hit from inside a convex shape; the ring's convention is 0
    const double a = ang(rng);
    const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
    const auto e = exact.cast(o, d, 6.0);
    const auto b = bullet.cast(o, d, 6.0);
    // Grazing rays (within 1 mm of tangency) may differ in hit/no-hit.
    if (e.has_value() != b.has_value()) {
      const auto& c = exact.cylinders()[static_cast<size_t>((e ? e : b)->obstacle_index)];
      const Vec2 rel = c.center_m - o.head<2>();
      const double miss_m = std::abs(rel.x() * d.y() - rel.y() * d.x()) - c.radius_m;
      EXPECT_LT(std::abs(miss_m), 1e-3) << "ray " << k;
      continue;
    }
    ++compared;
    if (!e) continue;
    ++hits;
    EXPECT_EQ(e->obstacle_index, b->obstacle_index) << "ray " << k;
    max_error_m = std::max(max_error_m, std::abs(e->distance_m - b->distance_m));
  }
  EXPECT_GT(hits, 300);  // enough rays actually hit something
  EXPECT_GT(compared, 1500);
  // Same GJK tolerance as above.
  EXPECT_LT(max_error_m, 1e-3);
  RecordProperty("max_distance_difference_m", std::to_string(max_error_m));
}

// A plant that holds the CM at one pose whatever it is told, so that the
// sensing error of a run is that of one known geometry.
class HeldPlant : public Plant {
 public:
  HeldPlant(Vec2 position_m, double heading_rad) {
    state_.position_m = position_m;
    state_.heading_rad = heading_rad;
  }
  std::string name() const override { return "held"; }
  PlanarState state() const override { return state_; }
  void reset() override {}

 private:
  StepReport do_advance(const Actuation&, double, const std::optional<ResolvedCommand>&) override { return {}; }
  PlanarState state_;
};

// One circle of radius R at distance D ahead of the CM, the 24-ray ring's
// rays 15 deg apart, the robot still for 0.05 s (6 rows).
RunSummary held_raycast_run(double heading_rad, SensorKind kind = SensorKind::Raycast) {
  Scene scene;
  scene.name = "held";
  scene.control_period_s = 0.01;
  scene.start_position_m = Vec2(0.0, 0.0);
  scene.goal_position_m = Vec2(0.0, -10.0);  // far: the run ends with its schedule
  scene.obstacles = {Obstacle{Vec2(3.0, 0.0), 1.0, 0.5}};
  scene.sensor.kind = kind;
  HeldPlant plant(scene.start_position_m, heading_rad);
  std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
  const RunResult r =
      run_open_loop(scene, plant, *sensor, CommandSchedule({CommandRow{0.0, {}}, CommandRow{0.05, {}}}));
  EXPECT_EQ(r.summary.outcome, Outcome::Timeout);
  EXPECT_EQ(r.rows.size(), 6u);
  return r.summary;
}

TEST(SensedPointError, AngularDiscretisationOfTheRingOnACircleByHand) {
  constexpr double D = 3.0, R = 1.0;
  const double step_rad = 2.0 * std::numbers::pi / 24;  // 15 deg
  // Heading 7.5 deg: the true nearest point B = (D - R, 0) lies halfway
  // between two rays, at alpha = +-7.5 deg from the line to the centre. A ray
  // at alpha meets the circle at t = D cos(alpha) - sqrt(R^2 - D^2 sin^2(alpha)),
  // so the ring's nearest hit is P = t (cos alpha, sin alpha), and the error
  // is |P - B| = 0.27061 m here (t = 2.05419 m, P = (2.03662, 0.26812)).
  const double alpha = step_rad / 2.0;
  const double t = D * std::cos(alpha) - std::sqrt(R * R - D * D * std::sin(alpha) * std::sin(alpha));
  const double by_hand_m = (t * Vec2(std::cos(alpha), std::sin(alpha)) - Vec2(D - R, 0.0)).norm();
  EXPECT_NEAR(by_hand_m, 0.27061, 1e-5);

  const RunSummary s = held_raycast_run(alpha);
  // Every row sees the same geometry: RMS = max = the hand-worked error. The
  // ring casts through Bullet, whose convex cylinder cast stops within GJK's
  // tolerance (1e-3 m, as obstacle_ray_world_test holds it to the oracle);
  // along a ray at 7.5 deg that moves P by at most that much.
  EXPECT_EQ(s.sensed_point_pairs, 6);
  EXPECT_EQ(s.sensed_point_missed, 0);
  ASSERT_TRUE(s.sensed_point_error_rms_m && s.sensed_point_error_max_m);
  EXPECT_NEAR(*s.sensed_point_error_max_m, by_hand_m, 1e-3);
  EXPECT_NEAR(*s.sensed_point_error_rms_m, by_hand_m, 1e-3);
  // The range error is t - (D - R) = 0.05419 m.
  ASSERT_TRUE(s.sensed_range_error_rms_m && s.sensed_range_error_max_m);
  EXPECT_NEAR(*s.sensed_range_error_max_m, t - (D - R), 1e-3);
  EXPECT_NEAR(*s.sensed_range_error_rms_m, t - (D - R), 1e-3);

  // Heading 0: a ray points at the centre and hits B itself; only the cast's
  // own tolerance remains.
  const RunSummary aligned = held_raycast_run(0.0);
  ASSERT_TRUE(aligned.sensed_point_error_max_m);
  EXPECT_LT(*aligned.sensed_point_error_max_m, 1e-3);
}

TEST(SensedPointError, ATieOfNearestPointsIsBrokenTowardTheRingsHit) {
  // The U of scenes/worlds/u_trap.toml, its arm tips the faces x = 4,
  // 1.5 <= |y| <= 1.9. From the CM at (1, 0) the nearest points (4, +-1.5)
  // are a tie. The 30 deg ray meets the tip face at y = 3 tan 30 = 1.73205
  // (range 3 / cos 30 = 3.46410); the -30 deg ray's hit is as far, and the
  // ring keeps the first (k = 2, +30 deg). Against (4, 1.5) the error is
  // 3 tan 30 - 1.5 = 0.23205 m; against the other tip it would be 3.2 m.
  Scene scene;
  scene.control_period_s = 0.01;
  scene.goal_position_m = Vec2(10.0, 0.0);
  Obstacle u;
  u.shape = ObstacleKind::Polygon;
  u.vertices_m = {{4.0, -1.9}, {7.4, -1.9}, {7.4, 1.9}, {4.0, 1.9}, {4.0, 1.5}, {7.0, 1.5}, {7.0, -1.5}, {4.0, -1.5}};
  scene.obstacles = {u};
  scene.sensor.kind = SensorKind::Raycast;
  HeldPlant plant(Vec2(1.0, 0.0), 0.0);
  std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
  const RunResult r =
      run_open_loop(scene, plant, *sensor, CommandSchedule({CommandRow{0.0, {}}, CommandRow{0.05, {}}}));
  const double by_hand_m = 3.0 * std::tan(std::numbers::pi / 6) - 1.5;
  // Bullet's cast against the extruded outline's triangles: the 1e-3 m
  // bound used above (obstacle_ray_world_test holds meshes to less).
  ASSERT_TRUE(r.summary.sensed_point_error_max_m && r.summary.sensed_range_error_max_m);
  EXPECT_EQ(r.summary.sensed_point_pairs, 6);
  EXPECT_NEAR(*r.summary.sensed_point_error_max_m, by_hand_m, 1e-3);
  EXPECT_NEAR(*r.summary.sensed_point_error_rms_m, by_hand_m, 1e-3);
  EXPECT_NEAR(*r.summary.sensed_range_error_max_m, 3.0 / std::cos(std::numbers::pi / 6) - std::hypot(3.0, 1.5), 1e-3);
}

TEST(SensedPointError, NotMeasuredWithTheExactSensor) {
  const RunSummary s = held_raycast_run(0.1, SensorKind::Exact);
  EXPECT_FALSE(s.sensed_point_error_rms_m);
  EXPECT_FALSE(s.sensed_point_error_max_m);
  EXPECT_EQ(s.sensed_point_pairs, 0);
}

TEST(SensedPointError, AnObstacleTheRingMissesIsCountedNotCompared) {
  // A thin circle (R = 0.1 m at D = 3 m subtends +-1.9 deg) between two rays
  // 7.5 deg away: the exact sensor sees it, no ray does.
  Scene scene;
  scene.control_period_s = 0.01;
  scene.goal_position_m = Vec2(0.0, -10.0);
  scene.obstacles = {Obstacle{Vec2(3.0, 0.0), 0.1, 0.5}};
  scene.sensor.kind = SensorKind::Raycast;
  HeldPlant plant(Vec2(0.0, 0.0), std::numbers::pi / 24);
  std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
  const RunResult r =
      run_open_loop(scene, plant, *sensor, CommandSchedule({CommandRow{0.0, {}}, CommandRow{0.05, {}}}));
  EXPECT_EQ(r.summary.sensed_point_pairs, 0);
  EXPECT_EQ(r.summary.sensed_point_missed, 6);
  EXPECT_FALSE(r.summary.sensed_point_error_rms_m);
}

}  // namespace
}  // namespace trike
