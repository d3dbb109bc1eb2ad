#include "batch/batch_runner.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <cstdint>

#include "recording/atomic_file.hpp"
#include "recording/output_path.hpp"
#include "recording/run_dir.hpp"
#include "runner/outcome.hpp"
#include "runner/plant_factory.hpp"
#include "runner/plant_registry.hpp"
#include "runner/runner.hpp"

namespace trike::batch {

namespace {

namespace fs = std::filesystem;
constexpr const char* kManifestFormat = "trike-batch-1";

fs::path run_dir(const std::string& out_dir, const std::string& id) { return fs::path(out_dir) / "runs" / id; }
fs::path marker_path(const std::string& out_dir, const std::string& id, const std::string& plant) {
  return run_dir(out_dir, id) / plant / "result.json";
}

nlohmann::json manifest_json(const BatchPlan& plan, const std::vector<std::string>& plants, const ShardSpec& shard,
                             Outputs outputs) {
  nlohmann::json runs = nlohmann::json::array();
  for (const BatchRun& r : plan.runs)
    runs.push_back({{"index", r.index}, {"id", r.id}, {"scene", r.scene_label}, {"values", r.values}});
  return {{"format", kManifestFormat},
          {"plants", plants},
          {"axes", plan.axis_columns},
          {"runs", runs},
          {"outputs", to_string(outputs)},
          {"shard", {{"index", shard.index}, {"count", shard.count}}}};
}

bool same_plan(const nlohmann::json& a, const nlohmann::json& b) {
  return a.at("plants") == b.at("plants") && a.at("axes") == b.at("axes") && a.at("runs") == b.at("runs");
}
// Manifests written before --outputs existed hold full outputs.
std::string outputs_of(const nlohmann::json& manifest) { return manifest.value("outputs", std::string("full")); }

std::optional<nlohmann::json> read_manifest(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "batch.json", std::ios::binary);
  if (!in) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (j.value("format", "") != kManifestFormat || !j.contains("runs") || !j.contains("plants") || !j.contains("axes"))
      return std::nullopt;
    return j;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// A run id as plan_batch makes it: the zero-padded run index, '-', a hex
// hash ("0007-3fa2c4d1"). Ids read from disk are checked against this form
// before they name a directory, so that no id ("../../x", "/etc") reaches
// outside --out.
bool is_run_id(const std::string& id, std::size_t index) {
  const std::size_t dash = id.find('-');
  if (dash == std::string::npos || dash < 1 || dash > 20 || id.size() - dash - 1 < 1 || id.size() - dash - 1 > 16)
    return false;
  for (std::size_t k = 0; k < id.size(); ++k) {
    const char c = id[k];
    const bool ok = k < dash ? (c >= '0' && c <= '9') : k == dash || (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
    if (!ok) return false;
  }
  std::size_t value = 0;
  for (std::size_t k = 0; k < dash; ++k) {
    if (value > (SIZE_MAX - 9) / 10) return false;
    value = value * 10 + static_cast<std::size_t>(id[k] - '0');
  }
  return value == index;
}

// A manifest read from a shard is untrusted: every run id, index and plant
// name is checked before any of them becomes a path under --out.
void validate_manifest(const nlohmann::json& m, const std::string& dir) {
  const std::string file = (fs::path(dir) / "batch.json").string();
  auto bad = [&](const std::string& what) { throw InputError("--merge: " + printable(file) + ": " + what); };
  if (!m.at("plants").is_array() || m.at("plants").empty()) bad("plants: expected a list of plant names");
  std::vector<std::string> seen;
  for (const nlohmann::json& p : m.at("plants")) {
    const auto& known = plant_names();
    if (!p.is_string() || std::find(known.begin(), known.end(), p.get<std::string>()) == known.end())
      bad("plants: " + printable(p.dump()) + " is not a plant name");
    if (std::find(seen.begin(), seen.end(), p.get<std::string>()) != seen.end()) bad("plants: " + p.dump() + " is listed twice");
    seen.push_back(p.get<std::string>());
  }
  if (!m.at("axes").is_array()) bad("axes: expected a list");
  const nlohmann::json& runs = m.at("runs");
  if (!runs.is_array()) bad("runs: expected a list");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& r = runs[i];
    const std::string where = "runs[" + std::to_string(i) + "]";
    if (!r.is_object() || !r.contains("index") || !r.contains("id") || !r.contains("scene") || !r.contains("values"))
      bad(where + ": expected index, id, scene and values");
    if (!r.at("index").is_number_unsigned() || r.at("index").get<std::size_t>() != i)
      bad(where + ".index: expected " + std::to_string(i));
    if (!r.at("id").is_string() || !is_run_id(r.at("id").get<std::string>(), i))
      bad(where + ".id: " + printable(r.at("id").dump()) + " is not the run id of run " + std::to_string(i) +
          " (expected the zero-padded index, '-', hex digits)");
    if (!r.at("scene").is_string()) bad(where + ".scene: expected a string");
    if (!r.at("values").is_array() || r.at("values").size() != m.at("axes").size() ||
        !std::all_of(r.at("values").begin(), r.at("values").end(), [](const nlohmann::json& v) { return v.is_string(); }))
      bad(where + ".values: expected one string per axis");
  }
}

const std::vector<std::string> kTopFiles = {"batch.json", "results.csv", "results.json"};
const std::vector<std::string> kRunFiles = {"scene.toml"};
const std::vector<std::string> kPlantFiles = {"trajectory.csv", "summary.json", "scene.toml", "result.json"};

// The temporaries a killed batch or merge left in DIR (only names this
// program writes, only in the directories of `manifest`'s runs).
void remove_stale_temporaries_of(const std::string& out_dir, const nlohmann::json& manifest) {
  remove_stale_temporaries(out_dir, kTopFiles);
  const auto plants = manifest.at("plants").get<std::vector<std::string>>();
  for (const nlohmann::json& run : manifest.at("runs")) {
    const fs::path dir = run_dir(out_dir, run.at("id").get<std::string>());
    std::error_code ec;
    if (!fs::is_directory(fs::symlink_status(dir, ec))) continue;
    remove_stale_temporaries(dir.string(), kRunFiles);
    for (const std::string& plant : plants) remove_stale_temporaries((dir / plant).string(), kPlantFiles);
  }
}

// DIR must not exist, be empty, or hold the batch `manifest` describes.
void check_out_dir(const std::string& out_dir, const nlohmann::json& manifest) {
  std::error_code ec;
  if (!fs::exists(out_dir, ec)) return;
  if (!fs::is_directory(out_dir, ec)) throw InputError("--out: " + out_dir + " exists and is not a directory");
  // A batch killed while writing its first batch.json leaves only that
  // file's temporary: ours, stale, and nothing a resume could use.
  remove_stale_temporaries(out_dir, kTopFiles);
  // Empty, or holding only the writability probe of a process killed
  // inside check_output_directory.
  bool empty = true;
  for (const fs::directory_entry& e : fs::directory_iterator(out_dir, ec))
    if (e.path().filename().string().rfind(".trike-write-probe.", 0) != 0) empty = false;
  if (empty && !ec) return;
  const std::optional<nlohmann::json> existing = read_manifest(out_dir);
  if (!existing)
    throw InputError("--out: " + out_dir + " is not empty and holds no batch (no readable batch.json); give a new directory");
  if (!same_plan(*existing, manifest))
    throw InputError("--out: " + out_dir + " holds a different batch (other runs, swept keys or plants); give a new directory");
  if (outputs_of(*existing) != outputs_of(manifest))
    throw InputError("--outputs " + outputs_of(manifest) + ": " + out_dir + " holds a batch with --outputs " +
                     outputs_of(*existing) + "; give that, or a new directory");
}

void write_outputs(const std::string& out_dir, const nlohmann::json& manifest, const std::vector<ResultRow>& rows) {
  const auto axes = manifest.at("axes").get<std::vector<std::string>>();
  const auto plants = manifest.at("plants").get<std::vector<std::string>>();
  write_file_atomically((fs::path(out_dir) / "results.csv").string(), results_csv(axes, rows));
  write_file_atomically((fs::path(out_dir) / "results.json").string(), results_json(axes, plants, rows).dump(2) + "\n");
}

ResultRow base_row(const BatchRun& run, const std::string& plant) {
  ResultRow row;
  row.index = run.index;
  row.id = run.id;
  row.scene = run.scene_label;
  row.plant = plant;
  row.values = run.values;
  row.expected_outcome = run.expected_outcome;
  return row;
}

struct PairOutcome {
  ResultRow row;
  std::optional<std::string> io_error;
};

// One (run, plant) pair: simulate, write its directory, then its marker.
// The run's scene is resolved here, when the pair starts, and dropped after.
PairOutcome run_pair(const BatchPlan& plan, const BatchRun& run, const std::string& plant_name, const std::string& out_dir,
                     Outputs outputs) {
  const auto started = std::chrono::steady_clock::now();
  PairOutcome out{base_row(run, plant_name), std::nullopt};
  ResultRow& row = out.row;
  std::optional<RunResult> result;
  std::optional<Scene> resolved;
  if (!run.resolves) {
    row.outcome = "error";
    row.reason = run.error;
  } else {
    try {
      resolved = std::move(plan.resolve(run.index).scene);
      if (!resolved) throw std::logic_error("run " + run.id + " resolved when planned but not when run");
      const Scene& scene = *resolved;
      std::unique_ptr<Plant> plant = make_plant(plant_name, scene);
      std::unique_ptr<ObstacleSensor> sensor = make_sensor(scene);
      ThesisController controller = make_controller(scene);
      result = run_closed_loop(scene, *plant, *sensor, controller);
      const RunSummary& s = result->summary;
      row.outcome = to_string(s.outcome);
      row.reason = s.reason.value_or("");
      row.reach_time_s = s.reach_time_s;
      row.min_clearance_m = s.min_clearance_m;
      row.path_length_m = s.path_length_m;
      row.final_position_error_m = s.final_position_error_m;
      row.max_abs_drive_torque_Nm = s.max_abs_drive_torque_Nm;
      row.steps = s.steps;
      row.infeasible_accel_rms_mps2 = s.infeasible_accel_rms_mps2;
      row.forward_speed_reversals = s.forward_speed_reversals;
      row.stops = s.stops;
      row.heading_turned_rad = s.heading_turned_rad;
      if (const auto check = check_expectations(scene.expect, s)) {
        row.expect_held = check->held;
        std::string failures;
        for (const auto& f : check->failures) failures += (failures.empty() ? "" : "; ") + f;
        if (!failures.empty()) row.reason += (row.reason.empty() ? "" : " | ") + std::string("expect: ") + failures;
      }
    } catch (const std::exception& e) {
      result.reset();
      row = base_row(run, plant_name);
      row.outcome = "error";
      row.reason = e.what();
    }
  }
  try {
    const fs::path dir = run_dir(out_dir, run.id) / plant_name;
    if (result) {
      write_run_dir(dir.string(), *resolved, *result, plant_settings_json(plant_name, *resolved),
                    outputs == Outputs::Full);
    } else {
      fs::create_directories(dir);
    }
    row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    write_file_atomically((dir / "result.json").string(), marker_json(row).dump(2) + "\n");
  } catch (const std::exception& e) {
    out.io_error = e.what();
  }
  return out;
}

// Files of one plant directory, the marker last, so that a merge killed
// halfway leaves no marker without its files.
void link_plant_dir(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::create_directories(to);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(from))
    if (e.is_regular_file() && !e.is_symlink() && e.path().filename() != "result.json" &&
        e.path().filename().string().find(kTemporaryInfix) == std::string::npos)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  files.push_back(from / "result.json");
  for (const fs::path& f : files) {
    std::error_code ec;
    fs::create_hard_link(f, to / f.filename(), ec);
    if (ec) copy_file_atomically(f, to / f.filename());
  }
}

// Rough relative cost of one control period on each plant (the registry's),
// used only to start the longest pairs first (so that no worker is left with
// a long pair while the others idle at the end); results do not depend on it.
double cost_per_period(const std::string& plant) {
  if (const PlantDescriptor* d = find_plant_descriptor(plant)) return d->relative_cost_per_period;
  return 10.0;
}

}  // namespace

Outputs parse_outputs(const std::string& text) {
  if (text == "full") return Outputs::Full;
  if (text == "summary") return Outputs::Summary;
  throw InputError("--outputs: unknown value '" + text + "' (valid: full, summary)");
}

const char* to_string(Outputs outputs) { return outputs == Outputs::Summary ? "summary" : "full"; }

ShardSpec parse_shard(const std::string& text, const std::optional<std::string>& array_task_id) {
  auto number = [&](const std::string& s, const char* what) -> std::size_t {
    if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) || s.size() > 9)
      throw InputError(std::string("--shard: ") + what + " '" + s + "' is not a non-negative integer (expected I/N)");
    return static_cast<std::size_t>(std::stoul(s));
  };
  const auto slash = text.find('/');
  const std::string count_text = slash == std::string::npos ? text : text.substr(slash + 1);
  ShardSpec shard;
  shard.count = number(count_text, "N");
  if (shard.count == 0) throw InputError("--shard: N must be >= 1");
  if (slash != std::string::npos && slash > 0) {
    shard.index = number(text.substr(0, slash), "I");
  } else {
    if (!array_task_id)
      throw InputError("--shard " + text + ": no shard index I given and SLURM_ARRAY_TASK_ID is not set (expected I/N)");
    shard.index = number(*array_task_id, "SLURM_ARRAY_TASK_ID");
  }
  if (shard.index >= shard.count)
    throw InputError("--shard: I = " + std::to_string(shard.index) + " must be < N = " + std::to_string(shard.count));
  return shard;
}

bool BatchReport::all_ok() const {
  return std::all_of(rows.begin(), rows.end(), [](const ResultRow& r) { return r.ok(); });
}

std::vector<ResultRow> collect_rows(const std::string& out_dir, const nlohmann::json& manifest,
                                    const std::vector<std::size_t>& run_indices) {
  const auto plants = manifest.at("plants").get<std::vector<std::string>>();
  const nlohmann::json& runs = manifest.at("runs");
  // The deviations come from the trajectories, which summary outputs lack.
  const bool with_bullet =
      std::find(plants.begin(), plants.end(), "bullet") != plants.end() && outputs_of(manifest) == "full";
  std::vector<ResultRow> rows;
  for (std::size_t index : run_indices) {
    const nlohmann::json& run = runs.at(index);
    const std::string id = run.at("id").get<std::string>();
    const std::size_t first = rows.size();
    for (const std::string& plant : plants) {
      std::optional<ResultRow> marker = read_marker(marker_path(out_dir, id, plant).string(), id, plant);
      if (marker) {
        rows.push_back(*marker);
      } else {
        ResultRow r;
        r.index = index;
        r.id = id;
        r.scene = run.at("scene").get<std::string>();
        r.plant = plant;
        r.values = run.at("values").get<std::vector<std::string>>();
        r.outcome = "not_run";
        r.reason = "no complete result in " + (run_dir(out_dir, id) / plant).string();
        rows.push_back(r);
      }
    }
    if (!with_bullet) continue;
    auto simulated = [](const ResultRow& r) { return r.outcome != "error" && r.outcome != "not_run"; };
    const auto bullet = std::find_if(rows.begin() + static_cast<std::ptrdiff_t>(first), rows.end(),
                                     [](const ResultRow& r) { return r.plant == "bullet"; });
    if (bullet == rows.end() || !simulated(*bullet)) continue;
    std::optional<PathSamples> bullet_points;
    try {
      bullet_points = read_trajectory_points((run_dir(out_dir, id) / "bullet" / "trajectory.csv").string());
    } catch (const InputError&) {
      throw;  // a corrupt trajectory (from a shard): bad input
    } catch (const std::exception&) {
      continue;  // no trajectory to compare with: the columns stay empty
    }
    const std::optional<double> bullet_reach = bullet->reach_time_s;
    for (std::size_t k = first; k < rows.size(); ++k) {
      if (rows[k].plant == "bullet" || !simulated(rows[k])) continue;
      try {
        const PathSamples points =
            read_trajectory_points((run_dir(out_dir, id) / rows[k].plant / "trajectory.csv").string());
        set_bullet_deviations(rows[k], points, *bullet_points, bullet_reach);
      } catch (const InputError&) {
        throw;
      } catch (const std::exception&) {
      }
    }
  }
  return rows;
}

BatchReport run_batch(const BatchPlan& plan, const BatchOptions& options) {
  if (options.plants.empty()) throw InputError("--plants: give at least one plant");
  for (const std::string& p : options.plants) {
    const auto& known = plant_names();
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      std::string valid;
      for (const auto& n : known) valid += (valid.empty() ? "" : ", ") + n;
      throw InputError("--plants: unknown plant '" + p + "' (valid: " + valid + ")");
    }
    if (std::count(options.plants.begin(), options.plants.end(), p) > 1)
      throw InputError("--plants: '" + p + "' is given twice");
  }
  // One thread per job: beyond 256 a typo would spawn thousands of threads.
  if (options.jobs < 1 || options.jobs > 256)
    throw InputError("--jobs: expected an integer in [1, 256] (0 on the command line: one per core), got " +
                     std::to_string(options.jobs));
  if (options.shard.count < 1 || options.shard.index >= options.shard.count) throw InputError("--shard: I must be < N");
  if (options.out_dir.empty()) throw InputError("--out: give an output directory");
  const nlohmann::json manifest = manifest_json(plan, options.plants, options.shard, options.outputs);
  check_out_dir(options.out_dir, manifest);
  remove_stale_temporaries_of(options.out_dir, manifest);

  // batch.json before anything else in DIR: a batch killed at any moment
  // leaves DIR empty or holding its manifest, so --resume accepts it.
  fs::create_directories(options.out_dir);
  write_file_atomically((fs::path(options.out_dir) / "batch.json").string(), manifest.dump(2) + "\n");
  fs::create_directories(fs::path(options.out_dir) / "runs");

  // The pairs to run, in plan order; each run's scene.toml written up front
  // (once per run, so that workers never write the same file).
  std::vector<std::size_t> shard_runs;
  std::vector<std::pair<std::size_t, std::size_t>> pending;  // (run index, plant index)
  BatchReport report;
  for (const BatchRun& run : plan.runs) {
    if (!options.shard.contains(run.index)) continue;
    shard_runs.push_back(run.index);
    bool any = false;
    for (std::size_t p = 0; p < options.plants.size(); ++p) {
      if (options.resume &&
          read_marker(marker_path(options.out_dir, run.id, options.plants[p]).string(), run.id, options.plants[p])) {
        ++report.skipped;
        continue;
      }
      pending.emplace_back(run.index, p);
      any = true;
    }
    if (any) {
      fs::create_directories(run_dir(options.out_dir, run.id));
      write_file_atomically((run_dir(options.out_dir, run.id) / "scene.toml").string(),
                           plan.resolve(run.index).scene_toml);
    }
  }

  // Longest first; ties keep plan order.
  auto estimated_cost = [&](const std::pair<std::size_t, std::size_t>& pair) {
    const BatchRun& run = plan.runs[pair.first];
    if (!run.resolves) return 0.0;
    return run.control_periods * cost_per_period(options.plants[pair.second]);
  };
  std::stable_sort(pending.begin(), pending.end(),
                   [&](const auto& a, const auto& b) { return estimated_cost(a) > estimated_cost(b); });

  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  BatchProgress progress;
  progress.to_run = pending.size();
  std::vector<std::string> io_errors;
  const auto started = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (std::size_t k = next++; k < pending.size(); k = next++) {
      const auto [run_index, plant_index] = pending[k];
      const PairOutcome done = run_pair(plan, plan.runs[run_index], options.plants[plant_index], options.out_dir, options.outputs);
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (done.io_error) io_errors.push_back(*done.io_error);
      ++progress.done;
      if (!done.row.ok()) ++progress.failed;
      progress.elapsed = std::chrono::steady_clock::now() - started;
      if (options.on_progress) options.on_progress(progress);
    }
  };
  const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(options.jobs, std::max<std::size_t>(1, pending.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  report.executed = progress.done;
  if (!io_errors.empty())
    throw std::runtime_error("could not write " + std::to_string(io_errors.size()) + " result(s): " + io_errors.front());

  report.rows = collect_rows(options.out_dir, manifest, shard_runs);
  write_outputs(options.out_dir, manifest, report.rows);
  return report;
}

BatchReport merge_batches(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw InputError("--merge: give the shard directories to join");
  if (out_dir.empty()) throw InputError("--out: give an output directory");
  std::vector<nlohmann::json> manifests;
  for (const std::string& dir : shard_dirs) {
    std::optional<nlohmann::json> m = read_manifest(dir);
    if (!m) throw InputError("--merge: " + dir + " holds no batch (no readable batch.json)");
    validate_manifest(*m, dir);
    if (!manifests.empty() && (!same_plan(manifests.front(), *m) || outputs_of(manifests.front()) != outputs_of(*m)))
      throw InputError("--merge: " + dir + " holds a different batch from " + shard_dirs.front() +
                       " (other runs, swept keys, plants or --outputs)");
    std::error_code ec;
    if (fs::exists(out_dir, ec) && fs::equivalent(dir, out_dir, ec))
      throw InputError("--merge: the output directory " + out_dir + " is one of the shards");
    manifests.push_back(*m);
  }
  nlohmann::json manifest = manifests.front();
  manifest["shard"] = {{"index", 0}, {"count", 1}};
  check_out_dir(out_dir, manifest);
  remove_stale_temporaries_of(out_dir, manifest);
  fs::create_directories(out_dir);  // batch.json first, as in run_batch
  write_file_atomically((fs::path(out_dir) / "batch.json").string(), manifest.dump(2) + "\n");
  fs::create_directories(fs::path(out_dir) / "runs");

  // A run's scene.toml is (re)copied whenever it is missing or not the size
  // of the shard's: a merge killed during an earlier, non-atomic copy left an
  // empty one that would otherwise stay.
  auto ensure_scene = [&](const std::string& id, const std::string& shard) {
    const fs::path target = run_dir(out_dir, id) / "scene.toml";
    const fs::path source = run_dir(shard, id) / "scene.toml";
    std::error_code ec;
    const auto source_size = fs::file_size(source, ec);
    if (ec) return false;
    const auto target_size = fs::file_size(target, ec);
    if (ec || target_size != source_size) copy_file_atomically(source, target);
    return true;
  };
  const auto plants = manifest.at("plants").get<std::vector<std::string>>();
  std::vector<std::size_t> all;
  for (const nlohmann::json& run : manifest.at("runs")) {
    const std::string id = run.at("id").get<std::string>();
    all.push_back(run.at("index").get<std::size_t>());
    bool scene_done = false;
    for (const std::string& plant : plants) {
      if (read_marker(marker_path(out_dir, id, plant).string(), id, plant)) continue;  // merged before
      for (const std::string& dir : shard_dirs) {
        const std::string marker = marker_path(dir, id, plant).string();
        const std::optional<ResultRow> row = read_marker(marker, id, plant);
        if (!row) continue;
        if (row->index != all.back())
          throw InputError(marker + ": index: expected " + std::to_string(all.back()) + " (the run's index in " +
                           (fs::path(dir) / "batch.json").string() + "), got " + std::to_string(row->index));
        fs::create_directories(run_dir(out_dir, id));
        if (!scene_done) scene_done = ensure_scene(id, dir);
        link_plant_dir(run_dir(dir, id) / plant, run_dir(out_dir, id) / plant);
        break;
      }
    }
    std::error_code ec;
    if (!scene_done && fs::is_directory(run_dir(out_dir, id), ec))
      for (const std::string& dir : shard_dirs)
        if (ensure_scene(id, dir)) break;
  }
  BatchReport report;
  report.rows = collect_rows(out_dir, manifest, all);
  write_outputs(out_dir, manifest, report.rows);
  return report;
}

}  // namespace trike::batch
