#pragma once
// The raycast sensor's view of the scene: every obstacle as the Bullet
// collision object the Bullet world gives it (a btCylinderShapeZ for a
// circle; for boxes, polygons and walls the triangle mesh of its extruded
// outline, extruded_polygon.hpp), static, and a ray caster over them. The
// same caster serves every plant, so that the thesis, exact and Bullet plants
// can be run with the same sensor.
//
// The cheapest honest path through Bullet: a ray is tested against each
// obstacle's 2-D bounding box first (a slab test on the ray's segment), and
// only the obstacles it can reach are cast with
// btCollisionWorld::rayTestSingle, Bullet's own ray-versus-shape query,
// without the broadphase of a whole btCollisionWorld::rayTest. The ring's
// convention that a ray starting inside an obstacle hits it at 0 is kept by a
// 2-D containment test (Bullet reports no hit from inside).

#include <memory>
#include <optional>
#include <vector>

#include <btBulletCollisionCommon.h>

#include "bullet_world/extruded_polygon.hpp"
#include "bullet_world/range_ring.hpp"
#include "geometry/obstacle_geometry.hpp"
#include "model/obstacle.hpp"

namespace trike {

class ObstacleRayWorld : public RayCaster {
 public:
  // height_m <= 0 takes default_height_m. Throws InputError on an invalid
  // shape.
  ObstacleRayWorld(const std::vector<Obstacle>& obstacles, double default_height_m);
  ~ObstacleRayWorld() override;
  ObstacleRayWorld(const ObstacleRayWorld&) = delete;
  ObstacleRayWorld& operator=(const ObstacleRayWorld&) = delete;

  std::optional<RayHit> cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                             double max_range_m) const override;

 private:
  struct Target {
    Vec2 bound_lo_m, bound_hi_m;  // the outline's 2-D bounding box
    double height_m = 0.0;
    geometry::PlanarObstacle shape;
    std::unique_ptr<btCylinderShapeZ> cylinder;
    std::unique_ptr<ExtrudedPolygon> extruded;
    std::unique_ptr<btCollisionObject> object;
  };
  std::vector<Target> targets_;
};

}  // namespace trike
