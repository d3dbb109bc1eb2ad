// The raycast sensor's Bullet caster (bullet_world/obstacle_ray_world.hpp):
// every ray of a 24-ray ring from many poses, against independent answers —
// the closed-form cylinder caster on circles, and on boxes, polygons and
// walls a ray-versus-segment intersection written out here (Cramer's rule on
// each outline edge), not the geometry layer's.
#include "bullet_world/obstacle_ray_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace trike {
namespace {

Obstacle box(Vec2 c, double l, double w, double yaw_deg) {
  Obstacle o;
  o.shape = ObstacleKind::Box;
  o.center_m = c;
  o.length_m = l;
  o.width_m = w;
  o.yaw_deg = yaw_deg;
  return o;
}
Obstacle wall(Vec2 a, Vec2 b, double thickness) {
  Obstacle o;
  o.shape = ObstacleKind::Wall;
  o.from_m = a;
  o.to_m = b;
  o.thickness_m = thickness;
  return o;
}
Obstacle polygon(std::vector<Vec2> v) {
  Obstacle o;
  o.shape = ObstacleKind::Polygon;
  o.vertices_m = std::move(v);
  return o;
}

// The outline's corners, written out by hand for each shape.
std::vector<Vec2> corners(const Obstacle& o) {
  if (o.shape == ObstacleKind::Polygon) return o.vertices_m;
  Vec2 c = o.center_m, u, n;
  double hl = 0, hw = 0;
  if (o.shape == ObstacleKind::Box) {
    const double a = o.yaw_deg * std::numbers::pi / 180.0;
    u = Vec2(std::cos(a), std::sin(a));
    hl = o.length_m / 2;
    hw = o.width_m / 2;
  } else {
    c = (o.from_m + o.to_m) / 2;
    u = (o.to_m - o.from_m).normalized();
    hl = (o.to_m - o.from_m).norm() / 2;
    hw = o.thickness_m / 2;
  }
  n = Vec2(-u.y(), u.x());
  return {c - hl * u - hw * n, c + hl * u - hw * n, c + hl * u + hw * n, c - hl * u + hw * n};
}

// The first crossing of the ray p + t d with the closed outline, t in [0, max].
std::optional<double> first_crossing(const std::vector<Vec2>& v, const Vec2& p, const Vec2& d, double max_range) {
  std::optional<double> best;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], e = v[(i + 1) % v.size()] - v[i];
    const double den = d.x() * (-e.y()) - d.y() * (-e.x());
    if (den == 0.0) continue;
    const Vec2 r = a - p;
    const double t = (r.x() * (-e.y()) - r.y() * (-e.x())) / den;
    const double s = (d.x() * r.y() - d.y() * r.x()) / den;
    if (t >= 0.0 && t <= max_range && s >= 0.0 && s <= 1.0 && (!best || t < *best)) best = t;
  }
  return best;
}

TEST(ObstacleRayWorld, EveryRingRayMatchesTheCylinderCasterOnCircles) {
  const std::vector<Obstacle> obstacles = {Obstacle{Vec2(2.0, 1.0), 0.8, 0.5}, Obstacle{Vec2(-1.5, 2.5), 0.5, 0.7},
                                           Obstacle{Vec2(0.5, -2.0), 1.2, 0.4}};
  const ObstacleRayWorld world(obstacles, 0.5);
  const CylinderRayCaster oracle(scene_cylinders(obstacles, 0.5));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), heading(-3.14, 3.14);
  int hits = 0;
  for (int pose = 0; pose < 200; ++pose) {
    const Eigen::Vector3d origin(pos(rng), pos(rng), 0.15);
    const double h = heading(rng);
    for (int k = 0; k < 24; ++k) {
      const double a = h + 2.0 * std::numbers::pi * k / 24;
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
      const auto e = oracle.cast(origin, d, 6.0), b = world.cast(origin, d, 6.0);
      if (e.has_value() != b.has_value()) {
        // Only a grazing ray (within GJK's tolerance of tangency) may differ.
        const auto& c = oracle.cylinders()[static_cast<std::size_t>((e ? e : b)->obstacle_index)];
        const Vec2 rel = c.center_m - origin.head<2>();
        EXPECT_LT(std::abs(std::abs(rel.x() * d.y() - rel.y() * d.x()) - c.radius_m), 1e-3);
        continue;
      }
      if (!e) continue;
      ++hits;
      EXPECT_EQ(e->obstacle_index, b->obstacle_index);
      // Bullet's ray cast against a convex cylinder stops at GJK's tolerance
      // (the same 1e-3 m bound bullet_ray_test holds rayTest to); a ray from
      // inside is exactly 0 in both (the 2-D containment test).
      EXPECT_NEAR(e->distance_m, b->distance_m, 1e-3);
    }
  }
  EXPECT_GT(hits, 1000);
}

TEST(ObstacleRayWorld, EveryRingRayMatchesASegmentIntersectionOnBoxesPolygonsAndWalls) {
  const std::vector<Obstacle> obstacles = {
      box(Vec2(2.0, 1.0), 1.5, 0.6, 30.0), wall(Vec2(-3.0, 3.0), Vec2(3.0, 3.5), 0.2),
      // A non-convex U (the trap), opening towards +x.
      polygon({{-3, -3}, {0, -3}, {0, -2.5}, {-2.5, -2.5}, {-2.5, -0.5}, {0, -0.5}, {0, 0}, {-3, 0}})};
  const ObstacleRayWorld world(obstacles, 0.5);
  std::vector<std::vector<Vec2>> outlines;
  for (const auto& o : obstacles) outlines.push_back(corners(o));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-4.0, 4.0), heading(-3.14, 3.14);
  int hits = 0, inside = 0, grazing = 0;
  double max_error_m = 0.0;
  for (int pose = 0; pose < 300; ++pose) {
    const Eigen::Vector3d origin(pos(rng), pos(rng), 0.15);
    const double h = heading(rng);
    for (int k = 0; k < 24; ++k) {
      const double a = h + 2.0 * std::numbers::pi * k / 24;
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
      std::optional<RayHit> expected;
      for (std::size_t i = 0; i < outlines.size(); ++i) {
        // Inside (an odd number of crossings of the whole line): 0.
        int crossings = 0;
        const auto& v = outlines[i];
        for (std::size_t j = 0; j < v.size(); ++j) {
          const Vec2 p = v[j], q = v[(j + 1) % v.size()];
          if ((p.y() > origin.y()) != (q.y() > origin.y()) &&
              p.x() + (origin.y() - p.y()) * (q.x() - p.x()) / (q.y() - p.y()) > origin.x())
            ++crossings;
        }
        const auto t =
            crossings % 2 ? std::optional<double>(0.0) : first_crossing(v, origin.head<2>(), d.head<2>(), 6.0);
        if (t && (!expected || *t < expected->distance_m)) expected = RayHit{*t, origin + *t * d, static_cast<int>(i)};
      }
      const auto got = world.cast(origin, d, 6.0);
      if (expected.has_value() != got.has_value()) {
        // Only a ray grazing a corner may differ: Bullet's ray-triangle test
        // accepts hits within a relative edge tolerance of 1e-4 of the
        // triangle's size (btTriangleRaycastCallback), so a corner within a
        // millimetre of the ray line may count as hit.
        const auto& v = outlines[static_cast<std::size_t>((expected ? expected : got)->obstacle_index)];
        double nearest_corner_m = 1e9;
        for (const Vec2& c : v) {
          const Vec2 rel = c - origin.head<2>();
          nearest_corner_m = std::min(nearest_corner_m, std::abs(rel.x() * d.y() - rel.y() * d.x()));
        }
        EXPECT_LT(nearest_corner_m, 1e-3) << "pose " << pose << " ray " << k;
        ++grazing;
        continue;
      }
      if (!expected) continue;
      ++hits;
      inside += expected->distance_m == 0.0;
      EXPECT_EQ(expected->obstacle_index, got->obstacle_index);
      max_error_m = std::max(max_error_m, std::abs(expected->distance_m - got->distance_m));
    }
  }
  EXPECT_GT(hits, 1500);
  EXPECT_GT(inside, 0);
  EXPECT_LT(grazing, 10);  // of 7200 rays
  // Bullet intersects rays with triangles in closed form: round-off of
  // metre-sized coordinates only.
  EXPECT_LT(max_error_m, 1e-9);
  RecordProperty("max_distance_difference_m", std::to_string(max_error_m));
}

TEST(ObstacleRayWorld, ARayAboveAnObstacleMissesIt) {
  const ObstacleRayWorld world({box(Vec2(2.0, 0.0), 1.0, 1.0, 0.0)}, 0.5);
  EXPECT_FALSE(world.cast(Eigen::Vector3d(0, 0, 0.6), Eigen::Vector3d(1, 0, 0), 6.0).has_value());
  const auto hit = world.cast(Eigen::Vector3d(0, 0, 0.4), Eigen::Vector3d(1, 0, 0), 6.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance_m, 1.5, 1e-12);
}

}  // namespace
}  // namespace trike
