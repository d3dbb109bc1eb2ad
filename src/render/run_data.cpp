#include "render/run_data.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "geometry/planar_shapes.hpp"
#include "model/angle.hpp"
#include "scene/bounded_input.hpp"
#include "scene/input_error.hpp"
#include "scene/limits.hpp"

namespace trike::render {
namespace fs = std::filesystem;
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

}  // namespace

TrajectoryTable TrajectoryTable::read_csv(const fs::path& file) {
  // A regular file of bounded size, read line by line with a bounded line:
  // a FIFO, /dev/zero or a sparse file is refused, not read without end.
  check_regular_file(file, kMaxTrajectoryBytes, "trajectory (trajectory.csv)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the trajectory");
  TrajectoryTable table;
  table.file_ = file.string();
  std::string line;
  std::size_t line_no = 0;
  bool too_long = false;
  const auto next_line = [&] {
    if (!read_bounded_line(in, line, kMaxTrajectoryLineBytes, too_long)) return false;
    ++line_no;
    if (too_long)
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": the line is longer than the limit of " +
                       std::to_string(kMaxTrajectoryLineBytes) + " bytes");
    return true;
  };
  if (!next_line()) throw InputError(file.string() + ":1: empty file, expected a header row");
  drop_utf8_bom(line);
  for (std::string_view name : split_fields(line)) table.names_.emplace_back(trim(name));
  table.columns_.resize(table.names_.size());
  std::size_t cells = 0;
  while (next_line()) {
    if (trim(line).empty()) continue;
    cells += table.names_.size();
    if (cells > kMaxTrajectoryCells)
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": more than " +
                       std::to_string(kMaxTrajectoryCells) + " cells (rows x columns); the limit is " +
                       std::to_string(kMaxTrajectoryCells));
    const auto fields = split_fields(line);
    if (fields.size() != table.names_.size())
      throw InputError(file.string() + ":" + std::to_string(line_no) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(table.names_.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string_view f = trim(fields[c]);
      double value = kNaN;
      if (!f.empty()) {
        const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
        if (ec == std::errc::result_out_of_range && end == f.data() + f.size())
          throw InputError(file.string() + ":" + std::to_string(line_no) + ": column " + table.names_[c] + ": '" +
                           std::string(f) + "' is out of the range of a double (it overflows or underflows)");
        if (ec != std::errc() || end != f.data() + f.size())
          throw InputError(file.string() + ":" + std::to_string(line_no) + ": column " + table.names_[c] +
                           ": '" + std::string(f) + "' is not a number");
      }
      table.columns_[c].push_back(value);
    }
    ++table.rows_;
  }
  return table;
}

bool TrajectoryTable::has(const std::string& name) const { return find(name) != nullptr; }

const std::vector<double>* TrajectoryTable::find(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? nullptr : &columns_[static_cast<std::size_t>(it - names_.begin())];
}

const std::vector<double>& TrajectoryTable::column(const std::string& name) const {
  if (const auto* c = find(name)) return *c;
  throw InputError(file_ + ": missing column " + name);
}

std::size_t RunTrack::row_at(double time_s) const {
  if (t_s.empty() || time_s <= t_s.front()) return 0;
  const auto it = std::upper_bound(t_s.begin(), t_s.end(), time_s);
  return static_cast<std::size_t>(it - t_s.begin()) - 1;
}

RunTrack::Pose RunTrack::pose_at(double time_s) const {
  const std::size_t i = row_at(time_s);
  if (i + 1 >= t_s.size() || time_s <= t_s[i])
    return {position_m[i], heading_rad[i], steer_rad[i], wheel_angle_rad[i]};
  const double s = (time_s - t_s[i]) / (t_s[i + 1] - t_s[i]);
  Pose p;
  p.position_m = position_m[i] + s * (position_m[i + 1] - position_m[i]);
  p.heading_rad = heading_rad[i] + s * wrap_to_pi(heading_rad[i + 1] - heading_rad[i]);
  p.steer_rad = steer_rad[i] + s * (steer_rad[i + 1] - steer_rad[i]);
  for (int w = 0; w < 3; ++w)
    p.wheel_angle_rad[w] = wheel_angle_rad[i][w] + s * (wheel_angle_rad[i + 1][w] - wheel_angle_rad[i][w]);
  return p;
}

namespace {

// The scene loader's limits (scene/scene_loader.hpp) hold for what a
// summary.json says about its scene: it may have been edited or corrupted.
Vec2 read_vec2(const nlohmann::json& j, const std::string& file, const std::string& key) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw InputError(file + ": key " + key + ": expected [x, y] in metres");
  const Vec2 p(j[0].get<double>(), j[1].get<double>());
  if (!p.allFinite() || std::abs(p.x()) > kMaxCoordinate_m || std::abs(p.y()) > kMaxCoordinate_m)
    throw InputError(file + ": key " + key + ": expected finite coordinates within +-1e6 m (the scene limit)");
  return p;
}

// A number in [lo, hi] (`open_lo`: > lo), or `fallback` when the key is absent.
double read_number(const nlohmann::json& j, const char* name, double fallback, double lo, double hi, bool open_lo,
                   const std::string& file, const std::string& key) {
  if (!j.contains(name)) return fallback;
  const nlohmann::json& v = j[name];
  if (!v.is_number()) throw InputError(file + ": key " + key + ": expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x) || x < lo || (open_lo && x == lo) || x > hi) {
    std::ostringstream what;
    what << file << ": key " << key << ": expected a number in " << (open_lo ? "(" : "[") << lo << ", " << hi
         << "] (the scene limit), got " << x;
    throw InputError(what.str());
  }
  return x;
}

void read_summary(const fs::path& file, RunTrack& track) {
  check_regular_file(file, kMaxInputFileBytes, "run summary (summary.json)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read the run summary");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, and out_of_range for 1e999
    throw InputError(file.string() + ": " + e.what());
  }
  if (!j.is_object()) throw InputError(file.string() + ": expected a JSON object");
  const std::string f = file.string();
  try {
    track.plant = j.value("plant", std::string());
    if (j.contains("outcome") && j["outcome"].is_string()) track.outcome = j["outcome"].get<std::string>();
    if (!j.contains("scene")) throw InputError(f + ": missing key scene");
    const nlohmann::json& s = j["scene"];
    if (!s.is_object()) throw InputError(f + ": key scene: expected an object");
    SceneGeometry& g = track.scene;
    g.name = s.value("name", std::string());
    if (s.contains("start_position_m")) g.start_position_m = read_vec2(s["start_position_m"], f, "scene.start_position_m");
    g.start_heading_deg = read_number(s, "start_heading_deg", 0.0, -1e9, 1e9, false, f, "scene.start_heading_deg");
    if (s.contains("goal_position_m")) g.goal_position_m = read_vec2(s["goal_position_m"], f, "scene.goal_position_m");
    g.goal_tolerance_m = read_number(s, "goal_tolerance_m", 0.1, 0.0, kMaxCoordinate_m, true, f, "scene.goal_tolerance_m");
    g.influence_radius_m =
        read_number(s, "influence_radius_m", 0.0, 0.0, kMaxCoordinate_m, false, f, "scene.influence_radius_m");
    if (s.contains("obstacles")) {
      const nlohmann::json& obstacles = s["obstacles"];
      if (!obstacles.is_array()) throw InputError(f + ": key scene.obstacles: expected an array");
      if (obstacles.size() > kMaxObstacles)
        throw InputError(f + ": key scene.obstacles: has " + std::to_string(obstacles.size()) +
                         " entries; the limit is " + std::to_string(kMaxObstacles));
      for (std::size_t i = 0; i < obstacles.size(); ++i) {
        const nlohmann::json& o = obstacles[i];
        const std::string key = "scene.obstacles[" + std::to_string(i) + "]";
        if (!o.is_object()) throw InputError(f + ": key " + key + ": expected an object");
        ObstacleShape ob;
        if (o.contains("outline_m")) {
          // Boxes, polygons and walls, by their outline.
          const nlohmann::json& outline = o["outline_m"];
          if (!outline.is_array() || outline.size() < 3 || outline.size() > kMaxPolygonVertices)
            throw InputError(f + ": key " + key + ".outline_m: expected 3 to " + std::to_string(kMaxPolygonVertices) +
                             " vertices [x, y]");
          for (std::size_t v = 0; v < outline.size(); ++v)
            ob.outline_m.push_back(read_vec2(outline[v], f, key + ".outline_m[" + std::to_string(v) + "]"));
          if (const auto defect = geometry::polygon_defect(ob.outline_m))
            throw InputError(f + ": key " + key + ".outline_m: not a simple polygon: " + *defect);
          // Stored counter-clockwise whatever the file says: the views rely on it.
          ob.outline_m = geometry::make_polygon(ob.outline_m).vertices_m;
          Vec2 lo = ob.outline_m.front(), hi = lo;
          for (const Vec2& v : ob.outline_m) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
          ob.center_m = 0.5 * (lo + hi);
          ob.radius_m = 0.5 * (hi - lo).norm();
        } else {
          if (!o.contains("center_m") || !o.contains("radius_m"))
            throw InputError(f + ": key " + key + ": expected an object with center_m and radius_m, or outline_m");
          ob.center_m = read_vec2(o["center_m"], f, key + ".center_m");
          ob.radius_m = read_number(o, "radius_m", 0.0, 0.0, kMaxCoordinate_m, true, f, key + ".radius_m");
        }
        ob.height_m = read_number(o, "height_m", 0.5, 0.0, kMaxCoordinate_m, true, f, key + ".height_m");
        g.obstacles.push_back(ob);
      }
    }
    if (s.contains("robot")) {
      const nlohmann::json& robot = s["robot"];
      if (!robot.is_object()) throw InputError(f + ": key scene.robot: expected an object");
      for (const std::string& name : tricycle_param_names())
        if (robot.contains(name))
          *tricycle_param_field(g.robot, name) =
              read_number(robot, name.c_str(), 0.0, -1.0, kMaxCoordinate_m, false, f, "scene.robot." + name);
      if (const auto problems = g.robot.validate(); !problems.empty())
        throw InputError(f + ": key scene.robot: " + problems.front());
    }
    if (j.contains("settings") && j["settings"].is_object()) {
      // The sensor settings may sit at the top of settings or under "sensor".
      const nlohmann::json& st = j["settings"];
      const bool nested = st.contains("sensor") && st["sensor"].is_object();
      const nlohmann::json& sensor = nested ? st["sensor"] : st;
      const std::string prefix = nested ? "settings.sensor." : "settings.";
      if (sensor.contains("rays") && sensor["rays"].is_number()) {
        const double rays = read_number(sensor, "rays", 0.0, 0.0, kMaxRays, false, f, prefix + "rays");
        if (rays != std::floor(rays)) throw InputError(f + ": key " + prefix + "rays: expected an integer");
        track.sensor_rays = static_cast<int>(rays);
      }
      if (sensor.contains("range_m") && sensor["range_m"].is_number())
        track.sensor_range_m = read_number(sensor, "range_m", 0.0, 0.0, kMaxCoordinate_m, false, f, prefix + "range_m");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(f + ": " + e.what());
  }
}

}  // namespace

RunTrack load_run(const fs::path& run_dir) {
  RunTrack track;
  track.dir = run_dir;
  read_summary(run_dir / "summary.json", track);
  const fs::path csv = run_dir / "trajectory.csv";
  const TrajectoryTable table = TrajectoryTable::read_csv(csv);
  if (table.rows() == 0) throw InputError(csv.string() + ": no rows after the header");
  if (track.plant.empty()) track.plant = run_dir.filename().string();
  const auto& t = table.column("t_s");
  const auto& x = table.column("x_m");
  const auto& y = table.column("y_m");
  const auto& heading = table.column("heading_rad");
  const auto* steer = table.find("steer_rad");
  const auto* sx = table.find("sensed_x_m");
  const auto* sy = table.find("sensed_y_m");
  const std::vector<double>* angle[3] = {table.find("wheel1_angle_rad"), table.find("wheel2_angle_rad"),
                                         table.find("wheel3_angle_rad")};
  const std::vector<double>* omega[3] = {table.find("omega1_radps"), table.find("omega2_radps"),
                                         table.find("omega3_radps")};
  const std::size_t n = table.rows();
  track.t_s.resize(n);
  track.position_m.resize(n);
  track.heading_rad.resize(n);
  track.steer_rad.resize(n);
  track.wheel_angle_rad.resize(n);
  track.sensed_m.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(heading[i]))
      throw InputError(csv.string() + ":" + std::to_string(i + 2) + ": t_s, x_m, y_m and heading_rad must be numbers");
    if (i > 0 && t[i] < t[i - 1])
      throw InputError(csv.string() + ":" + std::to_string(i + 2) + ": t_s decreases");
    track.t_s[i] = t[i];
    track.position_m[i] = {x[i], y[i]};
    track.heading_rad[i] = heading[i];
    track.steer_rad[i] = (steer && std::isfinite((*steer)[i])) ? (*steer)[i] : 0.0;
    if (sx && sy && std::isfinite((*sx)[i]) && std::isfinite((*sy)[i])) track.sensed_m[i] = Vec2((*sx)[i], (*sy)[i]);
    for (int w = 0; w < 3; ++w) {
      double a = 0.0;
      if (angle[w] && std::isfinite((*angle[w])[i])) {
        a = (*angle[w])[i];
      } else if (omega[w] && i > 0) {
        // Spin angle by the trapezoidal rule over the recorded wheel rates.
        const double w0 = std::isfinite((*omega[w])[i - 1]) ? (*omega[w])[i - 1] : 0.0;
        const double w1 = std::isfinite((*omega[w])[i]) ? (*omega[w])[i] : 0.0;
        a = track.wheel_angle_rad[i - 1][w] + 0.5 * (w0 + w1) * (t[i] - t[i - 1]);
      }
      track.wheel_angle_rad[i][w] = a;
    }
  }
  return track;
}

std::vector<RunTrack> load_runs(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string() + ": not a directory");
  if (fs::exists(dir / "trajectory.csv")) return {load_run(dir)};
  std::vector<fs::path> subdirs;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_directory() && fs::exists(entry.path() / "trajectory.csv")) subdirs.push_back(entry.path());
  if (subdirs.empty())
    throw InputError(dir.string() + ": neither a run directory (trajectory.csv, summary.json) nor a compare "
                     "directory (one such directory per plant)");
  auto rank = [](const fs::path& p) {
    const std::string n = p.filename().string();
    return n == "thesis" ? 0 : n == "exact" ? 1 : n == "bullet" ? 2 : 3;
  };
  std::sort(subdirs.begin(), subdirs.end(), [&](const fs::path& a, const fs::path& b) {
    return rank(a) != rank(b) ? rank(a) < rank(b) : a.filename() < b.filename();
  });
  std::vector<RunTrack> runs;
  for (const fs::path& p : subdirs) {
    runs.push_back(load_run(p));
    // `trike compare --laws` names its runs <plant>-<law>: label them so.
    const std::string n = p.filename().string();
    if (n.rfind(runs.back().plant + "-", 0) == 0) runs.back().plant = n;
  }
  return runs;
}

}  // namespace trike::render
