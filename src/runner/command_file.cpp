#include "runner/command_file.hpp"

#include "scene/bounded_input.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

namespace trike {

CommandSchedule::CommandSchedule(std::vector<CommandRow> rows, std::string source)
    : rows_(std::move(rows)), source_(std::move(source)) {
  const std::string who = source_.empty() ? std::string("command schedule") : source_;
  if (rows_.empty()) throw InputError(who + ": no command rows");
  for (std::size_t i = 0; i < rows_.size(); ++i) {
    const CommandRow& r = rows_[i];
    if (!std::isfinite(r.t_s) || !std::isfinite(r.actuation.drive_torque_Nm) ||
        !std::isfinite(r.actuation.steer_cmd_rad))
      throw InputError(who + ": row " + std::to_string(i + 1) + ": non-finite value");
    if (i > 0 && !(r.t_s > rows_[i - 1].t_s))
      throw InputError(who + ": row " + std::to_string(i + 1) + ": t_s must increase strictly");
  }
}

Actuation CommandSchedule::at(double t_s) const {
  // Times of command rows usually equal k dt_c up to round-off in their
  // decimal form; a row counts from slightly before its time so that the
  // hold does not lag one period behind a row printed as 0.07 for 7 * 0.01.
  const double slack_s = 1e-9 * std::max(1.0, std::abs(t_s));
  auto after = std::upper_bound(rows_.begin(), rows_.end(), t_s + slack_s,
                                [](double t, const CommandRow& r) { return t < r.t_s; });
  if (after == rows_.begin()) return rows_.front().actuation;
  return std::prev(after)->actuation;
}

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && (s[a] == ' ' || s[a] == '\t' || s[a] == '\r' || s[a] == '"')) ++a;
  while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t' || s[b - 1] == '\r' || s[b - 1] == '"')) --b;
  return s.substr(a, b - a);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

bool blank(const std::string& line) { return trim(line).empty(); }

std::optional<double> parse_double(const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;  // from_chars does not take a leading '+'
  const auto r = std::from_chars(first, last, v);
  if (r.ec != std::errc() || r.ptr != last || first == last) return std::nullopt;
  return v;
}

// A well-formed number that from_chars refuses as out of range (1e-400, 1e400).
bool out_of_double_range(const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (first != last && *first == '+') ++first;
  const auto r = std::from_chars(first, last, v);
  return r.ec == std::errc::result_out_of_range && r.ptr == last;
}

}  // namespace

CommandSchedule parse_command_csv(std::istream& in, const std::string& source_name) {
  std::string line;
  std::size_t line_number = 0;
  // Header: the first non-blank line.
  std::vector<std::string> header;
  bool too_long = false;
  const auto next_line = [&] {
    if (!read_bounded_line(in, line, kMaxCommandLineBytes, too_long)) return false;
    ++line_number;
    if (too_long)
      throw InputError(source_name + ":" + std::to_string(line_number) + ": the line is longer than the limit of " +
                       std::to_string(kMaxCommandLineBytes) + " bytes");
    if (line_number == 1) drop_utf8_bom(line);  // as the scene loader accepts one
    return true;
  };
  while (next_line()) {
    if (!blank(line)) {
      header = split(line);
      break;
    }
  }
  if (header.empty()) throw InputError(source_name + ": empty command file (expected a header row with t_s, "
                                                     "drive_torque_Nm, steer_cmd_rad)");
  const std::size_t header_line = line_number;
  const char* required[] = {"t_s", "drive_torque_Nm", "steer_cmd_rad"};
  std::size_t index[3];
  for (int c = 0; c < 3; ++c) {
    auto it = std::find(header.begin(), header.end(), required[c]);
    if (it == header.end())
      throw InputError(source_name + ":" + std::to_string(header_line) + ": header: missing column '" + required[c] +
                       "' (a command file needs t_s, drive_torque_Nm and steer_cmd_rad)");
    index[c] = static_cast<std::size_t>(it - header.begin());
  }

  std::vector<CommandRow> rows;
  std::size_t data_row = 0;
  while (next_line()) {
    if (blank(line)) continue;
    ++data_row;
    if (data_row > kMaxCommandRows)
      throw InputError(source_name + ":" + std::to_string(line_number) + ": more than " +
                       std::to_string(kMaxCommandRows) + " command rows; the limit is " +
                       std::to_string(kMaxCommandRows));
    const std::string where =
        source_name + ":" + std::to_string(line_number) + ": row " + std::to_string(data_row) + ": ";
    const std::vector<std::string> cells = split(line);
    double values[3];
    for (int c = 0; c < 3; ++c) {
      if (index[c] >= cells.size())
        throw InputError(where + "column '" + required[c] + "' is missing (the row has " +
                         std::to_string(cells.size()) + " cells, the header " + std::to_string(header.size()) + ")");
      const auto v = parse_double(cells[index[c]]);
      if (!v && out_of_double_range(cells[index[c]]))
        throw InputError(where + "column '" + required[c] + "': '" + cells[index[c]] +
                         "' is out of the range of a double (it overflows or underflows)");
      if (!v) throw InputError(where + "column '" + required[c] + "': expected a number, got '" + cells[index[c]] + "'");
      if (!std::isfinite(*v))
        throw InputError(where + "column '" + required[c] + "': expected a finite number, got '" + cells[index[c]] + "'");
      values[c] = *v;
    }
    if (!rows.empty() && !(values[0] > rows.back().t_s))
      throw InputError(where + "t_s = " + cells[index[0]] + " does not increase (the rows must be sorted by time, "
                       "strictly increasing)");
    CommandRow r;
    r.t_s = values[0];
    r.actuation.drive_torque_Nm = values[1];
    r.actuation.steer_cmd_rad = values[2];
    rows.push_back(r);
  }
  if (in.bad()) throw InputError(source_name + ": cannot read the command file");
  if (rows.empty()) throw InputError(source_name + ": no command rows after the header");
  return CommandSchedule(std::move(rows), source_name);
}

CommandSchedule read_command_file(const std::string& path) {
  // A device or FIFO named by mistake would be read without end.
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw InputError(path + ": not a regular file (expected a command file, CSV)");
  check_regular_file(path, kMaxCommandFileBytes, "command file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the command file");
  return parse_command_csv(in, path);
}

}  // namespace trike
