#include "bullet_world/extruded_polygon.hpp"

namespace trike {

ExtrudedPolygon::ExtrudedPolygon(const geometry::Polygon& polygon, double height_m) : contact_(false) {
  btTransform identity;
  identity.setIdentity();
  auto at = [](const geometry::Point& p, double z) { return btVector3(p.x(), p.y(), z); };
  for (const geometry::Polygon& piece : geometry::convex_decomposition(polygon)) {
    auto hull = std::make_unique<btConvexHullShape>();
    for (const geometry::Point& p : piece.vertices_m) {
      hull->addPoint(at(p, 0.0), false);
      hull->addPoint(at(p, height_m), false);
    }
    hull->recalcLocalAabb();
    hull->setMargin(0.0);  // the surface is the polygon's, not 4 cm beyond it
    contact_.addChildShape(identity, hull.get());
    // The top of this piece, fanned from its first vertex.
    const auto& v = piece.vertices_m;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
      triangles_.addTriangle(at(v[0], height_m), at(v[k], height_m), at(v[k + 1], height_m));
    pieces_.push_back(std::move(hull));
  }
  // Side walls: two triangles per edge of the outline (inner diagonals of the
  // decomposition are not walls).
  const auto& v = polygon.vertices_m;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const geometry::Point& a = v[i];
    const geometry::Point& b = v[(i + 1) % v.size()];
    triangles_.addTriangle(at(a, 0.0), at(b, 0.0), at(b, height_m));
    triangles_.addTriangle(at(a, 0.0), at(b, height_m), at(a, height_m));
  }
  ray_shape_ = std::make_unique<btBvhTriangleMeshShape>(&triangles_, true);
}

}  // namespace trike
