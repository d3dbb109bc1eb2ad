#include "cli/batch_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "batch/batch_plan.hpp"
#include "batch/batch_runner.hpp"
#include "batch/bounds.hpp"
#include "cli/run_support.hpp"
#include "recording/atomic_file.hpp"
#include "recording/output_path.hpp"
#include "runner/plant_factory.hpp"
#include "scene/input_error.hpp"

namespace trike::cli {

namespace {

// Exit status of `trike batch` when the batch ran but a run failed, an
// [expect] did not hold or a bound was violated.
constexpr int kExitRunsFailed = 1;

struct BatchOptionsCli {
  std::vector<std::string> scenes;
  std::vector<std::string> sweeps;
  std::string plants = "thesis";
  unsigned jobs = 1;
  std::string shard;
  bool resume = false;
  std::string outputs = "full";
  std::vector<std::string> merge;
  std::string out_dir;
  std::string bounds;
  std::string write_bounds;
  bool quiet = false;
};

std::vector<std::string> split_plants(const std::string& text) {
  if (text == "all") return plant_names();
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string p; std::getline(in, p, ',');)
    if (!p.empty()) out.push_back(p);
  return out;
}

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ld:%02ld", s / 60, s % 60);
  return buffer;
}

// "[########............]  12/40  2 failed  0:31 elapsed  ETA 1:05", redrawn in place.
void draw_progress(const batch::BatchProgress& p) {
  constexpr int kWidth = 30;
  const double fraction = p.to_run ? static_cast<double>(p.done) / static_cast<double>(p.to_run) : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed_s = p.elapsed.count();
  const double eta_s = p.done ? elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.to_run - p.done) : 0.0;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(kWidth - filled), '.');
  std::cerr << "\r[" << bar << "] " << p.done << "/" << p.to_run;
  if (p.failed) std::cerr << "  " << p.failed << " failed";
  std::cerr << "  " << clock_text(elapsed_s) << " elapsed  ETA " << clock_text(eta_s) << "   " << std::flush;
  if (p.done == p.to_run) std::cerr << "\n";
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  return buffer;
}

// Every output location is checked before the plan is made: --out (a
// writable directory, or one that can be made), --write-bounds (a file that
// can be written), and no input file among the outputs: batch.json and the
// results at the top of --out, anything below --out/runs, or --write-bounds.
void check_outputs(const BatchOptionsCli& o) {
  namespace fs = std::filesystem;
  std::vector<std::string> inputs = o.scenes;
  inputs.insert(inputs.end(), o.sweeps.begin(), o.sweeps.end());
  if (!o.bounds.empty()) inputs.push_back(o.bounds);
  check_output_directory("--out", o.out_dir);
  for (const char* name : {"batch.json", "results.csv", "results.json"})
    check_not_an_input("--out", (fs::path(o.out_dir) / name).string(), inputs);
  const std::string runs = (fs::path(o.out_dir) / "runs").string();
  for (const std::string& input : inputs)
    if (lies_under(input, runs))
      throw InputError("--out: " + printable(o.out_dir) + ": the input file " + printable(input) +
                       " lies in its runs/, which the batch rewrites; copy it elsewhere first");
  if (!o.write_bounds.empty()) {
    check_output_file("--write-bounds", o.write_bounds, /*create_parents=*/true);
    check_not_an_input("--write-bounds", o.write_bounds, inputs);
  }
}

int run(const BatchOptionsCli& o) {
  check_outputs(o);
  // A bad bounds file is bad input, found before anything runs.
  if (!o.bounds.empty()) (void)batch::check_bounds(o.bounds, {});
  batch::BatchReport report;
  if (!o.merge.empty()) {
    if (!o.scenes.empty() || !o.sweeps.empty() || !o.shard.empty() || o.resume || o.outputs != "full")
      throw InputError("--merge joins finished shards: give only --merge DIR... --out DIR (and --bounds)");
    report = batch::merge_batches(o.merge, o.out_dir);
  } else {
    if (o.scenes.empty() && o.sweeps.empty()) throw InputError("batch: give scene files and/or --sweep files");
    batch::BatchOptions options;
    options.plants = split_plants(o.plants);
    options.jobs = o.jobs == 0 ? std::max(1u, std::thread::hardware_concurrency()) : o.jobs;
    options.resume = o.resume;
    options.outputs = batch::parse_outputs(o.outputs);
    options.out_dir = o.out_dir;
    if (!o.shard.empty()) {
      const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
      options.shard = batch::parse_shard(o.shard, task ? std::optional<std::string>(task) : std::nullopt);
    }
    const batch::BatchPlan plan = batch::plan_batch(o.scenes, o.sweeps);
    if (!o.quiet && ::isatty(STDERR_FILENO)) options.on_progress = draw_progress;
    report = batch::run_batch(plan, options);
  }

  std::size_t failed = 0;
  for (const auto& r : report.rows) {
    if (r.ok()) continue;
    if (++failed <= 20)
      std::cerr << "  " << r.id << " " << printable(r.scene) << " on " << r.plant << ": " << r.outcome
                << (r.reason.empty() ? "" : ": " + printable(r.reason)) << "\n";
  }
  if (failed > 20) std::cerr << "  ... and " << failed - 20 << " more (see results.csv)\n";

  std::vector<std::string> violations;
  if (!o.bounds.empty()) {
    violations = batch::check_bounds(o.bounds, report.rows);
    for (std::size_t i = 0; i < violations.size() && i < 50; ++i) std::cerr << "  bound: " << violations[i] << "\n";
    if (violations.size() > 50) std::cerr << "  ... and " << violations.size() - 50 << " more bound violations\n";
  }
  const std::filesystem::path results = std::filesystem::path(o.out_dir) / "results.csv";
  std::cout << "batch: " << report.rows.size() << " rows, " << report.rows.size() - failed << " ok, " << failed
            << " failed";
  if (o.merge.empty()) std::cout << "; ran " << report.executed << ", skipped " << report.skipped << " complete";
  if (!o.bounds.empty()) std::cout << "; " << violations.size() << " bound violations";
  std::cout << " -> " << results.string() << std::endl;

  if (!o.write_bounds.empty()) {
    if (failed) {
      std::cerr << "trike: not writing " << o.write_bounds << ": " << failed << " rows failed\n";
      return kExitRunsFailed;
    }
    const std::filesystem::path parent = std::filesystem::path(o.write_bounds).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    write_file_atomically(o.write_bounds,
                          batch::bounds_toml(report.rows, "Regression bounds for trike batch, measured " + utc_now() + "."));
    std::cout << "bounds: " << report.rows.size() << " rows -> " << o.write_bounds << std::endl;
  }
  return failed == 0 && violations.empty() ? kExitRan : kExitRunsFailed;
}

}  // namespace

void add_batch_command(CLI::App& app) {
  auto options = std::make_shared<BatchOptionsCli>();
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run many scenes and sweeps on several plants, in parallel, in shards, resumable.\n"
      "Writes DIR/results.csv, DIR/results.json and DIR/runs/<id>/ (scene.toml, and per plant the files of\n"
      "`trike run`). Exit 0 when every run succeeded and every [expect] (and --bounds) held, 1 otherwise,\n"
      "2 on bad input.");
  cmd->add_option("scenes", options->scenes, "scene files, one run each");
  cmd->add_option("--sweep", options->sweeps, "sweep file (TOML: base, [axes], [random_obstacles]); repeatable");
  std::string names;
  for (const auto& n : plant_names()) names += (names.empty() ? "" : ",") + n;
  cmd->add_option("--plants", options->plants, "comma-separated plants (" + names + ") or all")->capture_default_str();
  cmd->add_option("--jobs", options->jobs, "parallel runs on this machine (0: one per core)")->capture_default_str();
  cmd->add_option("--shard", options->shard,
                  "run only slice I of N (runs with index mod N = I); N alone takes I from SLURM_ARRAY_TASK_ID");
  cmd->add_flag("--resume", options->resume, "skip runs whose results in DIR are complete");
  cmd->add_option("--outputs", options->outputs,
                  "full: every run's files as `trike run` writes them; summary: all but trajectory.csv "
                  "(and so no deviation from Bullet)")
      ->capture_default_str();
  cmd->add_option("--merge", options->merge, "join these shard directories into --out")->expected(1, -1);
  cmd->add_option("--out", options->out_dir, "output directory")->required();
  cmd->add_option("--bounds", options->bounds, "check the results against a regression bounds file");
  cmd->add_option("--write-bounds", options->write_bounds, "write a bounds file measured from these results");
  cmd->add_flag("--quiet", options->quiet, "no progress bar");
  cmd->callback([options] {
    const int status = run(*options);
    if (status != kExitRan) {
      std::cout.flush();
      std::cerr.flush();
      std::exit(status);
    }
  });
}

}  // namespace trike::cli
