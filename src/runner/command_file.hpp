#pragma once
// Open-loop command schedules for `trike replay`: a CSV file with a header
// row that contains (at least) the columns t_s, drive_torque_Nm and
// steer_cmd_rad; other columns are ignored, so any trajectory.csv is a valid
// command file. Between rows the command is held (zero-order hold); before the
// first row's time the first row applies, after the last row the last one.

#include <cstdint>
#include <istream>
#include <string>
#include <vector>

#include "model/planar_state.hpp"
#include "scene/input_error.hpp"

namespace trike {

// Rows in a command file: twice the longest run a scene may ask for (a
// trajectory.csv has one row per control period), checked while reading.
inline constexpr std::size_t kMaxCommandRows = 2'000'000;
// Bytes in a command file and in one of its lines: a trajectory.csv of the
// longest run (10^6 rows of about 1 kB) fits; a sparse file of zeros or a
// line without end is refused before it fills memory.
inline constexpr std::uintmax_t kMaxCommandFileBytes = std::uintmax_t{4} << 30;  // 4 GiB
inline constexpr std::size_t kMaxCommandLineBytes = 1u << 20;                     // 1 MiB

struct CommandRow {
  double t_s = 0.0;     // time from which this command holds, s
  Actuation actuation;  // tau_1 and delta_r
};

class CommandSchedule {
 public:
  // Rows with strictly increasing, finite times; at least one row.
  // Throws InputError otherwise (naming `source`).
  explicit CommandSchedule(std::vector<CommandRow> rows, std::string source = "");

  // Zero-order hold: the last row whose time is <= t_s (see top of file).
  Actuation at(double t_s) const;
  double start_time_s() const { return rows_.front().t_s; }
  double end_time_s() const { return rows_.back().t_s; }
  const std::vector<CommandRow>& rows() const { return rows_; }
  const std::string& source() const { return source_; }

 private:
  std::vector<CommandRow> rows_;
  std::string source_;
};

// Reads a command file. Errors (cannot open, not a regular file, empty,
// missing column, bad or non-finite number, unsorted time, more than
// kMaxCommandRows rows) are InputErrors naming the file and the
// row (the line number in the file, 1 = header).
CommandSchedule read_command_file(const std::string& path);
CommandSchedule parse_command_csv(std::istream& in, const std::string& source_name);

}  // namespace trike
