#pragma once
// A planar obstacle shape extruded from the ground z = 0 to its height, as the
// two Bullet shapes the world needs of it:
//   contact  a compound of convex prisms, one per piece of the polygon's convex
//            decomposition (src/geometry), no margin, for the robot's colliders;
//   rays     a triangle mesh of its side walls and top (each convex piece's top
//            fanned into triangles), for rayTest: Bullet intersects rays with
//            triangles exactly, where its ray casts against convex hulls stop
//            at GJK's tolerance.
// The polygon's vertices are in the world frame, so both shapes sit at the
// identity transform.

#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "geometry/planar_shapes.hpp"

namespace trike {

class ExtrudedPolygon {
 public:
  ExtrudedPolygon(const geometry::Polygon& polygon, double height_m);
  ExtrudedPolygon(const ExtrudedPolygon&) = delete;
  ExtrudedPolygon& operator=(const ExtrudedPolygon&) = delete;

  btCompoundShape* contact_shape() { return &contact_; }
  btBvhTriangleMeshShape* ray_shape() { return ray_shape_.get(); }
  std::size_t convex_piece_count() const { return pieces_.size(); }

 private:
  std::vector<std::unique_ptr<btConvexHullShape>> pieces_;
  btCompoundShape contact_;
  btTriangleMesh triangles_;
  std::unique_ptr<btBvhTriangleMeshShape> ray_shape_;
};

}  // namespace trike
