#pragma once
// Regression bounds: for each (run id, plant) the outcome and an interval
// per measured quantity, written from a measured batch with a stated margin
// and checked against later batches, so that a change in the physics that
// moves an outcome or a metric beyond its margin is caught.
//
// File (TOML), one table per row:
//   [[run]]
//   id = "0000-3fa2c91b"
//   scene = "fig5_1a"                 # for the reader; not checked
//   plant = "thesis"
//   outcome = "reached"
//   reach_time_s = [76.4, 78.0]       # measured 77.2; margin 1% + 0.1 s
// A quantity without an interval is not checked. The ids carry a hash of the
// resolved scene, so a scene that changed shows up as a run without bounds:
// measure again.

#include <string>
#include <vector>

#include "batch/batch_results.hpp"

namespace trike::batch {

// Interval around a measured value v: v -+ (relative |v| + absolute).
struct BoundMargin {
  const char* quantity;
  double relative;
  double absolute;
  const char* unit;
};
const std::vector<BoundMargin>& bound_margins();

// The bounds file for `rows` (all of which should be ok()), with the
// measured values and the margins as comments. `header` is put first, as
// comment lines.
std::string bounds_toml(const std::vector<ResultRow>& rows, const std::string& header);

// Every violation as one line ("0003-1a2b3c4d fig5_4a on exact: reach_time_s
// 81.2 outside [76.4, 78.0]"), including rows without bounds and bounds
// without rows. Empty when everything held. Throws InputError for a bad file.
std::vector<std::string> check_bounds(const std::string& bounds_path, const std::vector<ResultRow>& rows);

}  // namespace trike::batch
