#pragma once
// Recorded runs as the renderer reads them: DIR/trajectory.csv (header-indexed
// columns, empty field = missing) and DIR/summary.json (plant, scene geometry).
// A compare directory holds one run directory per plant.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/planar_state.hpp"
#include "model/tricycle_params.hpp"

namespace trike::render {

// Limits of what `trike render` reads from a run directory (scenes/README.md,
// "Limits"): trajectory.csv must be a regular file of at most
// kMaxTrajectoryBytes (the longest run's, 10^6 rows of about 1 kB, fits),
// with lines of at most kMaxTrajectoryLineBytes and at most
// kMaxTrajectoryCells numbers in all (0.8 GB of doubles); summary.json must be
// a regular file within the scene file limit, its scene within the scene
// loader's limits (obstacles, coordinates and lengths, sensor rays).
inline constexpr std::uintmax_t kMaxTrajectoryBytes = std::uintmax_t{4} << 30;  // 4 GiB
inline constexpr std::size_t kMaxTrajectoryLineBytes = 1u << 20;                // 1 MiB
inline constexpr std::size_t kMaxTrajectoryCells = 100'000'000;

// Columns of trajectory.csv by name; missing fields are NaN in memory only.
class TrajectoryTable {
 public:
  // Throws InputError naming the file, the line and the column on malformed data.
  static TrajectoryTable read_csv(const std::filesystem::path& file);

  std::size_t rows() const { return rows_; }
  const std::vector<std::string>& names() const { return names_; }
  bool has(const std::string& name) const;
  // Throws InputError naming the file and the column when it is absent.
  const std::vector<double>& column(const std::string& name) const;
  // nullptr when absent.
  const std::vector<double>* find(const std::string& name) const;

 private:
  std::string file_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::size_t rows_ = 0;
};

// A circle (center_m, radius_m), or any other shape by its outline as
// summary.json carries it (counter-clockwise; then center_m and radius_m are
// its bounding circle, used only for the layout).
struct ObstacleShape {
  Vec2 center_m = Vec2::Zero();
  double radius_m = 0.0;
  double height_m = 0.5;
  std::vector<Vec2> outline_m;  // empty for a circle
  bool is_circle() const { return outline_m.empty(); }
};

struct SceneGeometry {
  std::string name;
  Vec2 start_position_m = Vec2::Zero();
  double start_heading_deg = 0.0;
  Vec2 goal_position_m = Vec2::Zero();
  double goal_tolerance_m = 0.1;
  double influence_radius_m = 0.0;
  std::vector<ObstacleShape> obstacles;
  // The scene's [robot] (summary.json scene.robot); the defaults when a
  // summary predates it.
  TricycleParams robot;
};

// One plant's recorded run, reduced to what the views draw.
struct RunTrack {
  std::string plant;    // "thesis", "exact", "bullet", ...
  std::string outcome;  // reached, collided, ... ("" when unknown)
  std::filesystem::path dir;
  SceneGeometry scene;
  std::vector<double> t_s;
  std::vector<Vec2> position_m;  // CM, world
  std::vector<double> heading_rad, steer_rad;
  std::vector<std::array<double, 3>> wheel_angle_rad;  // front, left rear, right rear
  // Sensed closest obstacle point per row (nullopt when nothing was sensed).
  std::vector<std::optional<Vec2>> sensed_m;
  int sensor_rays = 0;          // from summary settings, 0 when unknown
  double sensor_range_m = 0.0;  // likewise

  double duration_s() const { return t_s.empty() ? 0.0 : t_s.back(); }
  // Index of the last row with t <= time (0 before the start).
  std::size_t row_at(double time_s) const;
  // Pose interpolated linearly between rows (heading and angles unwrapped).
  struct Pose {
    Vec2 position_m;
    double heading_rad, steer_rad;
    std::array<double, 3> wheel_angle_rad;
  };
  Pose pose_at(double time_s) const;
};

// Reads one run directory.
RunTrack load_run(const std::filesystem::path& run_dir);
// A run directory gives one track; a compare directory (sub-directories with
// a trajectory.csv, in the order thesis, exact, bullet, then by name) gives
// several. Throws InputError when `dir` holds neither.
std::vector<RunTrack> load_runs(const std::filesystem::path& dir);

}  // namespace trike::render
