#include "bullet_world/obstacle_ray_world.hpp"

#include <algorithm>
#include <limits>

#include "model/input_error.hpp"

namespace trike {

ObstacleRayWorld::ObstacleRayWorld(const std::vector<Obstacle>& obstacles, double default_height_m) {
  targets_.reserve(obstacles.size());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    const std::string key = obstacle_key(obstacles, i);
    if (auto d = geometry::obstacle_defect(o)) throw InputError(key + d->key_suffix + ": " + d->message);
    Target t;
    t.height_m = o.height_m > 0.0 ? o.height_m : default_height_m;
    if (!(t.height_m > 0.0)) throw InputError(key + ".height_m: must be positive");
    t.shape = geometry::planar_obstacle(o);
    t.object = std::make_unique<btCollisionObject>();
    btTransform pose;
    pose.setIdentity();
    if (t.shape.circle) {
      const double r = t.shape.circle->radius_m;
      t.bound_lo_m = o.center_m - Vec2(r, r);
      t.bound_hi_m = o.center_m + Vec2(r, r);
      // As in BulletWorld: the cylinder's surface is at its half extents.
      t.cylinder = std::make_unique<btCylinderShapeZ>(btVector3(r, r, 0.5 * t.height_m));
      t.object->setCollisionShape(t.cylinder.get());
      pose.setOrigin(btVector3(o.center_m.x(), o.center_m.y(), 0.5 * t.height_m));
    } else {
      const auto& v = t.shape.polygon->vertices_m;
      t.bound_lo_m = t.bound_hi_m = v.front();
      for (const Vec2& p : v) {
        t.bound_lo_m = t.bound_lo_m.cwiseMin(p);
        t.bound_hi_m = t.bound_hi_m.cwiseMax(p);
      }
      t.extruded = std::make_unique<ExtrudedPolygon>(*t.shape.polygon, t.height_m);
      t.object->setCollisionShape(t.extruded->ray_shape());
    }
    t.object->setWorldTransform(pose);
    t.object->setUserIndex(static_cast<int>(i));
    targets_.push_back(std::move(t));
  }
}

ObstacleRayWorld::~ObstacleRayWorld() = default;

std::optional<RayHit> ObstacleRayWorld::cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                             double max_range_m) const {
  const Vec2 o = origin_m.head<2>(), d = dir.head<2>();
  const Eigen::Vector3d end = origin_m + max_range_m * dir;
  btTransform from, to;
  from.setIdentity();
  to.setIdentity();
  from.setOrigin(btVector3(origin_m.x(), origin_m.y(), origin_m.z()));
  to.setOrigin(btVector3(end.x(), end.y(), end.z()));
  std::optional<RayHit> best;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const Target& t = targets_[i];
    // 2-D slab test of the segment [0, max_range_m] (or the part of it not
    // beyond the best hit so far) against the bounding box.
    double t_lo = 0.0, t_hi = best ? best->distance_m : max_range_m;
    for (int axis = 0; axis < 2 && t_lo <= t_hi; ++axis) {
      if (d[axis] == 0.0) {
        if (o[axis] < t.bound_lo_m[axis] || o[axis] > t.bound_hi_m[axis]) t_hi = -1.0;
        continue;
      }
      double a = (t.bound_lo_m[axis] - o[axis]) / d[axis], b = (t.bound_hi_m[axis] - o[axis]) / d[axis];
      if (a > b) std::swap(a, b);
      t_lo = std::max(t_lo, a);
      t_hi = std::min(t_hi, b);
    }
    if (t_lo > t_hi) continue;
    const bool within_height = origin_m.z() >= 0.0 && origin_m.z() <= t.height_m;
    const bool inside =
        within_height && (t.shape.circle ? (o - t.shape.circle->center_m).norm() <= t.shape.circle->radius_m
                                         : geometry::contains(*t.shape.polygon, o));
    if (inside) {
      if (!best || best->distance_m > 0.0) best = RayHit{0.0, origin_m, static_cast<int>(i)};
      continue;
    }
    btCollisionWorld::ClosestRayResultCallback result(from.getOrigin(), to.getOrigin());
    btCollisionWorld::rayTestSingle(from, to, t.object.get(), t.object->getCollisionShape(),
                                    t.object->getWorldTransform(), result);
    if (!result.hasHit()) continue;
    const double distance_m = result.m_closestHitFraction * max_range_m;
    if (!best || distance_m < best->distance_m)
      best = RayHit{distance_m, origin_m + distance_m * dir, static_cast<int>(i)};
  }
  return best;
}

}  // namespace trike
