#include "recording/trajectory_csv.hpp"

#include <algorithm>
#include <cmath>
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

namespace {

std::vector<PlantOutputColumn> make_plant_columns() {
  using Row = const RunRecord&;
  using Value = std::optional<double>;
  std::vector<PlantOutputColumn> c = {
      {"kinetic_energy_J", [](Row r) -> Value { return r.energy ? Value(r.energy->kinetic_energy_J) : std::nullopt; }},
      {"drive_work_J", [](Row r) -> Value { return r.energy ? Value(r.energy->drive_work_J) : std::nullopt; }},
      {"steer_work_J", [](Row r) -> Value { return r.energy ? Value(r.energy->steer_work_J) : std::nullopt; }},
      {"accel_real_x_mps2",
       [](Row r) -> Value { return r.contact ? Value(r.contact->accel_realized_world_mps2.x()) : std::nullopt; }},
      {"accel_real_y_mps2",
       [](Row r) -> Value { return r.contact ? Value(r.contact->accel_realized_world_mps2.y()) : std::nullopt; }},
      {"cm_height_m", [](Row r) -> Value { return r.contact ? Value(r.contact->cm_height_m) : std::nullopt; }},
      {"roll_rad", [](Row r) -> Value { return r.contact ? Value(r.contact->roll_rad) : std::nullopt; }},
      {"pitch_rad", [](Row r) -> Value { return r.contact ? Value(r.contact->pitch_rad) : std::nullopt; }},
  };
  // Per wheel; a capture-less lambda per (quantity, wheel) through a template.
  auto per_wheel = [&c]<std::size_t i>(std::integral_constant<std::size_t, i>) {
    const std::string n = std::to_string(i + 1);
    c.push_back({"contact_normal" + n + "_N",
                 [](Row r) -> Value { return r.contact ? Value(r.contact->normal_force_N[i]) : std::nullopt; }});
    c.push_back({"slip_long" + n + "_mps",
                 [](Row r) -> Value { return r.contact ? Value(r.contact->slip_mps[i].x()) : std::nullopt; }});
    c.push_back({"slip_lat" + n + "_mps",
                 [](Row r) -> Value { return r.contact ? Value(r.contact->slip_mps[i].y()) : std::nullopt; }});
    c.push_back({"wheel" + n + "_angle_rad",
                 [](Row r) -> Value { return r.contact ? Value(r.contact->wheel_angle_rad[i]) : std::nullopt; }});
    // Block B's G beside the engine's: written where the plant reports contact.
    c.push_back({"blockb_Gx" + n + "_N",
                 [](Row r) -> Value { return r.contact ? Value(r.block_b_forces.friction_N[i].x()) : std::nullopt; }});
    c.push_back({"blockb_Gy" + n + "_N",
                 [](Row r) -> Value { return r.contact ? Value(r.block_b_forces.friction_N[i].y()) : std::nullopt; }});
  };
  per_wheel(std::integral_constant<std::size_t, 0>{});
  per_wheel(std::integral_constant<std::size_t, 1>{});
  per_wheel(std::integral_constant<std::size_t, 2>{});
  std::sort(c.begin(), c.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return c;
}

}  // namespace

const std::vector<PlantOutputColumn>& trajectory_plant_columns() {
  static const std::vector<PlantOutputColumn> columns = make_plant_columns();
  return columns;
}

namespace {

bool has_finite(const PlantOutputColumn& column, const RunRecord& row) {
  const std::optional<double> v = column.value(row);
  return v && std::isfinite(*v);
}

// The plant-output columns some row has a finite value for, in name order.
std::vector<const PlantOutputColumn*> present_plant_columns(const std::vector<RunRecord>& rows) {
  std::vector<const PlantOutputColumn*> present;
  for (const PlantOutputColumn& column : trajectory_plant_columns())
    if (std::any_of(rows.begin(), rows.end(), [&](const RunRecord& r) { return has_finite(column, r); }))
      present.push_back(&column);
  return present;
}

}  // namespace

std::vector<std::string> trajectory_columns(const std::vector<RunRecord>& rows) {
  std::vector<std::string> columns = trajectory_fixed_columns();
  for (const PlantOutputColumn* column : present_plant_columns(rows)) columns.push_back(column->name);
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
  const std::vector<const PlantOutputColumn*> plant_columns = present_plant_columns(rows);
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
    for (const PlantOutputColumn* column : plant_columns) {
      if (has_finite(*column, r)) cell(out, *column->value(r)); else empty_cells(out, 1);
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
