#pragma once
// The comparison metrics of trike: one run against another of the same
// scene, used by `trike compare` (compare.json) and `trike batch`
// (results.csv, results.json), so both report the same numbers.
//
// Sign convention (every signed difference in compare.json, results.csv
// and results.json): a difference is the run minus its reference, the
// reference being Bullet's run of the same scene (in compare.json the second
// plant of a pair). A positive reach-time difference means the run reached
// the goal later than Bullet did.
//
// compare.json: one scene's closed-loop runs on several plants, compared
// (written by `trike compare`, returned by the Python module's trike.compare):
//   "scene", "plants": [names], "runs": {plant: {outcome, reason, reach_time_s,
//   min_clearance_m, path_length_m, final_position_error_m, steps,
//   infeasible_accel_rms_mps2, forward_speed_reversals, stops, heading_turned_rad}},
//   "pairs": [{"plants": [a, b], "aligned_rows", "position_rms_m",
//     "position_max_m", "heading_rms_rad", "reach_time_difference_s" (a - b,
//     null unless both reached), "drive_torque_rms_difference_Nm"}],
//     every listed plant against bullet (every pair when bullet is not listed);
//     rows are time-aligned by control period (same t on every plant) up to
//     the shorter run (path_deviation below);
//   "bullet": {"max_lateral_slip_mps", "contact_G_vs_block_b_rms_N" (per wheel
//     and component), "contact_G_vs_block_b_rms_rear_side_sum_N" (the rear
//     side forces summed, the split being indeterminate in the planar model,
//     eq. 3.55), "accel_residual_rms_mps2" (realized minus commanded CM
//     acceleration, world frame), "accel_cmd_rms_mps2" (its scale),
//     "accel_residual_vs_feasible_rms_mps2" (realized minus the command's
//     feasible part), "accel_residual_vs_block_b_input_rms_mps2" (realized
//     minus what Block B was given), "contact_G_vs_block_b_feasible_rms_N"
//     (and "..._rear_side_sum_N": G against Block B fed the feasible part)};
//   "bullet_runs": {run name: its "bullet" block} for every Bullet run.
// With `laws` (trike compare --laws) the runs are named <plant>-<law>:
// "laws" lists them, pairs are taken within a law (against bullet-<law>),
// and "bullet" is written only when there is a single Bullet run.

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike {

// A run's path as the metrics read it, one sample per row (control period):
// from a RunResult in memory, or from a recorded trajectory.csv (whose
// numbers read back to the same doubles). heading_rad and drive_torque_Nm
// may be left empty (a reader that needs positions only); the metrics of an
// empty column are then absent.
struct PathSamples {
  std::vector<double> t_s, x_m, y_m;    // CM position (world frame)
  std::vector<double> heading_rad;      // unwrapped heading, or empty
  std::vector<double> drive_torque_Nm;  // tau_1 applied, or empty
};
PathSamples path_samples(const std::vector<RunRecord>& rows);

// Two runs' rows paired by index while their times agree (both runs step
// the same control period; the tolerance allows for the decimal round trip
// of a recorded t_s, far below any period), up to the shorter run.
inline constexpr double kAlignedTimeTolerance_s = 1e-9;

// The deviation of `run` from `reference` over their aligned rows.
struct PathDeviation {
  std::size_t aligned_rows = 0;
  double position_rms_m = 0.0;                           // RMS of |CM - CM_ref|; 0 without aligned rows
  std::optional<double> position_max_m;                  // max |CM - CM_ref|; none without aligned rows
  std::optional<double> position_final_m;                // |CM - CM_ref| at the last aligned row
  std::optional<double> heading_rms_rad;                 // RMS of heading - heading_ref wrapped to [-pi, pi]
  std::optional<double> drive_torque_rms_difference_Nm;  // RMS of tau_1 - tau_1_ref
};
PathDeviation path_deviation(const PathSamples& run, const PathSamples& reference);

// Reach time of the run minus the reference's (the sign convention above);
// none unless both reached.
std::optional<double> reach_time_difference_s(const std::optional<double>& run_s,
                                              const std::optional<double>& reference_s);

// compare.json for the runs of `plants` (each a key of `results`), in order.
nlohmann::json compare_json(const std::string& scene_name, const std::vector<std::string>& plants,
                            const std::map<std::string, RunResult>& results,
                            const std::vector<std::string>& laws = {});

}  // namespace trike
