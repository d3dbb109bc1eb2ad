#pragma once
// DIR/trajectory.csv: one header row, then one row per control period. The
// fixed columns (trajectory_fixed_columns(), in order) are followed by the
// plant-output columns (trajectory_plant_columns()) that some row has a
// value for, sorted by name. Cells without a value (no obstacle sensed, no
// forces in open loop, a plant output the row does not have) are empty; NaN
// is never written.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike {

// t_s, x_m, ..., sensed_range_m.
const std::vector<std::string>& trajectory_fixed_columns();

// A column written from a plant's typed outputs (RunRecord::contact,
// RunRecord::energy): its name (with its unit) and its value in a row,
// nullopt when the row does not have it.
struct PlantOutputColumn {
  std::string name;
  std::optional<double> (*value)(const RunRecord& row);
};

// Every plant-output column, sorted by name:
//   exact (energy):   drive_work_J, kinetic_energy_J, steer_torque_Nm, steer_work_J
//   bullet (contact): accel_real_{x,y}_mps2, blockb_G{x,y}{i}_N (the controller's Block B G
//                     for the same period, beside the engine's), cm_height_m,
//                     contact_normal{i}_N, pitch_rad, roll_rad, slip_{long,lat}{i}_mps,
//                     wheel{i}_angle_rad, with i = 1 (front), 2 (left rear), 3 (right rear).
const std::vector<PlantOutputColumn>& trajectory_plant_columns();

// Fixed columns, then the plant-output columns some row has a finite value for.
std::vector<std::string> trajectory_columns(const std::vector<RunRecord>& rows);

void write_trajectory_csv(std::ostream& out, const std::vector<RunRecord>& rows);
std::string trajectory_csv(const std::vector<RunRecord>& rows);

}  // namespace trike
