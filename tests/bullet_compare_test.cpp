// `trike compare`, run as a user runs it: the run directories and
// compare.json it writes, its metrics recomputed independently from the
// trajectories it wrote, its agreement with `trike batch` on the same runs,
// and its refusal of bad --plants.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace trike {
namespace {

namespace fs = std::filesystem;

using test::read_text;

// trajectory.csv as columns by name (empty cells as NaN).
std::map<std::string, std::vector<double>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) names.push_back(cell);
  std::map<std::string, std::vector<double>> cols;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (size_t i = 0; i < names.size(); ++i) {
      if (!std::getline(row, cell, ',')) cell.clear();
      cols[names[i]].push_back(cell.empty() ? std::nan("") : std::stod(cell));
    }
  }
  return cols;
}

class Compare : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("trike_compare_test_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // fig5_1a cut to 10 s, to keep the test short.
    std::string text = read_text(fs::path(TRIKE_SOURCE_DIR) / "scenes" / "fig5_1a.toml");
    const std::string from = "duration_s = 200.0";
    ASSERT_NE(text.find(from), std::string::npos);
    text.replace(text.find(from), from.size(), "duration_s = 10.0");
    scene_ = dir_ / "fig5_1a_10s.toml";
    std::ofstream(scene_) << text;
  }
  void TearDown() override { fs::remove_all(dir_); }

  int trike(const std::string& args) {
    return test::run_command(test::shell_quoted(TRIKE_EXECUTABLE) + " " + args, dir_).status;
  }

  fs::path dir_, scene_;
};

TEST_F(Compare, MetricsAgreeWithTheTrajectoriesItWrote) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(trike("compare '" + scene_.string() + "' --out '" + out.string() + "' --plants exact,bullet"), 0)
      << read_text(dir_ / "stderr.txt");
  for (const char* plant : {"exact", "bullet"})
    for (const char* file : {"trajectory.csv", "summary.json", "scene.toml"})
      EXPECT_TRUE(fs::exists(out / plant / file)) << plant << "/" << file;
  const nlohmann::json j = nlohmann::json::parse(read_text(out / "compare.json"));
  ASSERT_EQ(j.at("plants"), nlohmann::json({"exact", "bullet"}));
  ASSERT_EQ(j.at("pairs").size(), 1u);
  const nlohmann::json& pair = j.at("pairs")[0];
  EXPECT_EQ(pair.at("plants"), nlohmann::json({"exact", "bullet"}));

  // Recompute the time-aligned position deviation from the two CSVs.
  const auto exact = read_csv(out / "exact" / "trajectory.csv");
  const auto bullet = read_csv(out / "bullet" / "trajectory.csv");
  const size_t n = std::min(exact.at("t_s").size(), bullet.at("t_s").size());
  ASSERT_GT(n, 900u);
  double sum_sq = 0.0, max_d = 0.0;
  for (size_t k = 0; k < n; ++k) {
    ASSERT_DOUBLE_EQ(exact.at("t_s")[k], bullet.at("t_s")[k]);
    const double d = std::hypot(exact.at("x_m")[k] - bullet.at("x_m")[k], exact.at("y_m")[k] - bullet.at("y_m")[k]);
    sum_sq += d * d;
    max_d = std::max(max_d, d);
  }
  ASSERT_GT(max_d, 0.0);  // two plants, two trajectories: not the same numbers twice
  // The CSV holds the states to 17 significant digits: the two computations
  // agree to round-off.
  EXPECT_NEAR(pair.at("position_rms_m").get<double>(), std::sqrt(sum_sq / n), 1e-9);
  EXPECT_NEAR(pair.at("position_max_m").get<double>(), max_d, 1e-9);

  // Bullet's maximum lateral slip, from the contact slip columns.
  double max_slip = 0.0;
  for (const char* c : {"slip_lat1_mps", "slip_lat2_mps", "slip_lat3_mps"})
    for (double v : bullet.at(c))
      if (!std::isnan(v)) max_slip = std::max(max_slip, std::abs(v));
  EXPECT_NEAR(j.at("bullet").at("max_lateral_slip_mps").get<double>(), max_slip, 1e-12);
  // Rolling wheels: the slip stays at the contact solver's level.
  EXPECT_LT(max_slip, 1e-2);
}

// --laws: every plant but the thesis loop runs each law, runs named
// <plant>-<law>, pairs within a law; Bullet's acceleration residual against
// the feasible part recomputed from the columns it wrote.
TEST_F(Compare, LawsSideBySide) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(trike("compare '" + scene_.string() + "' --out '" + out.string() +
                  "' --plants thesis,bullet --laws thesis,curvature --no-figure"),
            0)
      << read_text(dir_ / "stderr.txt");
  const nlohmann::json j = nlohmann::json::parse(read_text(out / "compare.json"));
  EXPECT_EQ(j.at("plants"), nlohmann::json({"thesis-thesis", "bullet-thesis", "bullet-curvature"}));
  EXPECT_EQ(j.at("laws"), nlohmann::json({"thesis", "curvature"}));
  ASSERT_EQ(j.at("pairs").size(), 1u);
  EXPECT_EQ(j.at("pairs")[0].at("plants"), nlohmann::json({"thesis-thesis", "bullet-thesis"}));
  EXPECT_FALSE(j.contains("bullet"));  // two Bullet runs: see bullet_runs
  for (const char* run : {"bullet-thesis", "bullet-curvature"}) {
    ASSERT_TRUE(j.at("bullet_runs").contains(run)) << run;
    const auto csv = read_csv(out / run / "trajectory.csv");
    double sum_sq = 0.0;
    int n = 0;
    for (size_t k = 0; k + 1 < csv.at("t_s").size(); ++k) {  // the last row applies nothing
      const double dx = csv.at("accel_real_x_mps2")[k] - csv.at("accel_feasible_x_mps2")[k];
      const double dy = csv.at("accel_real_y_mps2")[k] - csv.at("accel_feasible_y_mps2")[k];
      sum_sq += dx * dx + dy * dy;
      ++n;
    }
    // 17 significant digits in the CSV: round-off agreement.
    EXPECT_NEAR(j.at("bullet_runs").at(run).at("accel_residual_vs_feasible_rms_mps2").get<double>(),
                std::sqrt(sum_sq / n), 1e-9)
        << run;
    const nlohmann::json summary = nlohmann::json::parse(read_text(out / run / "summary.json"));
    EXPECT_EQ(summary.at("settings").at("controller").at("law"), std::string(run).substr(7));
  }
}

// --jobs 2 runs the plants side by side; every file is byte-identical to
// the one --jobs 1 writes (the runs are independent and deterministic).
TEST_F(Compare, ParallelPlantsWriteWhatSequentialPlantsWrite) {
  const std::string plants = " --plants thesis,exact,bullet --no-figure";
  ASSERT_EQ(trike("compare '" + scene_.string() + "' --jobs 1 --out '" + (dir_ / "j1").string() + "'" + plants), 0)
      << read_text(dir_ / "stderr.txt");
  ASSERT_EQ(trike("compare '" + scene_.string() + "' --jobs 2 --out '" + (dir_ / "j2").string() + "'" + plants), 0)
      << read_text(dir_ / "stderr.txt");
  EXPECT_EQ(read_text(dir_ / "j2" / "compare.json"), read_text(dir_ / "j1" / "compare.json"));
  for (const char* plant : {"thesis", "exact", "bullet"})
    for (const char* file : {"trajectory.csv", "summary.json", "scene.toml"}) {
      const std::string one = read_text(dir_ / "j1" / plant / file);
      EXPECT_FALSE(one.empty()) << plant << "/" << file;
      EXPECT_EQ(read_text(dir_ / "j2" / plant / file), one) << plant << "/" << file;
    }
}

// results.csv as rows of cells by column name (quoted cells unquoted).
std::vector<std::map<std::string, std::string>> read_results_csv(const fs::path& p) {
  std::ifstream in(p);
  auto cells = [](const std::string& line) {
    std::vector<std::string> out(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        out.emplace_back();
      } else {
        out.back() += c;
      }
    }
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = cells(line);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> values = cells(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) row[names[i]] = values[i];
    rows.push_back(row);
  }
  return rows;
}

// The same scene through `trike compare` and `trike batch`: compare.json's
// exact-vs-Bullet pair and results.csv's exact row report the same
// deviations, with the same sign (exact minus Bullet). Both come from one
// metrics module, and the recorded trajectories read back to the doubles
// of the runs (shortest round-trip decimals), so they agree exactly.
TEST_F(Compare, CompareJsonAndBatchResultsAgreeOnTheSameRuns) {
  // A goal 2.2 m away (fig5_1a's gains): both plants reach it within the
  // duration, so the reach-time difference is a number on both sides.
  std::string text = read_text(fs::path(TRIKE_SOURCE_DIR) / "scenes" / "fig5_1a.toml");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"duration_s = 200.0", "duration_s = 30.0"},
           {"position_m = [10.0, 10.0]", "position_m = [3.0, 2.0]"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  ASSERT_NE(text.find("[expect]"), std::string::npos);
  text.erase(text.find("[expect]"));  // its reach time is the full scene's
  const fs::path scene = dir_ / "near_goal.toml";
  std::ofstream(scene) << text;

  ASSERT_EQ(trike("compare '" + scene.string() + "' --out '" + (dir_ / "c").string() +
                  "' --plants exact,bullet --no-figure"),
            0)
      << read_text(dir_ / "stderr.txt");
  ASSERT_EQ(trike("batch '" + scene.string() + "' --out '" + (dir_ / "b").string() + "' --plants exact,bullet"), 0)
      << read_text(dir_ / "stderr.txt");

  const nlohmann::json j = nlohmann::json::parse(read_text(dir_ / "c" / "compare.json"));
  ASSERT_EQ(j.at("pairs").size(), 1u);
  const nlohmann::json& pair = j.at("pairs")[0];
  ASSERT_EQ(pair.at("plants"), nlohmann::json({"exact", "bullet"}));
  const auto rows = read_results_csv(dir_ / "b" / "results.csv");
  ASSERT_EQ(rows.size(), 2u);
  std::map<std::string, std::map<std::string, std::string>> by_plant;
  for (const auto& r : rows) by_plant[r.at("plant")] = r;
  ASSERT_TRUE(by_plant.count("exact") && by_plant.count("bullet"));
  const auto& exact = by_plant.at("exact");

  // The runs themselves: the same outcome and reach time on both sides.
  for (const char* plant : {"exact", "bullet"}) {
    const nlohmann::json& run = j.at("runs").at(plant);
    ASSERT_EQ(run.at("outcome"), "reached") << plant;
    EXPECT_EQ(by_plant.at(plant).at("outcome"), "reached") << plant;
    EXPECT_EQ(std::stod(by_plant.at(plant).at("reach_time_s")), run.at("reach_time_s").get<double>()) << plant;
    EXPECT_EQ(std::stod(by_plant.at(plant).at("path_length_m")), run.at("path_length_m").get<double>()) << plant;
  }
  // The sign convention: the run minus its reference (Bullet).
  const double reach_difference_s = pair.at("reach_time_difference_s").get<double>();
  EXPECT_EQ(reach_difference_s,
            j.at("runs").at("exact").at("reach_time_s").get<double>() -
                j.at("runs").at("bullet").at("reach_time_s").get<double>());
  EXPECT_EQ(std::stod(exact.at("reach_time_deviation_from_bullet_s")), reach_difference_s);
  // Two plants, two paths: a deviation that is not zero, the same on both sides.
  ASSERT_GT(pair.at("position_max_m").get<double>(), 0.0);
  EXPECT_EQ(std::stod(exact.at("max_position_deviation_from_bullet_m")), pair.at("position_max_m").get<double>());
  // Bullet is its own reference: no deviation columns on its row.
  EXPECT_EQ(by_plant.at("bullet").at("reach_time_deviation_from_bullet_s"), "");
  EXPECT_EQ(by_plant.at("bullet").at("max_position_deviation_from_bullet_m"), "");
}

TEST_F(Compare, RejectsUnknownPlantsBeforeWritingAnything) {
  const fs::path out = dir_ / "out";
  EXPECT_EQ(trike("compare '" + scene_.string() + "' --out '" + out.string() + "' --plants exact,nosuch"), 2);
  EXPECT_NE(read_text(dir_ / "stderr.txt").find("nosuch"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace trike
