#pragma once
// compare.json: one scene's closed-loop runs on several plants, compared
// (written by `trike compare`, returned by the Python module's trike.compare):
//   "scene", "plants": [names], "runs": {plant: {outcome, reason, reach_time_s,
//   min_clearance_m, path_length_m, final_position_error_m, steps,
//   infeasible_accel_rms_mps2, forward_speed_reversals, stops, heading_turned_rad}},
//   "pairs": [{"plants": [a, b], "aligned_rows", "position_rms_m",
//     "position_max_m", "heading_rms_rad", "reach_time_difference_s" (b - a,
//     null unless both reached), "drive_torque_rms_difference_Nm"}],
//     every listed plant against bullet (every pair when bullet is not listed);
//     rows are time-aligned by control period (same t on every plant) up to
//     the shorter run;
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

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/runner.hpp"

namespace trike {

// compare.json for the runs of `plants` (each a key of `results`), in order.
nlohmann::json compare_json(const std::string& scene_name, const std::vector<std::string>& plants,
                            const std::map<std::string, RunResult>& results,
                            const std::vector<std::string>& laws = {});

}  // namespace trike
