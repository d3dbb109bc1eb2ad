#include "recording/trajectory_csv.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "recording/text_format.hpp"

namespace trike {

const std::vector<std::string>& trajectory_fixed_columns() {
  static const std::vector<std::string> columns = {
      "t_s",          "x_m",          "y_m",           "heading_rad",      "steer_rad",        "steer_cmd_rad",
      "v_x_mps",      "v_y_mps",      "yaw_rate_radps", "omega1_radps",    "omega2_radps",     "omega3_radps",
      "drive_torque_Nm", "clearance_m", "Fx1_N",       "Fy1_N",            "Fx2_N",            "Fy2_N",
      "Fx3_N",        "Fy3_N",        "Gx1_N",         "Gy1_N",            "Gx2_N",            "Gy2_N",
      "Gx3_N",        "Gy3_N",        "accel_cmd_x_mps2", "accel_cmd_y_mps2", "sensed_x_m",     "sensed_y_m",
      "sensed_range_m", "accel_feasible_x_mps2", "accel_feasible_y_mps2", "rolling_speed_mps",
      // Actuators (model/actuator_limits.hpp): what was asked beside drive_torque_Nm (applied), then tau_s.
      "drive_torque_cmd_Nm", "steer_torque_cmd_Nm", "steer_torque_Nm"};
  return columns;
}

std::vector<std::string> trajectory_columns(const std::vector<RunRecord>& rows) {
  std::set<std::string> extras;
  for (const auto& r : rows)
    for (const auto& [name, value] : r.extras) extras.insert(name);
  std::vector<std::string> columns = trajectory_fixed_columns();
  columns.insert(columns.end(), extras.begin(), extras.end());
  return columns;
}

namespace {

// A cell; non-finite values would be a bug upstream (the runner never records
// a non-finite state), so they are refused rather than written.
void cell(std::ostream& out, double v) {
  if (!std::isfinite(v)) throw std::runtime_error("trajectory.csv: refusing to write a non-finite value");
  out << ',' << format_double(v);
}
void empty_cells(std::ostream& out, int n) {
  for (int i = 0; i < n; ++i) out << ',';
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const std::vector<RunRecord>& rows) {
  const std::vector<std::string> columns = trajectory_columns(rows);
  const std::vector<std::string> extra_names(columns.begin() + static_cast<long>(trajectory_fixed_columns().size()),
                                             columns.end());
  for (std::size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  out << '\n';
  for (const RunRecord& r : rows) {
    const PlanarState& s = r.state;
    if (!std::isfinite(r.t_s)) throw std::runtime_error("trajectory.csv: refusing to write a non-finite time");
    out << format_double(r.t_s);
    cell(out, s.position_m.x());
    cell(out, s.position_m.y());
    cell(out, s.heading_rad);
    cell(out, s.steer_rad);
    cell(out, r.command.steer_cmd_rad);
    cell(out, s.velocity_mps.x());
    cell(out, s.velocity_mps.y());
    cell(out, s.yaw_rate_radps);
    for (double w : s.wheel_rate_radps) cell(out, w);
    cell(out, r.drive_torque_Nm);
    if (r.clearance_m) cell(out, *r.clearance_m); else empty_cells(out, 1);
    if (r.forces) {
      for (const Vec2& f : r.forces->reaction_N) { cell(out, f.x()); cell(out, f.y()); }
      for (const Vec2& g : r.forces->friction_N) { cell(out, g.x()); cell(out, g.y()); }
    } else {
      empty_cells(out, 12);
    }
    if (r.accel_cmd_world_mps2) {
      cell(out, r.accel_cmd_world_mps2->x());
      cell(out, r.accel_cmd_world_mps2->y());
    } else {
      empty_cells(out, 2);
    }
    if (r.sensed) {
      cell(out, r.sensed->point_m.x());
      cell(out, r.sensed->point_m.y());
      cell(out, r.sensed->range_m);
    } else {
      empty_cells(out, 3);
    }
    if (r.accel_feasible_world_mps2) {
      cell(out, r.accel_feasible_world_mps2->x());
      cell(out, r.accel_feasible_world_mps2->y());
    } else {
      empty_cells(out, 2);
    }
    cell(out, r.rolling_speed_mps);
    cell(out, r.drive_torque_cmd_Nm);
    if (r.steer_torque_cmd_Nm) cell(out, *r.steer_torque_cmd_Nm); else empty_cells(out, 1);
    if (r.steer_torque_Nm) cell(out, *r.steer_torque_Nm); else empty_cells(out, 1);
    for (const auto& name : extra_names) {
      if (auto it = r.extras.find(name); it != r.extras.end()) cell(out, it->second); else empty_cells(out, 1);
    }
    out << '\n';
  }
}

std::string trajectory_csv(const std::vector<RunRecord>& rows) {
  std::ostringstream out;
  write_trajectory_csv(out, rows);
  return out.str();
}

}  // namespace trike
