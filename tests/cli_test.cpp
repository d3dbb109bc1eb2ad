// The `trike` executable, run as a user runs it: exit statuses, messages of
// bad input, nothing written to --out on bad input, and the files of a run.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene_loader.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

namespace fs = std::filesystem;

const std::string kTrike = TRIKE_EXECUTABLE;
const std::string kScenes = std::string(TRIKE_SOURCE_DIR) + "/scenes";

using Result = test::CommandResult;

using test::read_text;

using test::shell_quoted;
std::string quoted(const std::string& s) { return shell_quoted(s); }

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("trike_cli_test_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result trike(const std::string& args) { return test::run_command(quoted(kTrike) + " " + args, dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  // A copy of a shipped scene with one line replaced (by its text).
  fs::path scene_with(const std::string& scene, const std::string& from, const std::string& to) {
    std::string text = read_text(kScenes + "/" + scene);
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write("bad.toml", text);
  }

  // 1-based line of the first occurrence of `text` in the file.
  static int line_of(const fs::path& p, const std::string& text) {
    const std::string all = read_text(p);
    auto at = all.find(text);
    if (!text.empty() && text[0] == '\n') ++at;  // the line after the newline
    return 1 + static_cast<int>(std::count(all.begin(), all.begin() + static_cast<long>(at), '\n'));
  }

  // Fig. 5.7a sensed by the ray ring with the given extra [sensor] lines, run
  // for 30 s on the thesis plant; returns trajectory.csv's bytes.
  std::string raycast_trajectory(const std::string& name, const std::string& sensor_lines) {
    std::string text = read_text(kScenes + "/fig5_7a.toml");
    const std::string from = "duration_s = 200.0";
    text.replace(text.find(from), from.size(), "duration_s = 30.0");
    text += "\n[sensor]\nkind = \"raycast\"\n" + sensor_lines;
    const fs::path scene = write(name + ".toml", text);
    const fs::path out = dir_ / name;
    const Result r = trike("run " + quoted(scene.string()) + " --plant thesis --out " + quoted(out.string()));
    EXPECT_EQ(r.status, 0) << r.err;
    return read_text(out / "trajectory.csv");
  }

  fs::path dir_;
};

TEST_F(Cli, HelpOnEverySubcommand) {
  for (const char* sub : {"", "run ", "replay "}) {
    const Result r = trike(std::string(sub) + "--help");
    EXPECT_EQ(r.status, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(trike("").status, 2);                                            // no subcommand
  EXPECT_EQ(trike("fly").status, 2);                                         // unknown subcommand
  EXPECT_EQ(trike("run").status, 2);                                         // no scene
  EXPECT_EQ(trike("run " + kScenes + "/fig5_1a.toml").status, 2);            // no --out
  const Result r = trike("run " + kScenes + "/fig5_1a.toml --plant warp --out " + quoted((dir_ / "o").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("thesis"), std::string::npos) << r.err;  // lists the valid plants
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(Cli, BadScenesExitTwoNameFileKeyLineAndWriteNothing) {
  struct Case {
    std::string from, to, key, what;
  };
  const std::vector<Case> cases = {
      // A leading newline: the obstacle's radius_m, not repulsion.influence_radius_m.
      {"\nradius_m = 2.0", "\nraduis_m = 2.0", "obstacles[0].raduis_m", "did you mean 'radius_m'"},
      {"\nradius_m = 2.0", "\nradius_m = \"2\"", "obstacles[0].radius_m", "expected a number"},
      {"\nradius_m = 2.0", "\nradius_m = -2.0", "obstacles[0].radius_m", "> 0"},
      {"position_m = [10.0, 10.0]", "position_m = [7.0, 4.5]", "goal.position_m", "inside obstacles[0]"},
      {"duration_s = 200.0", "duration_s = nan", "simulation.duration_s", "finite"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const fs::path scene = scene_with("fig5_4a.toml", c.from, c.to);
    const int line = line_of(scene, c.to);
    const fs::path out = dir_ / "out";
    const Result r = trike("run " + quoted(scene.string()) + " --plant thesis --out " + quoted(out.string()));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(scene.string() + ":" + std::to_string(line) + ":"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.what), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << "--out was created";
    EXPECT_TRUE(r.out.empty());
  }
}

TEST_F(Cli, BadInputLeavesAnExistingOutDirectoryEmpty) {
  const fs::path out = dir_ / "existing";
  fs::create_directories(out);
  const fs::path scene = scene_with("fig5_4a.toml", "\nradius_m = 2.0", "\nradius_m = -1.0");
  EXPECT_EQ(trike("run " + quoted(scene.string()) + " --out " + quoted(out.string())).status, 2);
  EXPECT_TRUE(fs::is_empty(out));
  // A bad command file for replay likewise.
  const fs::path commands = write("cmd.csv", "t_s,drive_torque_Nm\n0,1\n");
  const Result r = trike("replay " + kScenes + "/fig5_4a.toml --commands " + quoted(commands.string()) + " --out " +
                         quoted(out.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(commands.string() + ":1:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("steer_cmd_rad"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::is_empty(out));
}

TEST_F(Cli, OutThatIsAFileIsBadInput) {
  const fs::path file = write("a_file", "x");
  const Result r = trike("run " + kScenes + "/fig5_1a.toml --out " + quoted(file.string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("not a directory"), std::string::npos) << r.err;
}

TEST_F(Cli, SensorRealismIsSeededAndItsNeutralValuesChangeNothing) {
  const std::string plain = raycast_trajectory("plain", "noise_std_m = 0.02\n");
  // The new keys at their neutral values: the same bytes as without them.
  EXPECT_EQ(raycast_trajectory("neutral", "noise_std_m = 0.02\nbeam_width_deg = 0.0\nbeam_rays = 1\n"
                                                 "dropout_probability = 0.0\n"),
            plain);
  // Cone, dropout and noise together: one seed, one trajectory, byte for byte.
  const std::string realism = "noise_std_m = 0.02\nbeam_width_deg = 10.0\nbeam_rays = 5\ndropout_probability = 0.2\n";
  const std::string first = raycast_trajectory("first", realism + "seed = 3\n");
  EXPECT_EQ(raycast_trajectory("again", realism + "seed = 3\n"), first);
  EXPECT_NE(first, plain);
  // Another seed draws other losses, so the run differs.
  EXPECT_NE(raycast_trajectory("other_seed", realism + "seed = 4\n"), first);
}

TEST_F(Cli, RunWritesTrajectorySummaryAndSceneThenReplayReadsTheTrajectory) {
  const fs::path out = dir_ / "run";
  const Result r = trike("run " + kScenes + "/fig5_1a.toml --plant thesis --out " + quoted(out.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  // One line on stdout naming the scene, the plant and the outcome.
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
  EXPECT_NE(r.out.find("fig5_1a on thesis"), std::string::npos) << r.out;

  const std::string csv = read_text(out / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind(
                "t_s,x_m,y_m,heading_rad,steer_rad,steer_cmd_rad,v_x_mps,v_y_mps,yaw_rate_radps,"
                "omega1_radps,omega2_radps,omega3_radps,drive_torque_Nm,clearance_m,Fx1_N,Fy1_N,Fx2_N,Fy2_N,Fx3_N,"
                "Fy3_N,Gx1_N,Gy1_N,Gx2_N,Gy2_N,Gx3_N,Gy3_N,accel_cmd_x_mps2,accel_cmd_y_mps2,sensed_x_m,sensed_y_m,"
                "sensed_range_m",
                0),
            0u)
      << header;
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  // First data row: t = 0 at the start I(1, 1).
  const std::string first = csv.substr(header.size() + 1, 6);
  EXPECT_EQ(first, "0,1,1,");

  std::ifstream in(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"plant", "scene", "outcome", "reason", "reach_time_s", "min_clearance_m", "path_length_m",
                          "final_position_error_m", "max_abs_drive_torque_Nm", "steps", "duration_s",
                          "control_period_s", "settings"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["plant"], "thesis");
  EXPECT_EQ(j["scene"]["name"], "fig5_1a");
  const std::vector<std::string> outcomes = {"reached", "collided", "trapped", "timeout", "diverged"};
  EXPECT_NE(std::find(outcomes.begin(), outcomes.end(), j["outcome"].get<std::string>()), outcomes.end());
  EXPECT_TRUE(j["min_clearance_m"].is_null());  // no obstacles in Fig. 5.1
  const auto rows = static_cast<int>(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_EQ(j["steps"].get<int>() + 1, rows);

  // The resolved scene reproduces the run's scene.
  const Scene written = load_scene((out / "scene.toml").string());
  EXPECT_EQ(written.name, "fig5_1a");
  // No temporary files left behind.
  for (const auto& e : fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();

  // Any trajectory.csv is a command file.
  const fs::path replayed = dir_ / "replay";
  const Result rr = trike("replay " + kScenes + "/fig5_1a.toml --commands " + quoted((out / "trajectory.csv").string()) +
                          " --plant thesis --out " + quoted(replayed.string()));
  ASSERT_EQ(rr.status, 0) << rr.err;
  std::ifstream rin(replayed / "summary.json");
  const nlohmann::json rj = nlohmann::json::parse(rin);
  EXPECT_EQ(rj["settings"]["replay"]["command_rows"].get<int>(), rows);
  EXPECT_TRUE(fs::exists(replayed / "trajectory.csv"));
}

}  // namespace
}  // namespace trike
