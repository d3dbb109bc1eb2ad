#include "recording/summary_json.hpp"

#include "geometry/obstacle_geometry.hpp"

namespace trike {

namespace {
nlohmann::json point(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }
template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
nlohmann::json range(const Range& r) { return nlohmann::json::array({r.lo, r.hi}); }
}  // namespace

nlohmann::json summary_json(const Scene& scene, const RunSummary& summary, const nlohmann::json& settings,
                            const std::optional<ExpectationCheck>& expectation) {
  nlohmann::json obstacles = nlohmann::json::array();
  for (const Obstacle& o : scene.obstacles) {
    if (o.shape == ObstacleKind::Circle) {
      obstacles.push_back({{"center_m", point(o.center_m)}, {"radius_m", o.radius_m}, {"height_m", o.height_m}});
      continue;
    }
    // Other shapes by their outline (counter-clockwise), whatever their key.
    nlohmann::json outline = nlohmann::json::array();
    const geometry::Polygon polygon = *geometry::obstacle_polygon(o);
    for (const Vec2& v : polygon.vertices_m) outline.push_back(point(v));
    const char* kind = o.shape == ObstacleKind::Box ? "box" : (o.shape == ObstacleKind::Polygon ? "polygon" : "wall");
    obstacles.push_back({{"shape", kind}, {"outline_m", outline}, {"height_m", o.height_m}});
  }

  // The robot as the scene set it, every parameter by its [robot] name
  // (negative inertias: derived), so that the views draw this robot.
  nlohmann::json robot = nlohmann::json::object();
  TricycleParams params = scene.robot;
  for (const std::string& name : tricycle_param_names()) robot[name] = *tricycle_param_field(params, name);

  nlohmann::json j;
  j["plant"] = summary.plant;
  j["scene"] = {{"name", scene.name},
                {"source", scene.source_path},
                {"start_position_m", point(scene.start_position_m)},
                {"start_heading_deg", scene.start_heading_deg},
                {"goal_position_m", point(scene.goal_position_m)},
                {"goal_tolerance_m", scene.goal_tolerance_m},
                {"influence_radius_m", scene.repulsion.influence_radius_m},
                {"obstacles", obstacles},
                {"robot", robot}};
  j["outcome"] = to_string(summary.outcome);
  j["reason"] = or_null(summary.reason);
  j["reach_time_s"] = or_null(summary.reach_time_s);
  j["min_clearance_m"] = or_null(summary.min_clearance_m);
  j["path_length_m"] = summary.path_length_m;
  j["final_position_error_m"] = summary.final_position_error_m;
  j["max_abs_drive_torque_Nm"] = summary.max_abs_drive_torque_Nm;
  j["steps"] = summary.steps;
  j["simulated_time_s"] = summary.simulated_time_s;
  j["infeasible_accel_rms_mps2"] = or_null(summary.infeasible_accel_rms_mps2);
  j["forward_speed_reversals"] = summary.forward_speed_reversals;
  j["stops"] = summary.stops;
  j["heading_turned_rad"] = summary.heading_turned_rad;
  j["drive_saturated_fraction"] = summary.drive_saturated_fraction;
  j["steer_saturated_fraction"] = summary.steer_saturated_fraction;
  if (scene.sensor.kind == SensorKind::Raycast) {
    // The ring's discretisation error against the true nearest points
    // (RunSummary); raycast runs only.
    j["sensed_point_error_rms_m"] = or_null(summary.sensed_point_error_rms_m);
    j["sensed_point_error_max_m"] = or_null(summary.sensed_point_error_max_m);
    j["sensed_range_error_rms_m"] = or_null(summary.sensed_range_error_rms_m);
    j["sensed_range_error_max_m"] = or_null(summary.sensed_range_error_max_m);
    j["sensed_point_pairs"] = summary.sensed_point_pairs;
    j["sensed_point_missed"] = summary.sensed_point_missed;
  }
  j["duration_s"] = scene.duration_s;
  j["control_period_s"] = scene.control_period_s;
  j["settings"] = settings;
  if (expectation) {
    nlohmann::json e = nlohmann::json::object();
    if (scene.expect.plant) e["plant"] = *scene.expect.plant;
    if (scene.expect.outcome) e["outcome"] = *scene.expect.outcome;
    if (scene.expect.reach_time_s) e["reach_time_s"] = range(*scene.expect.reach_time_s);
    if (scene.expect.min_clearance_m) e["min_clearance_m"] = range(*scene.expect.min_clearance_m);
    e["held"] = expectation->held;
    e["failures"] = expectation->failures;
    j["expect"] = e;
  }
  return j;
}

}  // namespace trike
