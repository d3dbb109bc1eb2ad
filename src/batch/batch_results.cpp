#include "batch/batch_results.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "recording/text_format.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"

namespace trike::batch {

namespace {

std::string cell(const std::optional<double>& v) { return v ? format_double(*v) : ""; }

template <class T>
nlohmann::json or_null(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}
template <class T>
std::optional<T> optional_of(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return j.at(key).get<T>();
}

// A marker's number, checked before conversion: a marker may come from a
// corrupt or hand-edited shard, and 1e300 steps converted to int is
// undefined (it printed -2147483648).
std::optional<double> finite_of(const nlohmann::json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || j.at(key).is_null()) return std::nullopt;
  const nlohmann::json& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(path + ": " + key + ": expected a finite number or null, got " + v.dump());
  return v.get<double>();
}
std::optional<int> steps_of(const nlohmann::json& j, const std::string& path) {
  const std::optional<double> v = finite_of(j, "steps", path);
  if (!v) return std::nullopt;
  // At most one step per control period and one more (kMaxControlPeriods).
  if (*v < 0.0 || *v > static_cast<double>(kMaxControlPeriods) + 1.0 || *v != std::floor(*v))
    throw InputError(path + ": steps: expected an integer in [0, " + std::to_string(kMaxControlPeriods + 1) +
                     "], got " + j.at("steps").dump());
  return static_cast<int>(*v);
}

// A count of events over the rows of a run (at most one per control period).
std::optional<int> count_of(const nlohmann::json& j, const char* key, const std::string& path) {
  const std::optional<double> v = finite_of(j, key, path);
  if (!v) return std::nullopt;
  if (*v < 0.0 || *v > static_cast<double>(kMaxControlPeriods) + 1.0 || *v != std::floor(*v))
    throw InputError(path + ": " + key + ": expected an integer in [0, " + std::to_string(kMaxControlPeriods + 1) +
                     "], got " + j.at(key).dump());
  return static_cast<int>(*v);
}

}  // namespace

bool ResultRow::ok() const {
  if (outcome == "error" || outcome == "not_run" || outcome.empty()) return false;
  if (outcome == "diverged" && expected_outcome != std::string("diverged")) return false;
  return expect_held.value_or(true);
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::vector<std::string> results_columns(const std::vector<std::string>& axis_columns) {
  std::vector<std::string> c = {"id", "scene", "plant"};
  c.insert(c.end(), axis_columns.begin(), axis_columns.end());
  for (const char* name : {"outcome", "reach_time_s", "min_clearance_m", "path_length_m", "final_position_error_m",
                           "max_abs_drive_torque_Nm", "steps", "expect_held", "reason",
                           "max_position_deviation_from_bullet_m", "final_position_deviation_from_bullet_m",
                           "reach_time_deviation_from_bullet_s", "infeasible_accel_rms_mps2",
                           "forward_speed_reversals", "stops", "heading_turned_rad", "wall_time_s"})
    c.emplace_back(name);
  return c;
}

std::string results_csv(const std::vector<std::string>& axis_columns, const std::vector<ResultRow>& rows) {
  std::ostringstream o;
  const std::vector<std::string> columns = results_columns(axis_columns);
  for (std::size_t i = 0; i < columns.size(); ++i) o << (i ? "," : "") << csv_cell(columns[i]);
  o << "\n";
  for (const ResultRow& r : rows) {
    std::vector<std::string> cells = {r.id, r.scene, r.plant};
    for (std::size_t i = 0; i < axis_columns.size(); ++i) cells.push_back(i < r.values.size() ? r.values[i] : "");
    cells.push_back(r.outcome);
    cells.push_back(cell(r.reach_time_s));
    cells.push_back(cell(r.min_clearance_m));
    cells.push_back(cell(r.path_length_m));
    cells.push_back(cell(r.final_position_error_m));
    cells.push_back(cell(r.max_abs_drive_torque_Nm));
    cells.push_back(r.steps ? std::to_string(*r.steps) : "");
    cells.push_back(r.expect_held ? (*r.expect_held ? "true" : "false") : "");
    cells.push_back(r.reason);
    cells.push_back(cell(r.max_position_deviation_from_bullet_m));
    cells.push_back(cell(r.final_position_deviation_from_bullet_m));
    cells.push_back(cell(r.reach_time_deviation_from_bullet_s));
    cells.push_back(cell(r.infeasible_accel_rms_mps2));
    cells.push_back(r.forward_speed_reversals ? std::to_string(*r.forward_speed_reversals) : "");
    cells.push_back(r.stops ? std::to_string(*r.stops) : "");
    cells.push_back(cell(r.heading_turned_rad));
    cells.push_back(cell(r.wall_time_s));
    for (std::size_t i = 0; i < cells.size(); ++i) o << (i ? "," : "") << csv_cell(cells[i]);
    o << "\n";
  }
  return o.str();
}

nlohmann::json marker_json(const ResultRow& r) {
  nlohmann::json j;
  j["complete"] = true;
  j["index"] = r.index;
  j["id"] = r.id;
  j["scene"] = r.scene;
  j["plant"] = r.plant;
  j["values"] = r.values;
  j["outcome"] = r.outcome;
  j["reason"] = r.reason;
  j["reach_time_s"] = or_null(r.reach_time_s);
  j["min_clearance_m"] = or_null(r.min_clearance_m);
  j["path_length_m"] = or_null(r.path_length_m);
  j["final_position_error_m"] = or_null(r.final_position_error_m);
  j["max_abs_drive_torque_Nm"] = or_null(r.max_abs_drive_torque_Nm);
  j["steps"] = or_null(r.steps);
  j["expect_held"] = or_null(r.expect_held);
  j["expected_outcome"] = or_null(r.expected_outcome);
  j["infeasible_accel_rms_mps2"] = or_null(r.infeasible_accel_rms_mps2);
  j["forward_speed_reversals"] = or_null(r.forward_speed_reversals);
  j["stops"] = or_null(r.stops);
  j["heading_turned_rad"] = or_null(r.heading_turned_rad);
  j["wall_time_s"] = or_null(r.wall_time_s);
  return j;
}

std::optional<ResultRow> read_marker(const std::string& path, const std::string& id, const std::string& plant) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (!j.value("complete", false) || j.at("id") != id || j.at("plant") != plant) return std::nullopt;
    ResultRow r;
    if (!j.at("index").is_number_unsigned())
      throw InputError(path + ": index: expected a run index >= 0, got " + j.at("index").dump());
    r.index = j.at("index").get<std::size_t>();
    r.id = id;
    r.plant = plant;
    r.scene = j.at("scene").get<std::string>();
    r.values = j.at("values").get<std::vector<std::string>>();
    r.outcome = j.at("outcome").get<std::string>();
    r.reason = j.at("reason").get<std::string>();
    r.reach_time_s = finite_of(j, "reach_time_s", path);
    r.min_clearance_m = finite_of(j, "min_clearance_m", path);
    r.path_length_m = finite_of(j, "path_length_m", path);
    r.final_position_error_m = finite_of(j, "final_position_error_m", path);
    r.max_abs_drive_torque_Nm = finite_of(j, "max_abs_drive_torque_Nm", path);
    r.steps = steps_of(j, path);
    r.expect_held = optional_of<bool>(j, "expect_held");
    r.expected_outcome = optional_of<std::string>(j, "expected_outcome");
    r.infeasible_accel_rms_mps2 = finite_of(j, "infeasible_accel_rms_mps2", path);
    r.forward_speed_reversals = count_of(j, "forward_speed_reversals", path);
    r.stops = count_of(j, "stops", path);
    r.heading_turned_rad = finite_of(j, "heading_turned_rad", path);
    r.wall_time_s = finite_of(j, "wall_time_s", path);
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // cut short or not ours: not complete
  }
}

nlohmann::json results_json(const std::vector<std::string>& axis_columns, const std::vector<std::string>& plants,
                            const std::vector<ResultRow>& rows) {
  nlohmann::json j;
  j["axes"] = axis_columns;
  j["plants"] = plants;
  nlohmann::json list = nlohmann::json::array();
  std::size_t failed = 0;
  for (const ResultRow& r : rows) {
    nlohmann::json e = marker_json(r);
    e.erase("complete");
    e.erase("expected_outcome");
    nlohmann::json swept = nlohmann::json::object();
    for (std::size_t i = 0; i < axis_columns.size() && i < r.values.size(); ++i)
      if (!r.values[i].empty()) swept[axis_columns[i]] = r.values[i];
    e["values"] = swept;
    e["max_position_deviation_from_bullet_m"] = or_null(r.max_position_deviation_from_bullet_m);
    e["final_position_deviation_from_bullet_m"] = or_null(r.final_position_deviation_from_bullet_m);
    e["reach_time_deviation_from_bullet_s"] = or_null(r.reach_time_deviation_from_bullet_s);
    e["ok"] = r.ok();
    if (!r.ok()) ++failed;
    list.push_back(e);
  }
  j["rows"] = list;
  j["failed_rows"] = failed;
  j["all_ok"] = failed == 0;
  return j;
}

PathSamples read_trajectory_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty trajectory");
  int it = -1, ix = -1, iy = -1;
  {
    std::stringstream header(line);
    std::string name;
    for (int i = 0; std::getline(header, name, ','); ++i) {
      if (name == "t_s") it = i;
      if (name == "x_m") ix = i;
      if (name == "y_m") iy = i;
    }
  }
  if (it < 0 || ix < 0 || iy < 0) throw std::runtime_error(path + ": no t_s, x_m, y_m columns");
  const int last = std::max({it, ix, iy});
  PathSamples p;
  while (std::getline(in, line)) {
    double t = 0.0, x = 0.0, y = 0.0;
    std::size_t start = 0;
    for (int i = 0; i <= last; ++i) {
      const std::size_t end = std::min(line.find(',', start), line.size());
      if (i == it || i == ix || i == iy) {
        // Every cell finite: an "inf" in a shard's trajectory would otherwise
        // become an infinite deviation in results.csv.
        const double v = std::stod(line.substr(start, end - start));
        if (!std::isfinite(v))
          throw InputError(path + ":" + std::to_string(p.t_s.size() + 2) + ": expected finite t_s, x_m and y_m, got '" +
                           line.substr(start, end - start) + "'");
        (i == it ? t : i == ix ? x : y) = v;
      }
      start = end + 1;
    }
    p.t_s.push_back(t);
    p.x_m.push_back(x);
    p.y_m.push_back(y);
  }
  return p;
}

void set_bullet_deviations(ResultRow& row, const PathSamples& plant, const PathSamples& bullet,
                           const std::optional<double>& bullet_reach_time_s) {
  const PathDeviation d = path_deviation(plant, bullet);
  row.max_position_deviation_from_bullet_m = d.position_max_m;
  row.final_position_deviation_from_bullet_m = d.position_final_m;
  row.reach_time_deviation_from_bullet_s = reach_time_difference_s(row.reach_time_s, bullet_reach_time_s);
}

}  // namespace trike::batch
