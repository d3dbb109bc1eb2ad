#pragma once
// The scene's obstacles (model/obstacle.hpp) as planar shapes: every shape but
// the circle is a polygon here, and the queries of planar_shapes.hpp answer
// for any obstacle. The circle keeps its closed forms, so circle scenes give
// the same doubles as before shapes existed.

#include <optional>
#include <string>

#include "geometry/planar_shapes.hpp"
#include "model/obstacle.hpp"

namespace trike::geometry {

// Why this obstacle's shape is not a valid one, as {key suffix, message}
// (e.g. {".vertices_m", "edges 0 and 2 intersect"}), or nullopt. Checks the
// fields its shape uses: finite numbers, positive sizes, and for a polygon
// polygon_defect(). Heights are the caller's to check.
struct ShapeDefect {
  std::string key_suffix;
  std::string message;
};
std::optional<ShapeDefect> obstacle_defect(const Obstacle& obstacle);

// The obstacle's outline, counter-clockwise; nullopt for a circle.
// Precondition: !obstacle_defect(obstacle).
std::optional<Polygon> obstacle_polygon(const Obstacle& obstacle);

// A shape ready for queries: the circle, or the polygon built once.
struct PlanarObstacle {
  std::optional<Circle> circle;
  std::optional<Polygon> polygon;
};
PlanarObstacle planar_obstacle(const Obstacle& obstacle);

SurfacePoint nearest_surface_point(const PlanarObstacle& shape, const Point& point_m);
double footprint_clearance_m(const Footprint& footprint, const Point& position_m, double heading_rad,
                             const PlanarObstacle& shape);

}  // namespace trike::geometry
