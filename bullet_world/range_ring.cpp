#include "bullet_world/range_ring.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bullet_world/obstacle_ray_world.hpp"
#include "model/input_error.hpp"

namespace trike {

std::optional<double> ray_vertical_cylinder(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                            double max_range_m, const VerticalCylinder& cyl) {
  const Vec2 p = origin_m.head<2>() - cyl.center_m;  // origin relative to the axis
  const Vec2 q = dir.head<2>();
  const double R = cyl.radius_m, H = cyl.height_m;
  const double c = p.squaredNorm() - R * R;  // < 0: origin inside the infinite cylinder
  if (c <= 0.0 && origin_m.z() >= 0.0 && origin_m.z() <= H) return 0.0;

  std::optional<double> best;
  auto consider = [&](double t) {
    if (t >= 0.0 && t <= max_range_m && (!best || t < *best)) best = t;
  };
  // Side: |p + t q|^2 = R^2, i.e. a t^2 + 2 b t + c = 0. The entry root is
  // written as c / (-b + sqrt(b^2 - a c)), which avoids cancellation.
  const double a = q.squaredNorm(), b = p.dot(q);
  if (c > 0.0 && b < 0.0 && a > 0.0) {
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double t = c / (-b + std::sqrt(disc));
      const double z = origin_m.z() + t * dir.z();
      if (z >= 0.0 && z <= H) consider(t);
    }
  }
  // Top cap z = H, reached from above.
  if (origin_m.z() > H && dir.z() < 0.0) {
    const double t = (H - origin_m.z()) / dir.z();
    if ((p + t * q).squaredNorm() <= R * R) consider(t);
  }
  return best;
}

std::optional<RayHit> CylinderRayCaster::cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                              double max_range_m) const {
  std::optional<RayHit> best;
  for (size_t i = 0; i < cylinders_.size(); ++i) {
    const auto t = ray_vertical_cylinder(origin_m, dir, max_range_m, cylinders_[i]);
    if (t && (!best || *t < best->distance_m)) best = RayHit{*t, origin_m + *t * dir, static_cast<int>(i)};
  }
  return best;
}

std::vector<VerticalCylinder> scene_cylinders(const std::vector<Obstacle>& obstacles, double default_height_m) {
  std::vector<VerticalCylinder> out;
  out.reserve(obstacles.size());
  for (const Obstacle& o : obstacles)
    out.push_back({o.center_m, o.radius_m, o.height_m > 0.0 ? o.height_m : default_height_m});
  return out;
}

std::optional<RayHit> BulletRayCaster::cast(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& dir,
                                            double max_range_m) const {
  const Eigen::Vector3d end = origin_m + max_range_m * dir;
  const btVector3 from(origin_m.x(), origin_m.y(), origin_m.z()), to(end.x(), end.y(), end.z());
  btCollisionWorld::ClosestRayResultCallback result(from, to);
  result.m_collisionFilterGroup = collision_group::range_ray;
  result.m_collisionFilterMask = collision_group::range_ray_mask;
  world_.dynamics().rayTest(from, to, result);
  if (!result.hasHit()) return std::nullopt;
  const double t = result.m_closestHitFraction * max_range_m;
  return RayHit{t, origin_m + t * dir, result.m_collisionObject->getUserIndex()};
}

RangeRing::RangeRing(std::shared_ptr<const RayCaster> caster, const RangeRingSettings& settings)
    : caster_(std::move(caster)), settings_(settings), rng_(settings.seed) {
  if (settings.rays < 1) throw InputError("sensor.rays: must be at least 1");
  if (!(settings.range_m > 0.0)) throw InputError("sensor.range_m: must be positive");
  if (!(settings.noise_std_m >= 0.0)) throw InputError("sensor.noise_std_m: must be non-negative");
  if (!(settings.beam_width_deg >= 0.0 && settings.beam_width_deg <= 360.0 / settings.rays))
    throw InputError("sensor.beam_width_deg: must lie in [0, 360 / rays]");
  if (settings.beam_rays < 1 || settings.beam_rays % 2 == 0)
    throw InputError("sensor.beam_rays: must be an odd integer >= 1");
  if (!(settings.dropout_probability >= 0.0 && settings.dropout_probability < 1.0))
    throw InputError("sensor.dropout_probability: must lie in [0, 1)");
}

std::vector<SensedPoint> RangeRing::sense(const PlanarState& state) {
  const Eigen::Vector3d origin(state.position_m.x(), state.position_m.y(), settings_.sensor_height_m);
  closest_.clear();
  const double step_rad = 2.0 * std::numbers::pi / settings_.rays;
  const double beam_width_rad = settings_.beam_width_deg * std::numbers::pi / 180.0;
  for (int k = 0; k < settings_.rays; ++k) {
    const double angle = state.heading_rad + k * step_rad;
    Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0.0);
    auto hit = caster_->cast(origin, dir, settings_.range_m);
    // The cone's other sub-rays; the centre ray above is cast exactly as a
    // ring without a cone casts it, so beam_rays = 1 changes nothing.
    const int half = settings_.beam_rays / 2;
    for (int j = -half; j <= half && half > 0; ++j) {
      if (j == 0) continue;
      const double sub_angle = angle + j * (beam_width_rad / (settings_.beam_rays - 1));
      const Eigen::Vector3d sub_dir(std::cos(sub_angle), std::sin(sub_angle), 0.0);
      auto sub_hit = caster_->cast(origin, sub_dir, settings_.range_m);
      if (sub_hit && (!hit || sub_hit->distance_m < hit->distance_m)) {
        hit = sub_hit;
        dir = sub_dir;
      }
    }
    if (!hit) continue;
    if (settings_.noise_std_m > 0.0) {
      hit->distance_m = std::clamp(hit->distance_m + settings_.noise_std_m * noise_(rng_), 0.0, settings_.range_m);
      hit->point_m = origin + hit->distance_m * dir;
    }
    if (settings_.dropout_probability > 0.0 && dropout_(rng_) < settings_.dropout_probability) continue;
    const size_t i = static_cast<size_t>(hit->obstacle_index);
    if (closest_.size() <= i) closest_.resize(i + 1);
    if (!closest_[i] || hit->distance_m < closest_[i]->distance_m) closest_[i] = hit;
  }
  std::vector<SensedPoint> out;
  for (const auto& hit : closest_)
    if (hit) out.push_back({hit->point_m.head<2>(), hit->distance_m, hit->obstacle_index});
  return out;
}

std::unique_ptr<ObstacleSensor> make_raycast_sensor(const std::vector<Obstacle>& obstacles, double default_height_m,
                                                    const RangeRingSettings& settings) {
  auto caster = std::make_shared<const ObstacleRayWorld>(obstacles, default_height_m);
  return std::make_unique<RangeRing>(std::move(caster), settings);
}

nlohmann::json raycast_sensor_settings_json(const RangeRingSettings& s) {
  return {{"kind", "raycast"},
          {"caster", "Bullet rayTestSingle per obstacle after a 2-D bounding-box test (cylinders, extruded-outline triangle meshes)"},
          {"rays", s.rays},
          {"range_m", s.range_m},
          {"noise_std_m", s.noise_std_m},
          {"beam_width_deg", s.beam_width_deg},
          {"beam_rays", s.beam_rays},
          {"dropout_probability", s.dropout_probability},
          {"seed", s.seed},
          {"sensor_height_m", s.sensor_height_m}};
}

}  // namespace trike
