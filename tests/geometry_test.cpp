// The planar shapes of src/geometry against independent references: closed
// forms for circles and boxes, brute-force sampling, area conservation of the
// decomposition, and Bullet's own GJK/EPA closest points on the extruded
// shapes (the queries the Bullet world would otherwise ask).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include "geometry/planar_shapes.hpp"

namespace trike::geometry {
namespace {

Polygon u_shape() {
  // A U opening towards -x: the trap the thesis warns about, 3 m by 3 m,
  // arms 0.5 m thick. Clockwise on purpose.
  return make_polygon({{0, 0}, {0, 3}, {3, 3}, {3, 2.5}, {0.5, 2.5}, {0.5, 0.5}, {3, 0.5}, {3, 0}});
}

TEST(PolygonDefect, NamesEachDefect) {
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 0}}), "a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 0}, {1, 1}, {1, 0}}), "vertices 1 and 3 coincide");
  // A bow tie: edges 0 (0,0)-(1,1) and 2 (1,0)-(0,1) cross.
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), "edges 0 and 2 intersect");
  // Collinear vertices fold an edge back over its neighbour: a simple
  // polygon always has positive area, so degenerate ones show as overlaps.
  EXPECT_EQ(polygon_defect({{0, 0}, {2, 0}, {1, 0}}), "edges 0 and 1 intersect");
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 0}, {2, 0}}), "edges 0 and 2 intersect");
  // Underflow makes a tiny triangle degenerate in the same way.
  EXPECT_EQ(polygon_defect({{0, 0}, {1e-200, 0}, {0, 1e-200}}), "edges 0 and 1 intersect");
  EXPECT_EQ(polygon_defect({{0, 0}, {NAN, 0}, {1, 1}}), "vertex 1 is not finite");
  EXPECT_EQ(polygon_defect({{0, 0}, {1, 0}, {1, 1}}), std::nullopt);
  EXPECT_EQ(polygon_defect(u_shape().vertices_m), std::nullopt);
}

TEST(Polygon, WindingIsNormalisedAndAreaIsTheShoelace) {
  const Polygon u = u_shape();
  // 3 x 3 minus the 2.5 x 2 notch.
  EXPECT_DOUBLE_EQ(signed_area_m2(u.vertices_m), 9.0 - 2.5 * 2.0);
  const Polygon box = box_polygon({1, 2}, 4.0, 0.5, 0.3);
  EXPECT_NEAR(signed_area_m2(box.vertices_m), 2.0, 1e-15);  // rotation keeps area to round-off
}

TEST(Polygon, WallIsTheBoxAlongItsSegment) {
  const Polygon wall = wall_polygon({0, 0}, {3, 4}, 0.2);
  EXPECT_NEAR(signed_area_m2(wall.vertices_m), 5.0 * 0.2, 1e-14);
  EXPECT_TRUE(contains(wall, {1.5, 2.0}));
  EXPECT_NEAR(nearest_surface_point(wall, {1.5, 2.0}).signed_distance_m, -0.1, 1e-15);
  // Beyond the end, the distance is along the segment's direction.
  EXPECT_NEAR(nearest_surface_point(wall, {6.0, 8.0}).signed_distance_m, 5.0, 1e-14);
}

TEST(NearestSurfacePoint, CircleClosedForm) {
  const Circle c{{1, 1}, 0.5};
  const SurfacePoint s = nearest_surface_point(c, {4, 5});
  EXPECT_DOUBLE_EQ(s.signed_distance_m, 4.5);
  EXPECT_NEAR((s.point_m - Point(1.3, 1.4)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(nearest_surface_point(c, {1, 1.25}).signed_distance_m, -0.25);
}

TEST(NearestSurfacePoint, PolygonAgainstDenseBoundarySampling) {
  // Reference: the boundary sampled every 0.1 mm; the nearest sample is
  // within half a spacing (5e-5 m) of the true nearest point, so the
  // distances agree to that.
  const Polygon u = u_shape();
  std::vector<Point> samples;
  const auto& v = u.vertices_m;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point a = v[i], b = v[(i + 1) % v.size()];
    const int n = static_cast<int>(std::ceil((b - a).norm() / 1e-4));
    for (int k = 0; k < n; ++k) samples.push_back(a + (b - a) * (double(k) / n));
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-1.0, 4.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Point p(coord(rng), coord(rng));
    double best = INFINITY;
    for (const Point& s : samples) best = std::min(best, (s - p).norm());
    const SurfacePoint s = nearest_surface_point(u, p);
    EXPECT_NEAR(std::abs(s.signed_distance_m), best, 5e-5) << p.transpose();
    EXPECT_NEAR((s.point_m - p).norm(), std::abs(s.signed_distance_m), 1e-12);
  }
  EXPECT_LT(nearest_surface_point(u, {0.25, 1.5}).signed_distance_m, 0.0);  // in the U's back
  EXPECT_GT(nearest_surface_point(u, {2.0, 1.5}).signed_distance_m, 0.0);   // in its mouth
}

TEST(RayHit, ClosedFormsOfABox) {
  const Polygon box = box_polygon({2, 0}, 2.0, 1.0, 0.0);  // x in [1, 3], y in [-0.5, 0.5]
  EXPECT_NEAR(*ray_hit_m(box, {0, 0}, {1, 0}, 10.0), 1.0, 1e-15);
  // 45 degrees from (0, -1.5): at x = 1 the ray is at y = -0.5, the corner,
  // after sqrt(2) m.
  EXPECT_NEAR(*ray_hit_m(box, {0, -1.5}, Point(1, 1).normalized(), 10.0), std::sqrt(2.0), 1e-15);
  EXPECT_EQ(ray_hit_m(box, {0, 0}, {1, 0}, 0.5), std::nullopt);   // out of range
  EXPECT_EQ(ray_hit_m(box, {0, 0}, {-1, 0}, 10.0), std::nullopt);  // facing away
  EXPECT_EQ(ray_hit_m(box, {2, 0}, {1, 0}, 10.0), 0.0);            // inside
}

// ---- against Bullet -------------------------------------------------------

// The extruded polygon as a Bullet convex hull, z in [0, 1] m, no margin so
// that its surface is the polygon's.
std::unique_ptr<btConvexHullShape> prism(const Polygon& p) {
  auto hull = std::make_unique<btConvexHullShape>();
  for (const Point& q : p.vertices_m)
    for (double z : {0.0, 1.0}) hull->addPoint(btVector3(q.x(), q.y(), z), false);
  hull->recalcLocalAabb();
  hull->setMargin(0.0);
  return hull;
}

// Bullet's signed distance between two convex shapes: GJK when apart, EPA's
// penetration depth (negative) when they overlap.
double bullet_distance_m(const btConvexShape& a, const btConvexShape& b) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(&a, &b, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA.setIdentity();
  input.m_transformB.setIdentity();
  btPointCollector result;
  gjk.getClosestPoints(input, result, nullptr);
  EXPECT_TRUE(result.m_hasResult);
  return result.m_distance;
}

const Footprint kFootprint{-0.35, 0.55, 0.2};  // the default robot's, to the centimetre

TEST(FootprintClearance, ConvexDecompositionAgainstBulletGjk) {
  // The U decomposed into convex prisms; the footprint's distance to the
  // union is the least over the pieces. Bullet's GJK on the prisms gives the
  // same when they are apart. GJK stops when an iteration improves the squared
  // distance by less than 1e-6 of it, which could leave about 1e-6 m on
  // these sizes, hence the bound; measured, the worst of the 300 poses
  // differs by 5.6e-16 m.
  const Polygon u = u_shape();
  const std::vector<Polygon> pieces = convex_decomposition(u);
  std::vector<std::unique_ptr<btConvexHullShape>> hulls;
  for (const Polygon& piece : pieces) hulls.push_back(prism(piece));
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-2.0, 5.0), heading(-std::numbers::pi, std::numbers::pi);
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Point position(coord(rng), coord(rng));
    const double theta = heading(rng);
    const double ours = footprint_clearance_m(kFootprint, position, theta, u);
    const auto body = prism(placed_footprint(kFootprint, position, theta));
    double engine = INFINITY;
    for (const auto& hull : hulls) engine = std::min(engine, bullet_distance_m(*body, *hull));
    if (ours > 0.0) {
      ++apart;
      EXPECT_NEAR(ours, engine, 1e-6) << position.transpose() << " " << theta;
    } else {
      ++overlapping;
      // Overlap depths are defined differently (deepest vertex here, EPA's
      // least separating translation there): only the verdict must agree.
      EXPECT_LE(engine, 1e-6) << position.transpose() << " " << theta;
    }
  }
  EXPECT_GT(apart, 50);
  EXPECT_GT(overlapping, 20);
}

TEST(FootprintClearance, CircleFormulaMatchesAFinePolygon) {
  // A circle as a regular 4096-gon circumscribing it: its edges lie at most
  // r (1/cos(pi/n) - 1) = 1.2e-7 m outside the circle for r = 0.4 m.
  const Circle c{{2.0, 1.0}, 0.4};
  std::vector<Point> v;
  const int n = 4096;
  const double R = c.radius_m / std::cos(std::numbers::pi / n);
  for (int k = 0; k < n; ++k)
    v.push_back(c.center_m + R * Point(std::cos(2 * std::numbers::pi * k / n), std::sin(2 * std::numbers::pi * k / n)));
  const Polygon poly = make_polygon(v);
  for (double x : {-1.0, 0.5, 1.2}) {
    const double theta = 0.3 * x;
    const double closed = footprint_clearance_m(kFootprint, {x, 0.2}, theta, c);
    ASSERT_GT(closed, 0.0);
    EXPECT_NEAR(footprint_clearance_m(kFootprint, {x, 0.2}, theta, poly), closed, 2e-7);
  }
}

TEST(ConvexDecomposition, PiecesAreConvexAndTileThePolygon) {
  std::mt19937_64 rng(3);
  // Star polygons of 5-12 points with random radii: simple, non-convex.
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 5 + trial % 8;
    std::uniform_real_distribution<double> radius(0.3, 2.0);
    std::vector<Point> v;
    for (int k = 0; k < 2 * n; ++k) {
      const double r = (k % 2 == 0 ? 2.0 : 0.2) + 0.1 * radius(rng);
      const double a = std::numbers::pi * k / n;
      v.push_back({r * std::cos(a), r * std::sin(a)});
    }
    ASSERT_EQ(polygon_defect(v), std::nullopt);
    const Polygon star = make_polygon(v);
    const auto pieces = convex_decomposition(star);
    double area = 0.0;
    for (const Polygon& piece : pieces) {
      EXPECT_TRUE(is_convex(piece));
      const double a = signed_area_m2(piece.vertices_m);
      EXPECT_GT(a, 0.0);
      area += a;
      // Each piece's centroid lies in the polygon.
      Point centroid = Point::Zero();
      for (const Point& q : piece.vertices_m) centroid += q;
      EXPECT_TRUE(contains(star, centroid / double(piece.vertices_m.size())));
    }
    // Pieces within the polygon whose areas sum to its area do not overlap.
    EXPECT_NEAR(area, signed_area_m2(star.vertices_m), 1e-12);
    // Hertel–Mehlhorn's bound: every diagonal left is essential at one of
    // its reflex ends, and a reflex vertex has at most two essential ones,
    // so at most 2r + 1 pieces for r reflex vertices (here r = n).
    EXPECT_LE(pieces.size(), star.vertices_m.size() - 2);  // never more than the triangulation
    EXPECT_LE(pieces.size(), static_cast<std::size_t>(2 * n + 1));
  }
  const auto u = convex_decomposition(u_shape());
  EXPECT_EQ(u.size(), 3u);  // back and two arms
  const Polygon square = make_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(convex_decomposition(square).size(), 1u);
}

}  // namespace
}  // namespace trike::geometry
