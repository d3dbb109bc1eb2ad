#include "export/tricycle_bodies.hpp"

#include "scene/input_error.hpp"

namespace trike {

TricycleBodies tricycle_bodies(const Scene& scene) {
  const TricycleParams& p = scene.robot;
  const std::string where = scene.source_path.empty() ? "scene " + scene.name : scene.source_path;
  const auto problems = p.validate();
  if (!problems.empty()) throw InputError(where + ": robot: " + problems.front());
  if (!(scene.bullet.cm_height_m > 0.0)) throw InputError(where + ": bullet.cm_height_m: must be positive");

  TricycleBodies t;
  const double h = scene.bullet.cm_height_m;
  const double m = p.frame_mass_kg, b = p.wheelbase_m, l = p.track_width_m, c = p.rear_axle_to_cm_m;
  const double hb = kExportFrameBoxHeight_m;
  t.cm_height_m = h;
  t.frame.mass_kg = m;
  t.frame.principal_kgm2 = {m * (l * l + hb * hb) / 12.0, m * (b * b + hb * hb) / 12.0, p.I_cm()};
  t.frame_box_size_m = {b, l, hb};
  t.frame_box_centre_m = {0.5 * b - c, 0.0, 0.0};  // rear axle to front wheel

  t.fork.mass_kg = kExportForkMass_kg;
  t.fork.principal_kgm2 = Eigen::Vector3d::Constant(kExportForkInertia_kgm2);
  t.steering_pivot_m = {p.cm_to_front_m(), 0.0, p.front_wheel_radius_m - h};

  t.front.link_name = "front_wheel";
  t.front.joint_name = "front_axle";
  t.front.joint_origin_m = Eigen::Vector3d::Zero();
  t.front.radius_m = p.front_wheel_radius_m;
  t.front.inertia.mass_kg = p.front_wheel_mass_kg;
  t.front.inertia.principal_kgm2 = {p.J_w1(), p.I_w1(), p.J_w1()};

  const Eigen::Vector3d rear_inertia(0.5 * p.I_w2(), p.I_w2(), 0.5 * p.I_w2());
  for (int side = 0; side < 2; ++side) {
    WheelBody& w = side == 0 ? t.rear_2 : t.rear_3;
    const char* n = side == 0 ? "2" : "3";
    w.link_name = std::string("rear_wheel_") + n;
    w.joint_name = std::string("rear_axle_") + n;
    w.joint_origin_m = {-c, side == 0 ? +p.half_track_m() : -p.half_track_m(), p.rear_wheel_radius_m - h};
    w.radius_m = p.rear_wheel_radius_m;
    w.inertia.mass_kg = p.rear_wheel_mass_kg;
    w.inertia.principal_kgm2 = rear_inertia;
  }
  t.wheel_collider = scene.bullet.wheel_shape;
  t.friction = scene.bullet.friction;
  return t;
}

double obstacle_height_m(const Scene& scene, const Obstacle& obstacle) {
  return obstacle.height_m > 0.0 ? obstacle.height_m : scene.bullet.obstacle_height_m;
}

}  // namespace trike
