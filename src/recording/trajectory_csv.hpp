#pragma once
// DIR/trajectory.csv: one header row, then one row per control period. The
// fixed columns (kTrajectoryColumns, in order) are followed by the plant's
// extra columns sorted by name. Cells without a value (no obstacle sensed, no
// forces in open loop, an extra a row does not report) are empty; NaN is
// never written.

#include <ostream>
#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike {

// t_s, x_m, ..., sensed_range_m.
const std::vector<std::string>& trajectory_fixed_columns();

// Fixed columns, then the union of the rows' extras names, sorted.
std::vector<std::string> trajectory_columns(const std::vector<RunRecord>& rows);

void write_trajectory_csv(std::ostream& out, const std::vector<RunRecord>& rows);
std::string trajectory_csv(const std::vector<RunRecord>& rows);

}  // namespace trike
