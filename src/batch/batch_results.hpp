#pragma once
// One row per run and plant: what results.csv / results.json hold, the
// per-run completion marker (runs/<id>/<plant>/result.json) they are built
// from, and the deviations of a plant's trajectory from Bullet's.
//
// results.csv columns, in order:
//   id, scene, plant, <swept keys...>, outcome, reach_time_s, min_clearance_m,
//   path_length_m, final_position_error_m, max_abs_drive_torque_Nm, steps,
//   expect_held, reason, max_position_deviation_from_bullet_m,
//   final_position_deviation_from_bullet_m, reach_time_deviation_from_bullet_s,
//   infeasible_accel_rms_mps2, forward_speed_reversals, stops,
//   heading_turned_rad, wall_time_s
// wall_time_s is last so that determinism checks can drop it (`cut`).
// The *_deviation_from_bullet_* columns are runner/compare.hpp's metrics of
// the plant's run against Bullet's, with its sign convention (plant minus
// Bullet), the same numbers `trike compare` writes to compare.json.
// Empty cells: no value (not reached, no obstacles, no [expect], no Bullet
// run to compare with). outcome is one of the runner's outcomes, "error"
// (exception or invalid resolved scene; reason says why) or "not_run".

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runner/compare.hpp"

namespace trike::batch {

struct ResultRow {
  std::size_t index = 0;
  std::string id;
  std::string scene;                // the base scene's name
  std::string plant;
  std::vector<std::string> values;  // per axis column
  std::string outcome;              // reached|collided|trapped|timeout|diverged|error|not_run
  std::string reason;               // why it ended; [expect] failures appended
  std::optional<double> reach_time_s;
  std::optional<double> min_clearance_m;
  std::optional<double> path_length_m;
  std::optional<double> final_position_error_m;
  std::optional<double> max_abs_drive_torque_Nm;
  std::optional<int> steps;
  std::optional<bool> expect_held;       // none without [expect]
  std::optional<std::string> expected_outcome;
  // Against the Bullet run of the same scene (runner/compare.hpp's path_deviation):
  std::optional<double> max_position_deviation_from_bullet_m;    // max |CM - CM_bullet| over aligned rows
  std::optional<double> final_position_deviation_from_bullet_m;  // at the last aligned row
  std::optional<double> reach_time_deviation_from_bullet_s;      // reach time minus Bullet's, both reached
  // Motion quality (RunSummary): empty for runs that did not happen.
  std::optional<double> infeasible_accel_rms_mps2;
  std::optional<int> forward_speed_reversals;
  std::optional<int> stops;
  std::optional<double> heading_turned_rad;
  std::optional<double> wall_time_s;

  // Ran to an end that is not a failure: not "error"/"not_run", not
  // "diverged" unless [expect] asked for it, and [expect] (if any) held.
  bool ok() const;
};

std::vector<std::string> results_columns(const std::vector<std::string>& axis_columns);
std::string results_csv(const std::vector<std::string>& axis_columns, const std::vector<ResultRow>& rows);
nlohmann::json results_json(const std::vector<std::string>& axis_columns, const std::vector<std::string>& plants,
                            const std::vector<ResultRow>& rows);

// The completion marker: every field of the row but the deviations.
nlohmann::json marker_json(const ResultRow& row);
// Reads a marker back; nullopt when the file is missing or not a complete
// marker of run `id` on `plant` (a file cut short is treated as absent).
std::optional<ResultRow> read_marker(const std::string& path, const std::string& id, const std::string& plant);

// CSV cell: quoted (with "" for ") when it holds a comma, quote or newline.
std::string csv_cell(const std::string& text);

// CM positions of a trajectory.csv (columns t_s, x_m, y_m; heading and
// torque left empty). Throws std::runtime_error when the file cannot be read
// or lacks the columns, InputError for a cell that is not a finite number.
PathSamples read_trajectory_points(const std::string& path);

// Fills the deviation fields of `row` from the two trajectories
// (path_deviation of the plant's against Bullet's).
void set_bullet_deviations(ResultRow& row, const PathSamples& plant, const PathSamples& bullet,
                           const std::optional<double>& bullet_reach_time_s);

}  // namespace trike::batch
