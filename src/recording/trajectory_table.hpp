#pragma once
// The trajectory in memory, column by column: what trajectory.csv holds,
// for callers that read a run without going through a file (the Python
// module). Same columns, in the same order (trajectory_columns), and the
// same doubles: trajectory.csv writes each value in its shortest round-trip
// form, so reading the CSV back gives these values bit for bit. A cell the
// CSV leaves empty is NaN here.

#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike {

struct TrajectoryTable {
  std::vector<std::string> columns;         // trajectory_columns(rows)
  std::vector<std::vector<double>> values;  // values[column][row]
};

TrajectoryTable trajectory_table(const std::vector<RunRecord>& rows);

}  // namespace trike
