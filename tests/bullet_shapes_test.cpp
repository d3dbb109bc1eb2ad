// Extruded polygons in Bullet (bullet_world/extruded_polygon.hpp): the ray
// surface answers rayTest as the planar closed form of src/geometry does, and
// the contact compound touches the robot's footprint exactly when the planar
// clearance says so.
#include "bullet_world/extruded_polygon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace trike {
namespace {

using geometry::Point;

geometry::Polygon u_trap() {
  // The U-shaped trap of the thesis's warning about local minima, 3 m by 3 m,
  // arms 0.5 m thick, opening towards +x.
  return geometry::make_polygon({{0, 0}, {3, 0}, {3, 0.5}, {0.5, 0.5}, {0.5, 2.5}, {3, 2.5}, {3, 3}, {0, 3}});
}

struct CollisionWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btCollisionWorld world{&dispatcher, &broadphase, &config};
};

TEST(ExtrudedPolygon, RayTestAgreesWithThePlanarClosedForm) {
  const geometry::Polygon u = u_trap();
  const double height_m = 0.5, sensor_z_m = 0.2;
  ExtrudedPolygon shape(u, height_m);
  EXPECT_EQ(shape.convex_piece_count(), 3u);
  CollisionWorld cw;
  btCollisionObject object;
  object.setCollisionShape(shape.ray_shape());
  cw.world.addCollisionObject(&object);
  cw.world.updateAabbs();

  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> coord(-2.0, 5.0), angle(-std::numbers::pi, std::numbers::pi);
  const double range_m = 6.0;
  int hits = 0, misses = 0;
  double worst_m = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Point origin(coord(rng), coord(rng));
    if (geometry::contains(u, origin)) continue;  // the sensor answers 0 there without a ray
    const double a = angle(rng);
    const Point dir(std::cos(a), std::sin(a));
    const std::optional<double> planar = geometry::ray_hit_m(u, origin, dir, range_m);
    const btVector3 from(origin.x(), origin.y(), sensor_z_m);
    const btVector3 to = from + range_m * btVector3(dir.x(), dir.y(), 0.0);
    btCollisionWorld::ClosestRayResultCallback result(from, to);
    cw.world.rayTest(from, to, result);
    ASSERT_EQ(result.hasHit(), planar.has_value()) << origin.transpose() << " dir " << a;
    if (!planar) {
      ++misses;
      continue;
    }
    ++hits;
    const double engine_m = result.m_closestHitFraction * range_m;
    worst_m = std::max(worst_m, std::abs(engine_m - *planar));
    // Ray-triangle intersection in double precision on metre-scale
    // coordinates: round-off of order 1e-15 m (measured worst 1.3e-15 m over
    // these rays); 1e-9 m leaves room for Bullet's edge tolerance on rays that
    // graze a vertical corner.
    EXPECT_NEAR(engine_m, *planar, 1e-9) << origin.transpose() << " dir " << a;
  }
  char worst[32];
  std::snprintf(worst, sizeof worst, "%.2e", worst_m);
  RecordProperty("worst_m", worst);
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 300);
  cw.world.removeCollisionObject(&object);
}

TEST(ExtrudedPolygon, ContactCompoundTouchesWhenThePlanarClearanceSaysSo) {
  const geometry::Polygon u = u_trap();
  ExtrudedPolygon shape(u, 0.5);
  CollisionWorld cw;
  btCollisionObject wall;
  wall.setCollisionShape(shape.contact_shape());
  cw.world.addCollisionObject(&wall);

  // The robot's body as a box, 0.9 m by 0.4 m, 0.1 m thick at z 0.1-0.2.
  const geometry::Footprint f{-0.35, 0.55, 0.2};
  btBoxShape box(btVector3(0.45, 0.2, 0.05));
  box.setMargin(0.0);
  btCollisionObject body;
  body.setCollisionShape(&box);
  cw.world.addCollisionObject(&body);

  struct Count : btCollisionWorld::ContactResultCallback {
    int contacts = 0;
    double deepest_m = 0.0;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      ++contacts;
      deepest_m = std::min(deepest_m, double(cp.getDistance()));
      return 0;
    }
  };
  // Inside the U's mouth, heading into it, at gaps of +-1 cm from the back
  // wall (x = 0.5): the box's front face at x = position + 0.55.
  for (double gap_m : {0.01, -0.01}) {
    // Heading -x: the front face (body x = 0.55) points at the back wall.
    const Point cm(0.5 + 0.55 + gap_m, 1.5);
    const double heading = std::numbers::pi;
    // Apart: the planar gap; overlapping: the deepest vertex, the same 1 cm.
    ASSERT_NEAR(geometry::footprint_clearance_m(f, cm, heading, u), gap_m, 1e-12);
    btTransform t;
    t.setIdentity();
    // Box centre in body x is (rear + front) / 2 = 0.1 m ahead of the CM.
    t.setOrigin(btVector3(cm.x() - 0.1, cm.y(), 0.15));
    t.setRotation(btQuaternion(btVector3(0, 0, 1), heading));
    body.setWorldTransform(t);
    Count count;
    cw.world.contactPairTest(&body, &wall, count);
    if (gap_m > 0)
      EXPECT_EQ(count.contacts, 0);
    else {
      EXPECT_GT(count.contacts, 0);
      EXPECT_NEAR(count.deepest_m, gap_m, 1e-9);  // the penetration is the overlap
    }
  }
  cw.world.removeCollisionObject(&body);
  cw.world.removeCollisionObject(&wall);
}

}  // namespace
}  // namespace trike
