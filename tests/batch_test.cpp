// Batch runs: sweep expansion, random obstacle fields, determinism across
// threads and shards, resume, failure isolation, the results tables and the
// regression bounds; then the same through the `trike` binary.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "batch/batch_plan.hpp"
#include "batch/batch_runner.hpp"
#include "batch/bounds.hpp"
#include "batch/random_obstacles.hpp"
#include "recording/scene_toml.hpp"
#include "scene/scene_loader.hpp"
#include "test_util.hpp"

namespace fs = std::filesystem;
using namespace trike;
using namespace trike::batch;

namespace {

// A fresh directory per test under the system temp dir.
fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("trike_batch_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// results.csv without its last column (wall_time_s), for determinism checks.
std::string without_wall_time(const std::string& csv) {
  std::stringstream in(csv), out;
  for (std::string line; std::getline(in, line);) out << line.substr(0, line.rfind(',')) << "\n";
  return out.str();
}

// A short scene with one obstacle between start and goal: at most 10 s of
// the thesis loop (1000 control periods), stiff enough to get there in that
// time, so every run here takes a few milliseconds.
const char* kSceneToml = R"(name = "short"
[simulation]
duration_s = 10.0
control_period_s = 0.01
[start]
position_m = [1.0, 1.0]
heading_deg = 0.0
[goal]
position_m = [4.0, 4.0]
tolerance_m = 0.1
[controller]
stiffness_N_per_m = 20.0
damping_Ns_per_m = 40.0
steering = "ideal"
[repulsion]
stiffness = 10.0
damping = 1.0
influence_radius_m = 1.0
[[obstacles]]
center_m = [2.5, 2.0]
radius_m = 0.4
)";

// 4 headings x 3 random fields = 12 runs.
const char* kSweepToml = R"(base = "short.toml"
[axes]
"start.heading_deg" = { from = 0, to = 270, step = 90 }
[random_obstacles]
count = 2
radius_m = [0.2, 0.4]
keep_out_m = 0.5
area = { x = [0.0, 5.0], y = [0.0, 5.0] }
fields = 3
)";

struct Fixture {
  fs::path dir;
  fs::path sweep;
};
Fixture make_fixture(const std::string& name, const std::string& sweep_text = kSweepToml) {
  Fixture f{fresh_dir(name), {}};
  write(f.dir / "short.toml", kSceneToml);
  f.sweep = f.dir / "sweep.toml";
  write(f.sweep, sweep_text);
  return f;
}

BatchOptions options_for(const fs::path& out, unsigned jobs = 1) {
  BatchOptions o;
  o.plants = {"thesis"};
  o.jobs = jobs;
  o.out_dir = out.string();
  return o;
}

}  // namespace

// ---------------------------------------------------------------------------
// Sweep files.

TEST(SweepPlan, RangesExpandAsWritten) {
  const fs::path d = fresh_dir("ranges");
  write(d / "short.toml", kSceneToml);
  write(d / "sweep.toml", R"(base = "short.toml"
[axes]
"controller.stiffness_N_per_m" = { from = 0.5, to = 1.5, count = 3 }
"start.heading_deg" = { from = 0, to = 90, step = 45 }
"repulsion.damping" = { from = 0.0, to = 0.75, step = 0.25 }
"repulsion.stiffness" = { from = 0.0, to = 0.3, step = 0.1 }
"controller.steering" = ["ideal", "realistic"]
)");
  const auto axes = sweep_axes((d / "sweep.toml").string());
  ASSERT_EQ(axes.size(), 5u);
  // Sorted by key; values worked by hand.
  EXPECT_EQ(axes[0].key, "controller.steering");
  EXPECT_EQ(axes[1].key, "controller.stiffness_N_per_m");
  EXPECT_EQ(axes[1].values, (std::vector<std::string>{"0.5", "1", "1.5"}));
  EXPECT_EQ(axes[2].key, "repulsion.damping");
  EXPECT_EQ(axes[2].values, (std::vector<std::string>{"0", "0.25", "0.5", "0.75"}));
  // 0.3 / 0.1 = 2.9999999999999996 in binary: the end value stays in.
  EXPECT_EQ(axes[3].key, "repulsion.stiffness");
  EXPECT_EQ(axes[3].values.size(), 4u);
  EXPECT_EQ(axes[4].key, "start.heading_deg");
  EXPECT_EQ(axes[4].values, (std::vector<std::string>{"0", "45", "90"}));  // integers stay integers

  const BatchPlan plan = plan_batch({}, {(d / "sweep.toml").string()});
  ASSERT_EQ(plan.runs.size(), 2u * 3u * 4u * 4u * 3u);
  // Last axis fastest: run 1 differs from run 0 only in start.heading_deg.
  EXPECT_EQ(plan.runs[0].values, (std::vector<std::string>{"ideal", "0.5", "0", "0", "0"}));
  EXPECT_EQ(plan.runs[1].values, (std::vector<std::string>{"ideal", "0.5", "0", "0", "45"}));
  EXPECT_EQ(plan.runs.back().values[2], "0.75");
  const ResolvedRun second = plan.resolve(1), last = plan.resolve(plan.runs.size() - 1);
  ASSERT_TRUE(second.scene);
  ASSERT_TRUE(last.scene);
  EXPECT_EQ(second.scene->start_heading_deg, 45.0);
  EXPECT_EQ(last.scene->steering.mode, SteeringMode::Realistic);
  EXPECT_EQ(last.scene->attraction.stiffness_N_per_m, 1.5);
  EXPECT_EQ(last.scene->repulsion.damping_Ns_per_m, 0.75);
}

TEST(SweepPlan, SceneFilesCountTowardsTheRunLimitBeforeAnyIsRead) {
  // 100 001 names of a file that does not exist: refused for their number,
  // not for the first unreadable file (nor after reading 10^5 of them).
  const std::vector<std::string> scenes(kMaxBatchRuns + 1, "no/such/scene.toml");
  try {
    (void)plan_batch(scenes, {});
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("100001 scene files; the limit is 100000 runs"), std::string::npos)
        << e.what();
  }
}

TEST(SweepPlan, IdsAreUniqueStableAndResolvedScenesReload) {
  const Fixture f = make_fixture("ids");
  const BatchPlan a = plan_batch({(f.dir / "short.toml").string()}, {f.sweep.string()});
  const BatchPlan b = plan_batch({(f.dir / "short.toml").string()}, {f.sweep.string()});
  ASSERT_EQ(a.runs.size(), 1u + 12u);
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].id, b.runs[i].id);
    EXPECT_EQ(a.runs[i].id.substr(0, 5), (i < 10 ? "000" : "00") + std::to_string(i) + "-");
    ids.insert(a.runs[i].id.substr(5));
    ASSERT_TRUE(a.runs[i].resolves) << a.runs[i].error;
    const ResolvedRun r = a.resolve(i);
    ASSERT_TRUE(r.scene) << r.error;
    // Resolved again when run, a run is the scene planned: same text, same id.
    const ResolvedRun again_r = b.resolve(i);
    EXPECT_EQ(again_r.scene_toml, r.scene_toml);
    EXPECT_EQ(r.scene->expect.outcome, a.runs[i].expected_outcome);
    EXPECT_EQ(r.scene->duration_s / r.scene->control_period_s, a.runs[i].control_periods);
    // The written scene reproduces the run: it loads back to the same scene.
    const Scene again = load_scene_from_string(r.scene_toml, "again");
    Scene expected = *r.scene;
    expected.source_path = "again";
    EXPECT_EQ(scene_to_toml(again), scene_to_toml(expected));
  }
  EXPECT_EQ(ids.size(), a.runs.size()) << "every run's physics differs, so every hash does";
  // The plain scene is run as it is; swept runs carry 2 random circles more.
  EXPECT_EQ(a.resolve(0).scene->obstacles.size(), 1u);
  EXPECT_EQ(a.resolve(1).scene->obstacles.size(), 3u);
  EXPECT_EQ(a.runs[1].values, (std::vector<std::string>{"1", "0"}));  // random_obstacles.seed, start.heading_deg
}

TEST(SweepPlan, InvalidSweptValueIsThatRunsErrorInTheLoadersWords) {
  const fs::path d = fresh_dir("badvalue");
  write(d / "short.toml", kSceneToml);
  write(d / "sweep.toml", "base = \"short.toml\"\n[axes]\n\"controller.stiffness_N_per_m\" = [1.0, -2.0]\n");
  const BatchPlan plan = plan_batch({}, {(d / "sweep.toml").string()});
  ASSERT_EQ(plan.runs.size(), 2u);
  EXPECT_TRUE(plan.runs[0].resolves);
  ASSERT_FALSE(plan.runs[1].resolves);
  EXPECT_FALSE(plan.resolve(1).scene);
  EXPECT_EQ(plan.resolve(1).error, plan.runs[1].error);
  const std::string& e = plan.runs[1].error;
  EXPECT_NE(e.find("runs/" + plan.runs[1].id + "/scene.toml:"), std::string::npos) << e;
  EXPECT_NE(e.find("controller.stiffness_N_per_m: expected a finite gain >= 0, got -2"), std::string::npos) << e;
}

TEST(SweepPlan, SweptRunsCheckTheSweepsExpectNotTheBases) {
  const fs::path d = fresh_dir("expect");
  write(d / "short.toml", std::string(kSceneToml) + "[expect]\noutcome = \"reached\"\n");
  write(d / "plain.toml", "base = \"short.toml\"\n[axes]\n\"start.heading_deg\" = [0.0]\n");
  write(d / "own.toml", "base = \"short.toml\"\n[axes]\n\"start.heading_deg\" = [0.0]\n[expect]\noutcome = \"collided\"\n");
  const BatchPlan plan = plan_batch({(d / "short.toml").string()}, {(d / "plain.toml").string(), (d / "own.toml").string()});
  ASSERT_EQ(plan.runs.size(), 3u);
  EXPECT_EQ(plan.runs[0].expected_outcome, std::optional<std::string>("reached"));  // the scene as written
  EXPECT_FALSE(plan.runs[1].expected_outcome);                                      // swept: dropped
  EXPECT_EQ(plan.runs[2].expected_outcome, std::optional<std::string>("collided"));  // the sweep's own
  EXPECT_EQ(plan.resolve(2).scene->expect.outcome, std::optional<std::string>("collided"));
}

TEST(SweepPlan, BadSweepFilesAreInputErrors) {
  const fs::path d = fresh_dir("badsweep");
  write(d / "short.toml", kSceneToml);
  auto message = [&](const std::string& text) {
    write(d / "sweep.toml", text);
    try {
      plan_batch({}, {(d / "sweep.toml").string()});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("base = \"short.toml\"\n[axes]\n\"controller.stifness_N_per_m\" = [1.0]\n").find("unknown key"),
            std::string::npos);
  EXPECT_NE(message("base = \"missing.toml\"\n").find("does not exist"), std::string::npos);
  const std::string bogus = message("base = \"short.toml\"\nbogus = 1\n");
  EXPECT_NE(bogus.find("sweep.toml:2:"), std::string::npos) << bogus;  // the line of the key
  EXPECT_NE(bogus.find(": bogus: unknown key"), std::string::npos) << bogus;
  EXPECT_NE(message("base = \"short.toml\"\n[axes]\n\"start.heading_deg\" = { from = 0, to = 1 }\n")
                .find("exactly one of count and step"),
            std::string::npos);
  EXPECT_NE(message("base = \"short.toml\"\n[axes]\n\"obstacles[3].radius_m\" = [1.0]\n").find("[3] does not exist"),
            std::string::npos);
}

// ---------------------------------------------------------------------------
// Random obstacle fields.

TEST(RandomObstacles, ReproducibleWithinBoundsAndKeepOut) {
  RandomObstacleField f;
  f.count = 40;
  f.radius_m = Range{0.2, 0.5};
  f.keep_out_m = 1.0;
  f.area_x_m = Range{0.0, 10.0};
  f.area_y_m = Range{-2.0, 3.0};
  f.seed = 7;
  const Vec2 start(1.0, 0.0), goal(9.0, 1.0);
  const auto a = generate_obstacle_field(f, start, goal);
  const auto b = generate_obstacle_field(f, start, goal);
  f.seed = 8;
  const auto c = generate_obstacle_field(f, start, goal);
  ASSERT_EQ(a.size(), 40u);
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].center_m, b[i].center_m);
    EXPECT_EQ(a[i].radius_m, b[i].radius_m);
    differs = differs || a[i].center_m != c[i].center_m;
    EXPECT_GE(a[i].radius_m, 0.2);
    EXPECT_LE(a[i].radius_m, 0.5);
    EXPECT_GE(a[i].center_m.x(), 0.0);
    EXPECT_LE(a[i].center_m.x(), 10.0);
    EXPECT_GE(a[i].center_m.y(), -2.0);
    EXPECT_LE(a[i].center_m.y(), 3.0);
    EXPECT_GT((a[i].center_m - start).norm() - a[i].radius_m, 1.0);
    EXPECT_GT((a[i].center_m - goal).norm() - a[i].radius_m, 1.0);
  }
  EXPECT_TRUE(differs) << "another seed gives another field";
}

TEST(RandomObstacles, ImpossibleKeepOutThrows) {
  RandomObstacleField f;
  f.count = 1;
  f.area_x_m = Range{0.0, 1.0};
  f.area_y_m = Range{0.0, 1.0};
  f.keep_out_m = 5.0;  // the whole area lies within 5 m of the start
  EXPECT_THROW(generate_obstacle_field(f, Vec2(0.5, 0.5), Vec2(0.6, 0.6), 100), std::runtime_error);
}

// ---------------------------------------------------------------------------
// Running.

TEST(BatchRun, IdenticalForAnyJobsAndShardsMerged) {
  const Fixture f = make_fixture("determinism");
  const BatchPlan plan = plan_batch({(f.dir / "short.toml").string()}, {f.sweep.string()});
  const BatchReport one = run_batch(plan, options_for(f.dir / "jobs1", 1));
  const BatchReport two = run_batch(plan, options_for(f.dir / "jobs2", 2));
  EXPECT_EQ(one.executed, plan.runs.size());
  const std::string reference = without_wall_time(read(f.dir / "jobs1" / "results.csv"));
  EXPECT_EQ(without_wall_time(read(f.dir / "jobs2" / "results.csv")), reference);

  std::vector<std::string> shards;
  std::size_t rows_in_shards = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    BatchOptions o = options_for(f.dir / ("shard" + std::to_string(i)), 2);
    o.shard = ShardSpec{i, 3};
    rows_in_shards += run_batch(plan, o).rows.size();
    shards.push_back(o.out_dir);
  }
  EXPECT_EQ(rows_in_shards, plan.runs.size()) << "the shards are disjoint and cover the plan";
  const BatchReport merged = merge_batches(shards, (f.dir / "merged").string());
  EXPECT_EQ(without_wall_time(read(f.dir / "merged" / "results.csv")), reference);
  EXPECT_TRUE(merged.all_ok());
  // Not a batch of nothing: every run moved.
  for (const ResultRow& r : one.rows) EXPECT_GT(r.path_length_m.value_or(0.0), 0.5) << r.id;
  // Every run directory reproduces alone: its scene.toml loads.
  for (const BatchRun& run : plan.runs)
    EXPECT_NO_THROW(load_scene((f.dir / "merged" / "runs" / run.id / "scene.toml").string())) << run.id;
}

TEST(BatchMerge, CorruptShardsAreInputErrorsNamingTheFile) {
  // One shard of one run on thesis and bullet, then copies of it, each with
  // one file corrupted as a disk error or a hand edit would: each merge must
  // refuse with an InputError naming that file, and write no results.csv.
  const Fixture f = make_fixture("corrupt");
  const BatchPlan plan = plan_batch({(f.dir / "short.toml").string()}, {});
  BatchOptions o = options_for(f.dir / "shard");
  o.plants = {"thesis", "bullet"};
  run_batch(plan, o);
  const std::string id = plan.runs[0].id;
  const auto corrupted = [&](const std::string& name, const fs::path& file,
                             const std::function<std::string(std::string)>& edit) {
    const fs::path shard = f.dir / name;
    fs::copy(f.dir / "shard", shard, fs::copy_options::recursive);
    const fs::path target = shard / file;
    const std::string text = edit(read(target));
    fs::remove(target);  // a hard link may share the original's contents
    write(target, text);
    try {
      merge_batches({shard.string()}, (f.dir / (name + "_merged")).string());
      ADD_FAILURE() << name << ": expected an InputError";
    } catch (const InputError& e) {
      // The shard's file, or (for trajectories, read after linking) its copy under the merge's --out.
      const std::string named = file.filename() == "trajectory.csv" ? file.string() : target.string();
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << name << ": " << e.what();
    }
    EXPECT_FALSE(fs::exists(f.dir / (name + "_merged") / "results.csv")) << name;
  };
  const auto replace = [](const std::string& from, const std::string& to) {
    return [from, to](std::string text) {
      const auto at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
      return text;
    };
  };
  // An out-of-range run index in batch.json (ended in an uncaught exception, exit 1).
  corrupted("index", "batch.json", replace("\"index\": 0", "\"index\": 7"));
  // steps = 1e300 in a marker (became -2147483648 in results.csv).
  corrupted("steps", fs::path("runs") / id / "thesis" / "result.json", [](std::string text) {
    nlohmann::json j = nlohmann::json::parse(text);
    j["steps"] = 1e300;
    return j.dump();
  });
  // An inf cell in a trajectory (an infinite deviation from Bullet reached results.csv).
  corrupted("inf", fs::path("runs") / id / "thesis" / "trajectory.csv", [](std::string text) {
    const auto row = text.find('\n') + 1;  // the first row's t_s, x_m
    return text.substr(0, row) + "0,inf" + text.substr(text.find(',', text.find(',', row) + 1));
  });
}

TEST(BatchRun, ResumeRerunsOnlyWhatWasNotComplete) {
  const Fixture f = make_fixture("resume");
  const BatchPlan plan = plan_batch({}, {f.sweep.string()});
  run_batch(plan, options_for(f.dir / "full", 2));

  // An interrupted batch: half of the runs done (shard 0 of 2), one further
  // run killed between its files and its marker (files there, no marker,
  // a temporary left behind).
  const fs::path out = f.dir / "interrupted";
  BatchOptions half = options_for(out, 2);
  half.shard = ShardSpec{0, 2};
  run_batch(plan, half);
  const fs::path killed = out / "runs" / plan.runs[1].id / "thesis";
  fs::create_directories(killed);
  write(killed / "trajectory.csv", "t_s,x_m\n0,1\n");
  write(killed / "result.json.tmp.12345", "{\"complete\": tr");

  std::map<std::string, fs::file_time_type> before;
  for (std::size_t i = 0; i < plan.runs.size(); i += 2)
    before[plan.runs[i].id] = fs::last_write_time(out / "runs" / plan.runs[i].id / "thesis" / "result.json");
  // File times have a coarse grain on some file systems; make a rewrite visible.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));

  BatchOptions resume = options_for(out, 2);
  resume.resume = true;
  const BatchReport report = run_batch(plan, resume);
  EXPECT_EQ(report.skipped, (plan.runs.size() + 1) / 2);
  EXPECT_EQ(report.executed, plan.runs.size() / 2);
  for (const auto& [id, time] : before)
    EXPECT_EQ(fs::last_write_time(out / "runs" / id / "thesis" / "result.json"), time) << id << " was rerun";
  EXPECT_EQ(without_wall_time(read(out / "results.csv")), without_wall_time(read(f.dir / "full" / "results.csv")));

  // Resuming a finished batch runs nothing.
  EXPECT_EQ(run_batch(plan, resume).executed, 0u);
}

// --outputs summary: the same rows as full outputs, every run directory
// without its trajectory; resume and shards work as in full mode, and a
// directory keeps its mode.
TEST(BatchRun, SummaryOutputsGiveTheSameRowsWithoutTrajectories) {
  const Fixture f = make_fixture("summary");
  const BatchPlan plan = plan_batch({(f.dir / "short.toml").string()}, {f.sweep.string()});
  run_batch(plan, options_for(f.dir / "full", 2));
  const std::string reference = without_wall_time(read(f.dir / "full" / "results.csv"));
  auto summary_options = [&](const fs::path& out) {
    BatchOptions o = options_for(out, 2);
    o.outputs = Outputs::Summary;
    return o;
  };
  run_batch(plan, summary_options(f.dir / "summary"));
  EXPECT_EQ(without_wall_time(read(f.dir / "summary" / "results.csv")), reference);
  for (const BatchRun& run : plan.runs) {
    const fs::path dir = f.dir / "summary" / "runs" / run.id;
    EXPECT_TRUE(fs::exists(dir / "scene.toml")) << run.id;
    EXPECT_TRUE(fs::exists(dir / "thesis" / "summary.json")) << run.id;
    EXPECT_TRUE(fs::exists(dir / "thesis" / "scene.toml")) << run.id;
    EXPECT_FALSE(fs::exists(dir / "thesis" / "trajectory.csv")) << run.id;
    // The summary is the full run's, byte for byte (it holds no wall time).
    EXPECT_EQ(read(dir / "thesis" / "summary.json"), read(f.dir / "full" / "runs" / run.id / "thesis" / "summary.json"));
  }

  // Resume: half of the runs done (shard 0 of 2), then the rest.
  BatchOptions half = summary_options(f.dir / "resumed");
  half.shard = ShardSpec{0, 2};
  run_batch(plan, half);
  BatchOptions resume = summary_options(f.dir / "resumed");
  resume.resume = true;
  const BatchReport resumed = run_batch(plan, resume);
  EXPECT_EQ(resumed.skipped, (plan.runs.size() + 1) / 2);
  EXPECT_EQ(resumed.executed, plan.runs.size() / 2);
  EXPECT_EQ(without_wall_time(read(f.dir / "resumed" / "results.csv")), reference);
  // The directory keeps its mode: resuming it with full outputs is refused.
  BatchOptions mixed = options_for(f.dir / "resumed", 2);
  mixed.resume = true;
  EXPECT_THROW(run_batch(plan, mixed), InputError);

  // Shards merged.
  std::vector<std::string> shards;
  for (std::size_t i = 0; i < 3; ++i) {
    BatchOptions o = summary_options(f.dir / ("shard" + std::to_string(i)));
    o.shard = ShardSpec{i, 3};
    run_batch(plan, o);
    shards.push_back(o.out_dir);
  }
  const BatchReport merged = merge_batches(shards, (f.dir / "merged").string());
  EXPECT_TRUE(merged.all_ok());
  EXPECT_EQ(without_wall_time(read(f.dir / "merged" / "results.csv")), reference);
  // Shards of different modes are different batches.
  EXPECT_THROW(merge_batches({shards[0], (f.dir / "full").string()}, (f.dir / "mixed").string()), InputError);
  EXPECT_FALSE(fs::exists(f.dir / "mixed"));
  EXPECT_EQ(parse_outputs("full"), Outputs::Full);
  EXPECT_THROW(parse_outputs("none"), InputError);
}

TEST(BatchRun, DivergingRunIsRecordedAndTheOthersComplete) {
  const fs::path d = fresh_dir("diverge");
  write(d / "short.toml", kSceneToml);
  // A 1 microgram frame under the same forces: the first step's acceleration
  // is 2e7 times the nominal one and the state explodes.
  write(d / "sweep.toml", "base = \"short.toml\"\n[axes]\n\"robot.frame_mass_kg\" = [20.0, 1e-6, 25.0]\n");
  const BatchPlan plan = plan_batch({}, {(d / "sweep.toml").string()});
  const BatchReport report = run_batch(plan, options_for(d / "out", 2));
  ASSERT_EQ(report.rows.size(), 3u);
  EXPECT_EQ(report.rows[1].outcome, "diverged");
  EXPECT_FALSE(report.rows[1].reason.empty());
  EXPECT_FALSE(report.rows[1].ok());
  for (std::size_t i : {0u, 2u}) {
    EXPECT_NE(report.rows[i].outcome, "diverged");
    EXPECT_TRUE(report.rows[i].ok());
    EXPECT_GT(report.rows[i].steps.value_or(0), 100) << "ran on to a normal end";
  }
  EXPECT_FALSE(report.all_ok());
}

TEST(BatchRun, OutIsCheckedBeforeAnythingIsWritten) {
  const Fixture f = make_fixture("outcheck");
  const BatchPlan plan = plan_batch({(f.dir / "short.toml").string()}, {});
  // A directory that is not a batch.
  write(f.dir / "other" / "file.txt", "x");
  EXPECT_THROW(run_batch(plan, options_for(f.dir / "other")), InputError);
  // A directory holding a different batch.
  run_batch(plan, options_for(f.dir / "a"));
  const BatchPlan other = plan_batch({}, {f.sweep.string()});
  EXPECT_THROW(run_batch(other, options_for(f.dir / "a")), InputError);
  BatchOptions bad = options_for(f.dir / "b");
  bad.plants = {"no_such_plant"};
  EXPECT_THROW(run_batch(plan, bad), InputError);
  EXPECT_FALSE(fs::exists(f.dir / "b"));
}

// ---------------------------------------------------------------------------
// Pieces.

TEST(BatchPieces, ShardSpecs) {
  EXPECT_EQ(parse_shard("2/5", std::nullopt).index, 2u);
  EXPECT_EQ(parse_shard("2/5", std::nullopt).count, 5u);
  EXPECT_EQ(parse_shard("5", std::string("3")).index, 3u);
  EXPECT_EQ(parse_shard("/5", std::string("4")).index, 4u);
  EXPECT_THROW(parse_shard("5/5", std::nullopt), InputError);
  EXPECT_THROW(parse_shard("5", std::nullopt), InputError);
  EXPECT_THROW(parse_shard("a/2", std::nullopt), InputError);
  EXPECT_THROW(parse_shard("0/0", std::nullopt), InputError);
  const ShardSpec s{1, 3};
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(3));
}

TEST(BatchPieces, CsvCellsAreQuotedOnlyWhenNeeded) {
  EXPECT_EQ(csv_cell("plain"), "plain");
  EXPECT_EQ(csv_cell("[1, 2]"), "\"[1, 2]\"");
  EXPECT_EQ(csv_cell("say \"x\""), "\"say \"\"x\"\"\"");
}

TEST(BatchPieces, DeviationFromBulletByHand) {
  // Bullet at the origin; the plant 3 m right and 4 m up at t = 0.01 s only,
  // then back: max 5 m, final 0; reach times 10 s and 12 s.
  PathSamples bullet{{0.0, 0.01, 0.02}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {}, {}};
  PathSamples plant{{0.0, 0.01, 0.02, 0.03}, {0.0, 3.0, 0.0, 7.0}, {0.0, 4.0, 0.0, 7.0}, {}, {}};
  ResultRow row;
  row.reach_time_s = 12.0;
  set_bullet_deviations(row, plant, bullet, 10.0);
  EXPECT_DOUBLE_EQ(*row.max_position_deviation_from_bullet_m, 5.0);
  EXPECT_DOUBLE_EQ(*row.final_position_deviation_from_bullet_m, 0.0);  // the 4th row has no partner
  EXPECT_DOUBLE_EQ(*row.reach_time_deviation_from_bullet_s, 2.0);  // plant minus Bullet: 12 s - 10 s
}

TEST(BatchPieces, BoundsHoldOnTheirOwnMeasurementAndCatchAChange) {
  const fs::path d = fresh_dir("bounds");
  ResultRow r;
  r.id = "0000-abcdef01";
  r.scene = "s";
  r.plant = "thesis";
  r.outcome = "reached";
  r.reach_time_s = 50.0;
  r.path_length_m = 14.0;
  write(d / "bounds.toml", bounds_toml({r}, "test"));
  EXPECT_TRUE(check_bounds((d / "bounds.toml").string(), {r}).empty());
  // reach_time_s margin: 1% of 50 s + 0.1 s = 0.6 s.
  ResultRow late = r;
  late.reach_time_s = 50.5;
  EXPECT_TRUE(check_bounds((d / "bounds.toml").string(), {late}).empty());
  late.reach_time_s = 50.7;
  EXPECT_EQ(check_bounds((d / "bounds.toml").string(), {late}).size(), 1u);
  ResultRow trapped = r;
  trapped.outcome = "trapped";
  trapped.reach_time_s.reset();
  EXPECT_EQ(check_bounds((d / "bounds.toml").string(), {trapped}).size(), 2u);  // outcome, and no reach time
  ResultRow renamed = r;
  renamed.id = "0000-ffffffff";  // the scene changed
  EXPECT_EQ(check_bounds((d / "bounds.toml").string(), {renamed}).size(), 2u);  // unbounded row, unseen bound
}

// ---------------------------------------------------------------------------
// The `trike` binary.

namespace {
const fs::path kTrike = fs::path(TRIKE_BINARY_DIR) / "src" / "cli" / "trike";

// Runs trike with `args` (stdout and stderr to files in `dir`); returns the exit status.
int run_trike(const std::string& args, const fs::path& dir) {
  return test::run_command(test::shell_quoted(kTrike.string()) + " " + args, dir).status;
}
}  // namespace

TEST(BatchCli, JobsShardsMergeResumeAndExitStatus) {
  ASSERT_TRUE(fs::exists(kTrike)) << kTrike << " not built";
  const Fixture f = make_fixture("cli");
  const std::string d = f.dir.string();
  const std::string inputs = "'" + d + "/short.toml' --sweep '" + f.sweep.string() + "'";
  ASSERT_EQ(run_trike("batch " + inputs + " --jobs 1 --out '" + d + "/j1'", f.dir), 0) << read(f.dir / "stderr.txt");
  ASSERT_EQ(run_trike("batch " + inputs + " --jobs 2 --out '" + d + "/j2'", f.dir), 0);
  const std::string reference = without_wall_time(read(f.dir / "j1" / "results.csv"));
  EXPECT_EQ(std::count(reference.begin(), reference.end(), '\n'), 1 + 13);
  EXPECT_EQ(without_wall_time(read(f.dir / "j2" / "results.csv")), reference);

  // Shard index from SLURM_ARRAY_TASK_ID, as in a job array.
  for (int i = 0; i < 3; ++i)
    ASSERT_EQ(run_trike("batch " + inputs + " --shard " + std::to_string(i) + "/3 --out '" + d + "/s" + std::to_string(i) + "'",
                    f.dir),
              0);
  ASSERT_EQ(run_trike("batch --merge '" + d + "/s0' '" + d + "/s1' '" + d + "/s2' --out '" + d + "/m'", f.dir), 0)
      << read(f.dir / "stderr.txt");
  EXPECT_EQ(without_wall_time(read(f.dir / "m" / "results.csv")), reference);

  ::setenv("SLURM_ARRAY_TASK_ID", "1", 1);
  ASSERT_EQ(run_trike("batch " + inputs + " --shard 3 --out '" + d + "/env1'", f.dir), 0);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(without_wall_time(read(f.dir / "env1" / "results.csv")), without_wall_time(read(f.dir / "s1" / "results.csv")));

  // Resume after a shard: only the rest runs.
  ASSERT_EQ(run_trike("batch " + inputs + " --resume --out '" + d + "/s0'", f.dir), 0);
  EXPECT_NE(read(f.dir / "stdout.txt").find("ran 8, skipped 5 complete"), std::string::npos) << read(f.dir / "stdout.txt");
  EXPECT_EQ(without_wall_time(read(f.dir / "s0" / "results.csv")), reference);

  // Summary outputs, in shards merged: the same table, no trajectories.
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(run_trike("batch " + inputs + " --outputs summary --jobs 2 --shard " + std::to_string(i) + "/2 --out '" + d +
                            "/sum" + std::to_string(i) + "'",
                        f.dir),
              0)
        << read(f.dir / "stderr.txt");
  ASSERT_EQ(run_trike("batch --merge '" + d + "/sum0' '" + d + "/sum1' --out '" + d + "/summ'", f.dir), 0);
  EXPECT_EQ(without_wall_time(read(f.dir / "summ" / "results.csv")), reference);
  std::size_t trajectories = 0;
  for (const auto& e : fs::recursive_directory_iterator(f.dir / "summ"))
    trajectories += e.path().filename() == "trajectory.csv";
  EXPECT_EQ(trajectories, 0u);

  // A run that diverges: exit 1, the other runs recorded.
  write(f.dir / "div.toml", "base = \"short.toml\"\n[axes]\n\"robot.frame_mass_kg\" = [20.0, 1e-6]\n");
  EXPECT_EQ(run_trike("batch --sweep '" + d + "/div.toml' --out '" + d + "/div'", f.dir), 1);
  const std::string div = read(f.dir / "div" / "results.csv");
  EXPECT_NE(div.find(",diverged,"), std::string::npos);
  EXPECT_EQ(std::count(div.begin(), div.end(), '\n'), 3);

  // Bad input: exit 2, nothing written.
  write(f.dir / "bad.toml", "base = \"short.toml\"\n[axes]\n\"controller.stiffnes\" = [1.0]\n");
  EXPECT_EQ(run_trike("batch --sweep '" + d + "/bad.toml' --out '" + d + "/bad'", f.dir), 2);
  EXPECT_FALSE(fs::exists(f.dir / "bad"));
  EXPECT_EQ(run_trike("batch '" + d + "/short.toml' --plants thesis,nope --out '" + d + "/bad'", f.dir), 2);
}
