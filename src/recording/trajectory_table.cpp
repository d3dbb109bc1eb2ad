#include "recording/trajectory_table.hpp"

#include <cmath>
#include <limits>

#include "recording/trajectory_csv.hpp"

namespace trike {

TrajectoryTable trajectory_table(const std::vector<RunRecord>& rows) {
  constexpr double kEmpty = std::numeric_limits<double>::quiet_NaN();
  TrajectoryTable table;
  table.columns = trajectory_columns(rows);
  const std::size_t fixed = trajectory_fixed_columns().size();
  table.values.assign(table.columns.size(), std::vector<double>(rows.size(), kEmpty));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const RunRecord& r = rows[k];
    const PlanarState& s = r.state;
    std::size_t c = 0;
    auto put = [&](double v) { table.values[c++][k] = v; };
    auto skip = [&](std::size_t n) { c += n; };
    // In the order of trajectory_fixed_columns() (and of write_trajectory_csv).
    put(r.t_s);
    put(s.position_m.x());
    put(s.position_m.y());
    put(s.heading_rad);
    put(s.steer_rad);
    put(r.command.steer_cmd_rad);
    put(s.velocity_mps.x());
    put(s.velocity_mps.y());
    put(s.yaw_rate_radps);
    for (double w : s.wheel_rate_radps) put(w);
    put(r.drive_torque_Nm);
    if (r.clearance_m) put(*r.clearance_m); else skip(1);
    if (r.forces) {
      for (const Vec2& f : r.forces->reaction_N) { put(f.x()); put(f.y()); }
      for (const Vec2& g : r.forces->friction_N) { put(g.x()); put(g.y()); }
    } else {
      skip(12);
    }
    if (r.accel_cmd_world_mps2) {
      put(r.accel_cmd_world_mps2->x());
      put(r.accel_cmd_world_mps2->y());
    } else {
      skip(2);
    }
    if (r.sensed) {
      put(r.sensed->point_m.x());
      put(r.sensed->point_m.y());
      put(r.sensed->range_m);
    } else {
      skip(3);
    }
    if (r.accel_feasible_world_mps2) {
      put(r.accel_feasible_world_mps2->x());
      put(r.accel_feasible_world_mps2->y());
    } else {
      skip(2);
    }
    put(r.rolling_speed_mps);
    put(r.drive_torque_cmd_Nm);
    if (r.steer_torque_cmd_Nm) put(*r.steer_torque_cmd_Nm); else skip(1);
    if (r.steer_torque_Nm) put(*r.steer_torque_Nm); else skip(1);
    // The plant-output columns of trajectory_columns(), in the same name order.
    std::size_t e = fixed;
    for (const PlantOutputColumn& column : trajectory_plant_columns()) {
      if (e == table.columns.size()) break;
      if (table.columns[e] != column.name) continue;
      if (const std::optional<double> v = column.value(r); v && std::isfinite(*v)) table.values[e][k] = *v;
      ++e;
    }
  }
  return table;
}

}  // namespace trike
