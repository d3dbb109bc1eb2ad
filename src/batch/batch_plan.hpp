#pragma once
// The run list of a batch: plain scene files, and sweeps over scene keys.
//
// A sweep file (TOML):
//   base = "../scenes/fig5_1b.toml"      # the scene swept, relative to the sweep file
//   [axes]                               # one entry per scene key, as a dotted path
//   "start.heading_deg" = [0.0, 45.0, 90.0]
//   "controller.stiffness_N_per_m" = { from = 0.5, to = 1.5, count = 3 }
//   "repulsion.damping" = { from = 0.5, to = 2.0, step = 0.5 }
//   "obstacles[0].radius_m" = [1.0, 1.5]  # an element of an array of tables
//   [random_obstacles]                   # optional: circles added to the base's obstacles
//   count = 6
//   radius_m = [0.3, 0.8]
//   keep_out_m = 1.0                     # around start and goal (default 1 m)
//   area = { x = [1.0, 10.0], y = [1.0, 10.0] }  # default: the box spanned by start and goal
//   seeds = [1, 2, 3]                    # an axis "random_obstacles.seed"; or fields = N (seeds
//                                        # seed, seed + 1, ...), or seed = S (one field)
//   [expect]                             # optional: checked on every run (the base's own
//   outcome = "reached"                  # [expect] is dropped: it describes the base scene)
// Axis keys may also address the random field ("random_obstacles.count").
// The run list is the cartesian product of the axes; axes are taken in the
// order of their keys (alphabetical, as TOML tables are unordered), the last
// one varying fastest; "random_obstacles.seed" sorts among them.
//
// Overrides are applied to the base scene's parsed TOML table, and the result
// goes through the scene loader, so a swept value is checked, and its error
// worded, exactly as if it had been written in the scene file. A run whose
// resolved scene is invalid stays in the list with its error.
//
// Run ids: zero-padded index "-" 8 hex digits of a 64-bit FNV-1a hash of the
// resolved scene's physics (its TOML without name, description and source,
// and without the keys that hold their default value), e.g. "0007-3fa2c91b".
// The index makes ids sort in run order; the hash makes an id name what was
// run. Leaving defaults out means that a new scene key, at its default, moves
// no existing id, nor the regression bounds keyed by them.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scene/input_error.hpp"
#include "scene/scene.hpp"

namespace trike::batch {

// Runs in one batch (scene files plus every sweep's product of axes), checked
// before any run is resolved (scenes/README.md, "Limits").
inline constexpr std::size_t kMaxBatchRuns = 100'000;
// Obstacles summed over a batch's runs (base obstacles plus the largest
// random field, per run), checked before any run is resolved. Planning holds
// one resolved run at a time (a run's scene is resolved again when it starts),
// so this bounds the batch's work, not its memory.
inline constexpr std::size_t kMaxBatchObstacles = 5'000'000;

struct SweepSource;  // a parsed sweep file (batch_plan.cpp)

// A run as planned: its id, labels and what resolving it gave, but not its
// resolved scene, which BatchPlan::resolve rebuilds (random obstacles
// included, from the same seed) when the run starts.
struct BatchRun {
  std::size_t index = 0;
  std::string id;
  std::string scene_label;           // the base scene's name
  std::vector<std::string> values;   // per BatchPlan::axis_columns; "" where this run does not sweep that key
  bool resolves = false;             // the scene resolved (else `error` says why)
  std::string error;                 // why the scene did not resolve (names runs/<id>/scene.toml)
  std::optional<std::string> expected_outcome;  // the resolved scene's expect.outcome
  double control_periods = 0.0;      // duration_s / control_period_s of the resolved scene
};

// A run's resolved scene, built on demand.
struct ResolvedRun {
  std::optional<Scene> scene;        // resolved scene; nullopt when it did not resolve
  std::string scene_toml;            // written as runs/<id>/scene.toml (the resolved scene, or the text that failed)
  std::string error;                 // why the scene did not resolve (names runs/<id>/scene.toml)
};

struct BatchPlan {
  std::vector<std::string> axis_columns;  // union of the sweeps' axis keys, in order of first appearance
  std::vector<BatchRun> runs;             // index order

  // Resolves run `index` exactly as planning did (same scene, text and error).
  ResolvedRun resolve(std::size_t index) const;

  // Where each run comes from: a scene file's scene, or a sweep and the
  // run's position in its product of axes.
  struct Recipe {
    std::shared_ptr<const Scene> scene;         // a scene file's run
    std::shared_ptr<const SweepSource> sweep;   // else a sweep's run
    std::size_t position = 0;                   // in the sweep's product of axes
  };
  std::vector<Recipe> recipes;                  // per run, index order
};

// One run per scene file (in order), then each sweep's runs (in order).
// Throws InputError for unreadable or invalid scene files, sweep files and
// base scenes (file, line and key named); not for invalid swept values.
BatchPlan plan_batch(const std::vector<std::string>& scene_paths, const std::vector<std::string>& sweep_paths);

// 64-bit FNV-1a of `text`, as 16 lowercase hex digits.
std::string fnv1a_hex(const std::string& text);

// A sweep file's axes: key -> values as they appear in results.csv, in run
// order of that axis. Exposed for tests.
struct SweepAxisPreview {
  std::string key;
  std::vector<std::string> values;
};
std::vector<SweepAxisPreview> sweep_axes(const std::string& sweep_path);

}  // namespace trike::batch
