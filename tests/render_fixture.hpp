#pragma once
// Synthetic recorded runs for the renderer's tests and benchmarks: a run
// directory in the format the runner writes (trajectory.csv with the shared
// columns, summary.json with the scene), from a pose given as a function of
// time. Closed forms only, so that every expected pixel can be worked out.

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace trike::render_fixture {

struct Disc {
  double x_m, y_m, radius_m, height_m = 0.5;
};

// A box, polygon or wall as summary.json carries it: its outline, any winding.
struct Outline {
  std::string shape;  // "box", "polygon", "wall"
  std::vector<std::array<double, 2>> vertices_m;
  double height_m = 0.5;
};

struct SyntheticScene {
  std::string name = "synthetic";
  double start_x_m = 1, start_y_m = 1, start_heading_deg = 0;
  double goal_x_m = 9, goal_y_m = 1;
  double influence_radius_m = 0.8;
  std::vector<Disc> obstacles;
  std::vector<Outline> outlines;  // after the discs; never sensed
  nlohmann::json robot = nullptr;  // scene.robot ([robot] names); null: omitted, as older summaries do
  double sensor_range_m = 0;  // > 0: sensed_* columns hold the closest obstacle point within range
};

struct SyntheticPose {
  double x_m, y_m, heading_rad, steer_rad, speed_mps;
};

inline void write_synthetic_run(const std::filesystem::path& dir, const SyntheticScene& scene,
                                const std::string& plant, double duration_s, double dt_s,
                                const std::function<SyntheticPose(double t_s)>& pose) {
  std::filesystem::create_directories(dir);
  std::ofstream csv(dir / "trajectory.csv");
  csv << "t_s,x_m,y_m,heading_rad,steer_rad,steer_cmd_rad,v_x_mps,v_y_mps,yaw_rate_radps,"
         "omega1_radps,omega2_radps,omega3_radps,drive_torque_Nm,clearance_m,Fx1_N,Fy1_N,Fx2_N,Fy2_N,Fx3_N,"
         "Fy3_N,Gx1_N,Gy1_N,Gx2_N,Gy2_N,Gx3_N,Gy3_N,accel_cmd_x_mps2,accel_cmd_y_mps2,sensed_x_m,sensed_y_m,"
         "sensed_range_m\n";
  csv.precision(10);
  const long rows = std::lround(duration_s / dt_s);
  for (long i = 0; i <= rows; ++i) {
    const double t = i * dt_s;
    const SyntheticPose p = pose(t);
    // Wheel rates of rolling without slip: front r_w1 = 0.07 m, rear r_w2 = 0.1 m.
    csv << t << ',' << p.x_m << ',' << p.y_m << ',' << p.heading_rad << ',' << p.steer_rad << ',' << p.steer_rad
        << ',' << p.speed_mps * std::cos(p.heading_rad) << ',' << p.speed_mps * std::sin(p.heading_rad) << ",0,"
        << p.speed_mps / 0.07 << ',' << p.speed_mps / 0.1 << ',' << p.speed_mps / 0.1 << ",0,1";
    for (int k = 0; k < 14; ++k) csv << ",0";
    double best = scene.sensor_range_m;
    double sx = 0, sy = 0;
    bool sensed = false;
    for (const Disc& d : scene.obstacles) {
      const double dist = std::hypot(p.x_m - d.x_m, p.y_m - d.y_m);
      if (dist - d.radius_m < best) {
        best = dist - d.radius_m;
        sx = d.x_m + d.radius_m * (p.x_m - d.x_m) / dist;
        sy = d.y_m + d.radius_m * (p.y_m - d.y_m) / dist;
        sensed = true;
      }
    }
    if (sensed)
      csv << ',' << sx << ',' << sy << ',' << best << '\n';
    else
      csv << ",,,\n";
  }
  nlohmann::json obstacles = nlohmann::json::array();
  for (const Disc& d : scene.obstacles)
    obstacles.push_back({{"center_m", {d.x_m, d.y_m}}, {"radius_m", d.radius_m}, {"height_m", d.height_m}});
  for (const Outline& o : scene.outlines) {
    nlohmann::json outline = nlohmann::json::array();
    for (const auto& v : o.vertices_m) outline.push_back({v[0], v[1]});
    obstacles.push_back({{"shape", o.shape}, {"outline_m", outline}, {"height_m", o.height_m}});
  }
  nlohmann::json summary = {
      {"plant", plant},
      {"scene",
       {{"name", scene.name},
        {"source", ""},
        {"start_position_m", {scene.start_x_m, scene.start_y_m}},
        {"start_heading_deg", scene.start_heading_deg},
        {"goal_position_m", {scene.goal_x_m, scene.goal_y_m}},
        {"goal_tolerance_m", 0.1},
        {"influence_radius_m", scene.influence_radius_m},
        {"obstacles", obstacles}}},
      {"outcome", "reached"},
      {"reason", nullptr},
      {"reach_time_s", duration_s},
      {"steps", rows},
      {"duration_s", duration_s},
      {"control_period_s", dt_s},
      {"settings", {{"sensor", {{"rays", 24}, {"range_m", scene.sensor_range_m}}}}}};
  if (!scene.robot.is_null()) summary["scene"]["robot"] = scene.robot;
  std::ofstream(dir / "summary.json") << summary.dump(2) << '\n';
}

// A straight drive from (x0, y) to (x1, y) at constant speed, heading +T.
inline std::function<SyntheticPose(double)> straight_line(double x0_m, double x1_m, double y_m, double duration_s) {
  const double v = (x1_m - x0_m) / duration_s;
  return [=](double t) { return SyntheticPose{x0_m + v * t, y_m, 0.0, 0.0, v}; };
}

// A lap of a circle of radius R about (cx, cy), counter-clockwise, steered at
// delta = atan(b / R) as a tricycle with wheelbase b = 0.4 m would be.
inline std::function<SyntheticPose(double)> circle_lap(double cx, double cy, double radius_m, double duration_s) {
  const double w = 2 * M_PI / duration_s;
  return [=](double t) {
    const double a = w * t;
    return SyntheticPose{cx + radius_m * std::cos(a), cy + radius_m * std::sin(a), a + M_PI / 2,
                         std::atan(0.4 / radius_m), w * radius_m};
  };
}

}  // namespace trike::render_fixture
