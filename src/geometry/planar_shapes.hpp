#pragma once
// Planar obstacle shapes and the queries trike asks of them: validation, the
// nearest surface point (repulsion and the `exact` sensor), the signed
// distance from the robot's rectangular footprint (clearance, "collided"),
// and a decomposition of a simple polygon into convex pieces (the Bullet
// world builds one convex prism per piece). Every obstacle is an extruded
// planar shape, so all of this is 2-D. Units: metres, radians.
//
// Each closed form here is held against Bullet's own collision queries in
// tests/geometry_test.cpp (GJK closest points on the extruded shapes).

#include <optional>
#include <string>
#include <vector>

#include "model/planar_state.hpp"

namespace trike::geometry {

using Point = Vec2;  // world or body frame, m

struct Circle {
  Point center_m{0.0, 0.0};
  double radius_m = 0.0;
};

// A simple polygon (no two edges cross, no repeated vertex), stored
// counter-clockwise whatever the winding it was given in.
struct Polygon {
  std::vector<Point> vertices_m;
};

// Why these vertices do not make a simple polygon of positive area, or
// nullopt when they do. Checks, in this order: a non-finite coordinate, fewer
// than 3 vertices, two equal vertices, two edges that cross or touch other
// than at their shared vertex, zero area (a simple polygon has positive area,
// so the last is a guard against round-off: degenerate vertex lists fail the
// intersection test first). The message names the vertices or
// edges by index, e.g. "edges 0 and 2 intersect".
std::optional<std::string> polygon_defect(const std::vector<Point>& vertices_m);

// The signed area, > 0 counter-clockwise (shoelace formula), m^2.
double signed_area_m2(const std::vector<Point>& vertices_m);

// The polygon, reordered counter-clockwise. Precondition: !polygon_defect().
Polygon make_polygon(std::vector<Point> vertices_m);

// A rectangle of the given length (along its yaw) and width, centred.
Polygon box_polygon(const Point& center_m, double length_m, double width_m, double yaw_rad);

// A wall: the rectangle of the given thickness whose centre line runs from
// `from_m` to `to_m`. Precondition: from_m != to_m, thickness_m > 0.
Polygon wall_polygon(const Point& from_m, const Point& to_m, double thickness_m);

bool contains(const Polygon& polygon, const Point& point_m);  // boundary counts as inside

// The point of the shape's boundary nearest to `point_m`, and the signed
// distance to it: > 0 outside, < 0 inside, 0 on the boundary.
struct SurfacePoint {
  Point point_m{0.0, 0.0};
  double signed_distance_m = 0.0;
};
SurfacePoint nearest_surface_point(const Circle& circle, const Point& point_m);
SurfacePoint nearest_surface_point(const Polygon& polygon, const Point& point_m);

// The robot's footprint: a rectangle in the body frame, x in
// [rear_x_m, front_x_m], y in [-half_width_m, half_width_m], placed at a CM
// position and heading.
struct Footprint {
  double rear_x_m = 0.0;
  double front_x_m = 0.0;
  double half_width_m = 0.0;
};
Polygon placed_footprint(const Footprint& footprint, const Point& position_m, double heading_rad);

// Signed distance from the shape to the placed footprint: the gap when they
// are apart (> 0); when they touch or overlap (<= 0), minus the depth of the
// deepest vertex of either inside the other (0 when only edges cross). For a
// circle this is the existing closed form: the distance from the centre to
// the rectangle minus the radius, or minus the radius with the centre inside.
double footprint_clearance_m(const Footprint& footprint, const Point& position_m, double heading_rad,
                             const Circle& circle);
double footprint_clearance_m(const Footprint& footprint, const Point& position_m, double heading_rad,
                             const Polygon& polygon);

// Convex pieces whose union is the polygon and whose interiors are disjoint:
// an ear-clipping triangulation, then Hertel–Mehlhorn merging (remove a
// diagonal whenever both pieces it separates stay convex), which gives at most
// four times the minimum number of convex pieces. A convex polygon comes back
// as itself. Each piece is counter-clockwise.
std::vector<Polygon> convex_decomposition(const Polygon& polygon);

bool is_convex(const Polygon& polygon);

// The first boundary crossing of the ray origin + t dir (dir a unit vector),
// 0 <= t <= max_range_m: t itself, 0 when the origin is inside or on the
// boundary, nothing when the ray misses. Exact up to round-off (edge by edge).
std::optional<double> ray_hit_m(const Polygon& polygon, const Point& origin_m, const Point& dir, double max_range_m);

}  // namespace trike::geometry
