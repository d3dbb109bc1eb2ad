#include "geometry/obstacle_geometry.hpp"

#include <cmath>
#include <numbers>

namespace trike::geometry {
namespace {
bool positive(double v) { return std::isfinite(v) && v > 0.0; }
std::string number(double v) {
  std::string s = std::to_string(v);
  return std::isfinite(v) ? s : (std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf"));
}
}  // namespace

std::optional<ShapeDefect> obstacle_defect(const Obstacle& o) {
  switch (o.shape) {
    case ObstacleKind::Circle:
      if (!o.center_m.allFinite()) return ShapeDefect{".center_m", "expected finite coordinates"};
      if (!positive(o.radius_m)) return ShapeDefect{".radius_m", "expected a radius > 0, got " + number(o.radius_m)};
      return std::nullopt;
    case ObstacleKind::Box:
      if (!o.center_m.allFinite()) return ShapeDefect{".center_m", "expected finite coordinates"};
      if (!positive(o.length_m) || !positive(o.width_m))
        return ShapeDefect{".size_m", "expected [length, width] both > 0, got [" + number(o.length_m) + ", " +
                                          number(o.width_m) + "]"};
      if (!std::isfinite(o.yaw_deg)) return ShapeDefect{".yaw_deg", "expected a finite angle"};
      return std::nullopt;
    case ObstacleKind::Polygon:
      if (auto m = polygon_defect(o.vertices_m)) return ShapeDefect{".vertices_m", *m};
      return std::nullopt;
    case ObstacleKind::Wall:
      if (!o.from_m.allFinite()) return ShapeDefect{".from_m", "expected finite coordinates"};
      if (!o.to_m.allFinite()) return ShapeDefect{".to_m", "expected finite coordinates"};
      if (o.from_m == o.to_m) return ShapeDefect{".to_m", "expected a point other than from_m (a wall has a length)"};
      if (!positive(o.thickness_m))
        return ShapeDefect{".thickness_m", "expected a thickness > 0, got " + number(o.thickness_m)};
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Polygon> obstacle_polygon(const Obstacle& o) {
  switch (o.shape) {
    case ObstacleKind::Circle: return std::nullopt;
    case ObstacleKind::Box: return box_polygon(o.center_m, o.length_m, o.width_m, o.yaw_deg * std::numbers::pi / 180.0);
    case ObstacleKind::Polygon: return make_polygon(o.vertices_m);
    case ObstacleKind::Wall: return wall_polygon(o.from_m, o.to_m, o.thickness_m);
  }
  return std::nullopt;
}

PlanarObstacle planar_obstacle(const Obstacle& o) {
  PlanarObstacle p;
  if (o.shape == ObstacleKind::Circle)
    p.circle = Circle{o.center_m, o.radius_m};
  else
    p.polygon = obstacle_polygon(o);
  return p;
}

SurfacePoint nearest_surface_point(const PlanarObstacle& shape, const Point& point_m) {
  return shape.circle ? nearest_surface_point(*shape.circle, point_m) : nearest_surface_point(*shape.polygon, point_m);
}

double footprint_clearance_m(const Footprint& f, const Point& position_m, double heading_rad,
                             const PlanarObstacle& shape) {
  return shape.circle ? footprint_clearance_m(f, position_m, heading_rad, *shape.circle)
                      : footprint_clearance_m(f, position_m, heading_rad, *shape.polygon);
}

}  // namespace trike::geometry
