// What trike does to its outputs when it is killed, or when an earlier run
// was: a batch killed with SIGKILL at random moments and resumed, and a merge
// killed and repeated, end byte-identical to an uninterrupted run, with no
// empty file and no temporary left; an empty scene.toml left by a killed
// merge is repaired; only our own stale temporaries, only under --out, are
// removed; scene names reach the terminal with their control codes escaped.
//
// Cost: about 30 trike processes on small thesis-plant sweeps, a few seconds
// on one core (the kill moments are drawn from a fixed seed, so a failure
// reproduces).

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kTrike = TRIKE_EXECUTABLE;

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// Starts trike with `args`, its output to DIR/stdout.txt and DIR/stderr.txt.
pid_t start(const std::vector<std::string>& args, const fs::path& log_dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string out = (log_dir / "stdout.txt").string(), err = (log_dir / "stderr.txt").string();
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {kTrike};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kTrike.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int run(const std::vector<std::string>& args, const fs::path& log_dir) { return wait_for(start(args, log_dir)); }

// Runs trike and kills it with SIGKILL after `delay` (if it is still running).
void run_and_kill(const std::vector<std::string>& args, const fs::path& log_dir, std::chrono::microseconds delay) {
  const pid_t pid = start(args, log_dir);
  std::this_thread::sleep_for(delay);
  ::kill(pid, SIGKILL);
  wait_for(pid);
}

// Every regular file under `dir`, by relative path, with its content.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_file(e.path());
  return files;
}

// results.csv's last column, wall_time_s, and the markers' wall_time_s are
// the only fields that differ between two runs of one batch.
std::string without_wall_time(const std::string& name, const std::string& text) {
  std::istringstream in(text);
  std::string out;
  for (std::string line; std::getline(in, line);) {
    if (name.ends_with("results.csv")) line = line.substr(0, line.rfind(','));
    if (name.ends_with(".json") && line.find("\"wall_time_s\"") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

void expect_no_empty_file_and_no_temporary(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    EXPECT_GT(e.file_size(), 0u) << "empty file " << e.path();
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "temporary left: " << e.path();
  }
}

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    // The process id keeps two suites run at once on one machine out of each other's directories.
    dir_ = fs::temp_directory_path() /
           ("trike_output_safety_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // 24 runs of 4 s on two cheap plants: long enough to be killed mid-way.
    write_file(dir_ / "base.toml",
               "name = \"base\"\n"
               "simulation = { duration_s = 4.0, control_period_s = 0.01 }\n"
               "start = { position_m = [1.0, 1.0] }\n"
               "goal = { position_m = [10.0, 10.0] }\n"
               "[[obstacles]]\ncenter_m = [7.0, 4.0]\nradius_m = 2.0\n");
    write_file(dir_ / "sweep.toml",
               "base = \"base.toml\"\n[axes]\n"
               "\"start.heading_deg\" = { from = 0.0, to = 90.0, count = 6 }\n"
               "\"controller.stiffness_N_per_m\" = [1.0, 2.0, 3.0, 4.0]\n");
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  std::vector<std::string> batch_args(const fs::path& out, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> a = {"batch", "--sweep", (dir_ / "sweep.toml").string(), "--plants", "thesis,exact",
                                  "--quiet", "--out", out.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  fs::path dir_;
};

TEST_F(OutputSafety, BatchKilledAtRandomMomentsResumesToTheSameResults) {
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(batch_args(dir_ / "ref"), dir_), 0) << read_file(dir_ / "stderr.txt");
  const auto duration = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  std::map<std::string, std::string> reference;
  for (const auto& [name, text] : tree(dir_ / "ref")) reference[name] = without_wall_time(name, text);

  std::mt19937 random(16);  // fixed: a failing moment reproduces
  std::uniform_int_distribution<long> moment(0, duration.count());
  for (int k = 0; k < 6; ++k) {
    const fs::path out = dir_ / ("killed" + std::to_string(k));
    const auto delay = std::chrono::microseconds(moment(random));
    SCOPED_TRACE("killed after " + std::to_string(delay.count()) + " us of about " +
                 std::to_string(duration.count()));
    run_and_kill(batch_args(out), dir_, delay);
    ASSERT_EQ(run(batch_args(out, {"--resume"}), dir_), 0) << read_file(dir_ / "stderr.txt");
    std::map<std::string, std::string> resumed;
    for (const auto& [name, text] : tree(out)) resumed[name] = without_wall_time(name, text);
    EXPECT_EQ(resumed, reference);
    expect_no_empty_file_and_no_temporary(out);
  }
}

TEST_F(OutputSafety, MergeKilledAtRandomMomentsRepeatsToTheSameResults) {
  ASSERT_EQ(run(batch_args(dir_ / "s0", {"--shard", "0/2"}), dir_), 0) << read_file(dir_ / "stderr.txt");
  ASSERT_EQ(run(batch_args(dir_ / "s1", {"--shard", "1/2"}), dir_), 0) << read_file(dir_ / "stderr.txt");
  auto merge_args = [&](const fs::path& out) {
    return std::vector<std::string>{"batch", "--merge", (dir_ / "s0").string(), (dir_ / "s1").string(), "--out",
                                    out.string()};
  };
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(merge_args(dir_ / "ref"), dir_), 0) << read_file(dir_ / "stderr.txt");
  const auto duration = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0);
  const std::map<std::string, std::string> reference = tree(dir_ / "ref");  // markers are linked: byte-identical

  std::mt19937 random(16);
  std::uniform_int_distribution<long> moment(0, duration.count());
  for (int k = 0; k < 10; ++k) {
    const fs::path out = dir_ / ("killed" + std::to_string(k));
    const auto delay = std::chrono::microseconds(moment(random));
    SCOPED_TRACE("killed after " + std::to_string(delay.count()) + " us of about " +
                 std::to_string(duration.count()));
    run_and_kill(merge_args(out), dir_, delay);
    ASSERT_EQ(run(merge_args(out), dir_), 0) << read_file(dir_ / "stderr.txt");
    EXPECT_EQ(tree(out), reference);
    expect_no_empty_file_and_no_temporary(out);
  }
}

TEST_F(OutputSafety, RepeatedMergeRepairsAnEmptySceneToml) {
  ASSERT_EQ(run(batch_args(dir_ / "s0"), dir_), 0);
  const std::vector<std::string> merge = {"batch", "--merge", (dir_ / "s0").string(), "--out", (dir_ / "m").string()};
  ASSERT_EQ(run(merge, dir_), 0);
  // What a merge killed inside a plain copy_file of scene.toml left behind.
  const fs::path run_dir = *fs::directory_iterator(dir_ / "m" / "runs");
  const fs::path scene = run_dir / "scene.toml";
  const std::string expected = read_file(scene);
  ASSERT_FALSE(expected.empty());
  std::ofstream(scene, std::ios::trunc).close();
  ASSERT_EQ(run(merge, dir_), 0);
  EXPECT_EQ(read_file(scene), expected);
}

// A batch killed while writing its first batch.json leaves only that file's
// temporary (seen once in the kill test on a loaded machine): the directory
// still counts as empty, so the same batch starts there and the temporary goes.
TEST_F(OutputSafety, BatchKilledWritingItsFirstManifestStartsAgain) {
  const fs::path out = dir_ / "first";
  fs::create_directories(out);
  const fs::path stale = out / "batch.json.tmp.999999999";  // above any pid_max: no such process
  std::ofstream(stale) << "{\"runs\": [";
  ASSERT_EQ(run(batch_args(out, {"--resume"}), dir_), 0) << read_file(dir_ / "stderr.txt");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(out / "batch.json"));
}

TEST_F(OutputSafety, OnlyOurStaleTemporariesUnderOutAreRemoved) {
  ASSERT_EQ(run(batch_args(dir_ / "s0"), dir_), 0);
  const std::vector<std::string> merge = {"batch", "--merge", (dir_ / "s0").string(), "--out", (dir_ / "m").string()};
  ASSERT_EQ(run(merge, dir_), 0);
  const fs::path run_dir = *fs::directory_iterator(dir_ / "m" / "runs");
  // 999999999 exceeds any pid_max: no live process has it.
  const std::vector<fs::path> stale = {dir_ / "m" / "results.csv.tmp.999999999",
                                       run_dir / "scene.toml.tmp.999999999",
                                       run_dir / "thesis" / "trajectory.csv.tmp.999999999",
                                       run_dir / "exact" / "result.json.tmp.999999999"};
  const std::vector<fs::path> kept = {dir_ / "m" / "notes.txt.tmp.999999999",             // not a name we write
                                      run_dir / "thesis" / "trajectory.csv.tmp.12ab",     // not a PID
                                      run_dir / "thesis" / ("summary.json.tmp." + std::to_string(::getpid())),  // alive
                                      dir_ / "results.csv.tmp.999999999"};                // outside --out
  for (const auto& p : stale) write_file(p, "partial");
  for (const auto& p : kept) write_file(p, "keep");
  fs::create_symlink(dir_ / "results.csv.tmp.999999999", dir_ / "m" / "results.json.tmp.999999998");
  ASSERT_EQ(run(merge, dir_), 0) << read_file(dir_ / "stderr.txt");
  for (const auto& p : stale) EXPECT_FALSE(fs::exists(p)) << p;
  for (const auto& p : kept) EXPECT_EQ(read_file(p), "keep") << p;
  EXPECT_TRUE(fs::is_symlink(dir_ / "m" / "results.json.tmp.999999998"));

  // --resume of the shard cleans it the same way.
  write_file(run_dir.parent_path().parent_path().parent_path() / "s0" / "runs" / run_dir.filename() / "thesis" /
                 "summary.json.tmp.999999999",
             "partial");
  ASSERT_EQ(run(batch_args(dir_ / "s0", {"--resume"}), dir_), 0) << read_file(dir_ / "stderr.txt");
  EXPECT_FALSE(fs::exists(dir_ / "s0" / "runs" / run_dir.filename() / "thesis" / "summary.json.tmp.999999999"));
}

TEST_F(OutputSafety, SceneNamesReachTheTerminalWithoutControlCodes) {
  // ESC [ 2 J clears the screen; U+009B is the one-byte CSI of C1.
  write_file(dir_ / "esc.toml",
             "name = \"x\\u001b[2Jy\\u009bz\"\n"
             "simulation = { duration_s = 1.0, control_period_s = 0.01 }\n"
             "start = { position_m = [1.0, 1.0] }\n"
             "goal = { position_m = [10.0, 10.0] }\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"run", (dir_ / "esc.toml").string(), "--out", (dir_ / "r").string()},
        std::vector<std::string>{"compare", (dir_ / "esc.toml").string(), "--plants", "thesis", "--no-figure",
                                 "--out", (dir_ / "c").string()}}) {
    ASSERT_EQ(run(args, dir_), 0) << args[0] << ": " << read_file(dir_ / "stderr.txt");
    const std::string out = read_file(dir_ / "stdout.txt");
    EXPECT_EQ(out.find('\x1b'), std::string::npos) << args[0] << ": " << out;
    EXPECT_EQ(out.find("\xc2\x9b"), std::string::npos) << args[0] << ": " << out;
    EXPECT_NE(out.find("x\\x1b[2Jy\\u009bz"), std::string::npos) << args[0] << ": " << out;
  }
}

}  // namespace
