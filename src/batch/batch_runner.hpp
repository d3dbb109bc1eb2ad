#pragma once
// Running a batch plan: every (run, plant) pair of this shard, on a pool of
// threads, each pair independent and deterministic, so results do not
// depend on the number of threads or shards.
//
// Output directory:
//   DIR/batch.json                  the whole plan (ids, swept values, plants) and this shard
//   DIR/runs/<id>/scene.toml        the resolved scene: `trike run` it to reproduce the run
//   DIR/runs/<id>/<plant>/          trajectory.csv, summary.json, scene.toml (as `trike run`;
//                                   no trajectory.csv with Outputs::Summary)
//   DIR/runs/<id>/<plant>/result.json   the row's completion marker, written last
//   DIR/results.csv, DIR/results.json   one row per run and plant of this shard
// Every file is written to a temporary name and renamed, and the marker comes
// last, so a killed batch leaves no half-written result that looks complete;
// --resume skips exactly the pairs that have a marker.

#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "batch/batch_plan.hpp"
#include "batch/batch_results.hpp"

namespace trike::batch {

// The I-th of N disjoint slices: run index i belongs to shard i mod N.
struct ShardSpec {
  std::size_t index = 0;
  std::size_t count = 1;
  bool contains(std::size_t run_index) const { return run_index % count == index; }
};

// "I/N" (0 <= I < N). "N" or "/N" takes I from `array_task_id` (the value of
// $SLURM_ARRAY_TASK_ID, if set). Throws InputError otherwise.
ShardSpec parse_shard(const std::string& text, const std::optional<std::string>& array_task_id);

struct BatchProgress {
  std::size_t done = 0;      // pairs finished in this invocation
  std::size_t to_run = 0;    // pairs this invocation runs (skipped ones excluded)
  std::size_t failed = 0;    // finished pairs that are not ok()
  std::chrono::duration<double> elapsed{0.0};
};

// What each pair writes: Full as `trike run` does; Summary all but the
// trajectory (so no deviation from Bullet either, which is computed from the
// trajectories). A directory keeps the mode it was started with.
enum class Outputs { Full, Summary };
Outputs parse_outputs(const std::string& text);  // "full" or "summary"; InputError otherwise
const char* to_string(Outputs outputs);

struct BatchOptions {
  std::vector<std::string> plants;  // factory names, in column order
  unsigned jobs = 1;                // worker threads
  ShardSpec shard;
  bool resume = false;              // skip pairs whose marker exists
  Outputs outputs = Outputs::Full;
  std::string out_dir;
  // Called after each pair, from a worker thread, one call at a time.
  std::function<void(const BatchProgress&)> on_progress;
};

struct BatchReport {
  std::vector<ResultRow> rows;  // this shard's rows, run index then plant order
  std::size_t executed = 0;     // pairs run by this invocation
  std::size_t skipped = 0;      // pairs already complete (--resume)
  bool all_ok() const;
};

// Checks the options (plants known, jobs >= 1, DIR free or holding this same
// batch) and throws InputError before writing anything; then runs, writes
// the results and returns them. A failing pair is a row, not an exception;
// I/O failures throw std::runtime_error after the other pairs have finished.
BatchReport run_batch(const BatchPlan& plan, const BatchOptions& options);

// Joins shard directories (of one plan) into `out_dir`: run directories are
// hard-linked (copied across file systems), results rebuilt for the whole
// plan. A run no shard completed is a "not_run" row. Throws InputError when
// the directories hold different plans.
BatchReport merge_batches(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

// Rebuilds the rows of `run_indices` from the markers in `out_dir` (plus the
// deviations from Bullet when "bullet" is among the plants).
std::vector<ResultRow> collect_rows(const std::string& out_dir, const nlohmann::json& manifest,
                                    const std::vector<std::size_t>& run_indices);

}  // namespace trike::batch
