// Scene files: every shipped scene loads and round-trips through the
// scene.toml writer; every kind of bad input is an InputError that names the
// file, the key and the line.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "recording/scene_toml.hpp"
#include "scene/scene_loader.hpp"

namespace trike {
namespace {

const std::string kSceneDir = std::string(TRIKE_SOURCE_DIR) + "/scenes";

// A small valid scene; tests break one line of it at a time. Line numbers
// below refer to this text (line 1 = `name = ...`).
const std::string kGood =
    "name = \"good\"\n"                       // 1
    "[simulation]\n"                          // 2
    "duration_s = 50.0\n"                     // 3
    "control_period_s = 0.01\n"               // 4
    "[start]\n"                               // 5
    "position_m = [1.0, 1.0]\n"               // 6
    "heading_deg = 0.0\n"                     // 7
    "[goal]\n"                                // 8
    "position_m = [10.0, 10.0]\n"             // 9
    "tolerance_m = 0.1\n"                     // 10
    "[controller]\n"                          // 11
    "stiffness_N_per_m = 1.0\n"               // 12
    "damping_Ns_per_m = 8.9\n"                // 13
    "steering = \"realistic\"\n"              // 14
    "steering_stiffness_Nm_per_rad = 1.0\n"   // 15
    "[repulsion]\n"                           // 16
    "stiffness = 10.0\n"                      // 17
    "damping = 1.0\n"                         // 18
    "influence_radius_m = 2.0\n"              // 19
    "[[obstacles]]\n"                         // 20
    "center_m = [7.0, 4.0]\n"                 // 21
    "radius_m = 2.0\n";                       // 22

std::string replace_line(const std::string& text, int line, const std::string& replacement) {
  std::string out;
  std::size_t start = 0;
  for (int n = 1; start < text.size(); ++n) {
    const std::size_t end = text.find('\n', start);
    const std::string current = text.substr(start, end - start);
    out += (n == line ? replacement : current) + "\n";
    start = end + 1;
  }
  return out;
}

// Loads `text` as "bad.toml" and returns the InputError's message ("" if none).
std::string load_error(const std::string& text) {
  try {
    load_scene_from_string(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_message_has(const std::string& message, const std::vector<std::string>& parts) {
  ASSERT_FALSE(message.empty()) << "no InputError was thrown";
  for (const auto& p : parts) EXPECT_NE(message.find(p), std::string::npos) << "'" << p << "' not in: " << message;
}

TEST(SceneLoader, GoodSceneLoadsWithItsValues) {
  const Scene s = load_scene_from_string(kGood, "good.toml");
  EXPECT_EQ(s.name, "good");
  EXPECT_EQ(s.source_path, "good.toml");
  EXPECT_EQ(s.duration_s, 50.0);
  EXPECT_EQ(s.control_period_s, 0.01);
  EXPECT_EQ(s.start_position_m, Vec2(1.0, 1.0));
  EXPECT_EQ(s.goal_position_m, Vec2(10.0, 10.0));
  EXPECT_EQ(s.attraction.damping_Ns_per_m, 8.9);
  EXPECT_EQ(s.steering.mode, SteeringMode::Realistic);
  EXPECT_EQ(s.repulsion.damping_Ns_per_m, 1.0);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].center_m, Vec2(7.0, 4.0));
  EXPECT_EQ(s.obstacles[0].radius_m, 2.0);
  // No height_m given: the obstacle takes bullet.obstacle_height_m.
  EXPECT_EQ(s.obstacles[0].height_m, s.bullet.obstacle_height_m);
}

TEST(SceneLoader, IntegersAreAcceptedAsNumbers) {
  const Scene s = load_scene_from_string(replace_line(kGood, 22, "radius_m = 2"), "good.toml");
  EXPECT_EQ(s.obstacles[0].radius_m, 2.0);
}

TEST(SceneLoader, RobotOverridesAndOptionalTables) {
  const Scene s = load_scene_from_string(kGood +
                                             "[robot]\nframe_mass_kg = 25.0\n"
                                             "[thesis]\nposition_integration = \"literal_body\"\n"
                                             "[sensor]\nkind = \"raycast\"\nrays = 36\n"
                                             "[expect]\noutcome = \"reached\"\nreach_time_s = [60, 70]\n",
                                         "good.toml");
  EXPECT_EQ(s.robot.frame_mass_kg, 25.0);
  EXPECT_EQ(s.thesis.position, ThesisPositionIntegration::LiteralBody);
  EXPECT_EQ(s.sensor.kind, SensorKind::Raycast);
  EXPECT_EQ(s.sensor.rays, 36);
  ASSERT_TRUE(s.expect.outcome.has_value());
  EXPECT_EQ(*s.expect.outcome, "reached");
  ASSERT_TRUE(s.expect.reach_time_s.has_value());
  EXPECT_EQ(s.expect.reach_time_s->lo, 60.0);
  EXPECT_EQ(s.expect.reach_time_s->hi, 70.0);
}

// --- Bad scenes: the five cases of the issue, then the other checks. ---

TEST(SceneLoader, MisspeltKeyNamesFileLineKeyAndSuggestsTheNearest) {
  const std::string m = load_error(replace_line(kGood, 22, "raduis_m = 2.0"));
  expect_message_has(m, {"bad.toml:22:", "obstacles[0].raduis_m", "unknown key", "did you mean 'radius_m'"});
}

TEST(SceneLoader, MisspeltTableIsSuggestedToo) {
  const std::string m = load_error(replace_line(kGood, 16, "[repulsoin]"));
  expect_message_has(m, {"bad.toml:16:", "repulsoin", "did you mean 'repulsion'"});
}

TEST(SceneLoader, WrongTypeNamesWhatWasExpected) {
  const std::string m = load_error(replace_line(kGood, 22, "radius_m = \"two\""));
  expect_message_has(m, {"bad.toml:22:", "obstacles[0].radius_m", "expected a number", "a string"});
}

TEST(SceneLoader, WrongTypeOfPoint) {
  const std::string m = load_error(replace_line(kGood, 6, "position_m = [1.0, 1.0, 3.0]"));
  expect_message_has(m, {"bad.toml:6:", "start.position_m", "expected a point [x, y]", "3 elements"});
}

TEST(SceneLoader, NegativeRadius) {
  const std::string m = load_error(replace_line(kGood, 22, "radius_m = -2.0"));
  expect_message_has(m, {"bad.toml:22:", "obstacles[0].radius_m", "> 0", "-2"});
}

TEST(SceneLoader, ZeroRadius) {
  const std::string m = load_error(replace_line(kGood, 22, "radius_m = 0.0"));
  expect_message_has(m, {"bad.toml:22:", "obstacles[0].radius_m", "> 0"});
}

TEST(SceneLoader, GoalInsideAnObstacle) {
  const std::string m = load_error(replace_line(kGood, 9, "position_m = [7.5, 4.5]"));
  expect_message_has(m, {"bad.toml:9:", "goal.position_m", "inside obstacles[0]"});
}

TEST(SceneLoader, StartInsideAnObstacle) {
  const std::string m = load_error(replace_line(kGood, 6, "position_m = [6.0, 3.0]"));
  expect_message_has(m, {"bad.toml:6:", "start.position_m", "inside obstacles[0]"});
}

TEST(SceneLoader, NonFiniteNumbers) {
  for (const char* v : {"inf", "-inf", "nan"}) {
    const std::string m = load_error(replace_line(kGood, 3, std::string("duration_s = ") + v));
    expect_message_has(m, {"bad.toml:3:", "simulation.duration_s", "finite"});
  }
  const std::string m = load_error(replace_line(kGood, 21, "center_m = [nan, 4.0]"));
  expect_message_has(m, {"bad.toml:21:", "obstacles[0].center_m[0]", "finite"});
}

TEST(SceneLoader, TimeStepMustBePositiveAndAtMostTheDuration) {
  expect_message_has(load_error(replace_line(kGood, 4, "control_period_s = 0.0")),
                     {"bad.toml:4:", "simulation.control_period_s", "> 0"});
  expect_message_has(load_error(replace_line(kGood, 4, "control_period_s = 60.0")),
                     {"bad.toml:4:", "simulation.control_period_s", "<= duration_s"});
  expect_message_has(load_error(replace_line(kGood, 3, "duration_s = -1.0")),
                     {"bad.toml:3:", "simulation.duration_s", "> 0"});
}

TEST(SceneLoader, GainsMustBeNonNegative) {
  expect_message_has(load_error(replace_line(kGood, 12, "stiffness_N_per_m = -1.0")),
                     {"bad.toml:12:", "controller.stiffness_N_per_m", ">= 0"});
  expect_message_has(load_error(replace_line(kGood, 18, "damping = -0.5")),
                     {"bad.toml:18:", "repulsion.damping", ">= 0"});
  expect_message_has(load_error(replace_line(kGood, 15, "steering_stiffness_Nm_per_rad = 0.0")),
                     {"bad.toml:15:", "controller.steering_stiffness_Nm_per_rad", "> 0"});
}

TEST(SceneLoader, UnknownEnumValueSuggestsTheNearest) {
  const std::string m = load_error(replace_line(kGood, 14, "steering = \"idael\""));
  expect_message_has(m, {"bad.toml:14:", "controller.steering", "ideal, realistic", "did you mean \"ideal\""});
}

TEST(SceneLoader, RobotParametersAreValidated) {
  const std::string m = load_error(kGood + "[robot]\nframe_mass_kg = -20.0\n");
  expect_message_has(m, {"bad.toml:24:", "robot.frame_mass_kg", "> 0"});
  const std::string typo = load_error(kGood + "[robot]\nframe_mass = 20.0\n");
  expect_message_has(typo, {"bad.toml:24:", "robot.frame_mass", "did you mean 'frame_mass_kg'"});
}

TEST(SceneLoader, IntegersWhereIntegersAreNeeded) {
  const std::string m = load_error(kGood + "[sensor]\nrays = 24.5\n");
  expect_message_has(m, {"bad.toml:24:", "sensor.rays", "expected an integer"});
}

TEST(SceneLoader, ExpectRangesMustBeOrdered) {
  const std::string m = load_error(kGood + "[expect]\nreach_time_s = [70.0, 60.0]\n");
  expect_message_has(m, {"bad.toml:24:", "expect.reach_time_s", "lo <= hi"});
}

TEST(SceneLoader, MissingRequiredKeys) {
  expect_message_has(load_error(replace_line(kGood, 1, "")), {"bad.toml", "name", "missing"});
  expect_message_has(load_error(replace_line(kGood, 22, "")), {"bad.toml:20:", "obstacles[0].radius_m", "missing"});
}

TEST(SceneLoader, TomlSyntaxErrorHasLineAndColumn) {
  const std::string m = load_error(replace_line(kGood, 17, "stiffness = = 10"));
  expect_message_has(m, {"bad.toml:17:", "TOML syntax error"});
}

TEST(SceneLoader, DefaultValueProblemsSayTheKeyWasNotSet) {
  // duration below the default control period (0.01 s) without setting it.
  const std::string m = load_error(replace_line(replace_line(kGood, 4, ""), 3, "duration_s = 0.001"));
  expect_message_has(m, {"simulation.control_period_s", "default value"});
}

TEST(SceneLoader, FileErrorsNameThePath) {
  const std::string missing = kSceneDir + "/no_such_scene.toml";
  try {
    load_scene(missing);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_message_has(e.what(), {missing, "cannot open"});
  }
  // A file on disk reports its own path and line.
  const auto path = std::filesystem::temp_directory_path() / "trike_scene_test_bad.toml";
  {
    std::ofstream out(path);
    out << replace_line(kGood, 22, "radius_m = -1.0");
  }
  try {
    load_scene(path.string());
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_message_has(e.what(), {path.string() + ":22:", "obstacles[0].radius_m"});
  }
  std::filesystem::remove(path);
}

TEST(SceneLoader, ValidateSceneChecksCodeBuiltScenes) {
  Scene s;
  s.name = "built";
  EXPECT_NO_THROW(validate_scene(s));
  s.obstacles.push_back(Obstacle{Vec2(10.0, 10.0), 1.0, 0.5});  // covers the default goal
  try {
    validate_scene(s);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    expect_message_has(e.what(), {"goal.position_m", "inside obstacles[0]"});
  }
}

// --- Round trip through the scene.toml writer. ---

void expect_same_scene(const Scene& a, const Scene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  // Exact equality: the writer prints the shortest decimal that reads back to
  // the same double.
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.control_period_s, b.control_period_s);
  EXPECT_EQ(a.start_position_m, b.start_position_m);
  EXPECT_EQ(a.start_heading_deg, b.start_heading_deg);
  EXPECT_EQ(a.goal_position_m, b.goal_position_m);
  EXPECT_EQ(a.goal_tolerance_m, b.goal_tolerance_m);
  EXPECT_EQ(a.attraction.stiffness_N_per_m, b.attraction.stiffness_N_per_m);
  EXPECT_EQ(a.attraction.damping_Ns_per_m, b.attraction.damping_Ns_per_m);
  EXPECT_EQ(a.steering.mode, b.steering.mode);
  EXPECT_EQ(a.steering.stiffness_Nm_per_rad, b.steering.stiffness_Nm_per_rad);
  EXPECT_EQ(a.steering.damping_factor, b.steering.damping_factor);
  EXPECT_EQ(a.repulsion.stiffness_N_per_m2, b.repulsion.stiffness_N_per_m2);
  EXPECT_EQ(a.repulsion.damping_Ns_per_m, b.repulsion.damping_Ns_per_m);
  EXPECT_EQ(a.repulsion.influence_radius_m, b.repulsion.influence_radius_m);
  EXPECT_EQ(a.repulsion.mode, b.repulsion.mode);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].center_m, b.obstacles[i].center_m);
    EXPECT_EQ(a.obstacles[i].radius_m, b.obstacles[i].radius_m);
    EXPECT_EQ(a.obstacles[i].height_m, b.obstacles[i].height_m);
  }
  for (const auto& name : tricycle_param_names()) {
    TricycleParams ra = a.robot, rb = b.robot;
    EXPECT_EQ(*tricycle_param_field(ra, name), *tricycle_param_field(rb, name)) << name;
  }
  EXPECT_EQ(a.expect.outcome, b.expect.outcome);
  ASSERT_EQ(a.expect.reach_time_s.has_value(), b.expect.reach_time_s.has_value());
  if (a.expect.reach_time_s) {
    EXPECT_EQ(a.expect.reach_time_s->lo, b.expect.reach_time_s->lo);
    EXPECT_EQ(a.expect.reach_time_s->hi, b.expect.reach_time_s->hi);
  }
  ASSERT_EQ(a.expect.min_clearance_m.has_value(), b.expect.min_clearance_m.has_value());
  if (a.expect.min_clearance_m) {
    EXPECT_EQ(a.expect.min_clearance_m->lo, b.expect.min_clearance_m->lo);
    EXPECT_EQ(a.expect.min_clearance_m->hi, b.expect.min_clearance_m->hi);
  }
  EXPECT_EQ(a.thesis.position, b.thesis.position);
  EXPECT_EQ(a.exact.substep_s, b.exact.substep_s);
  EXPECT_EQ(a.bullet.physics_step_s, b.bullet.physics_step_s);
  EXPECT_EQ(a.bullet.solver, b.bullet.solver);
  EXPECT_EQ(a.bullet.solver_iterations, b.bullet.solver_iterations);
  EXPECT_EQ(a.bullet.residual_threshold_m2ps2, b.bullet.residual_threshold_m2ps2);
  EXPECT_EQ(a.bullet.friction, b.bullet.friction);
  EXPECT_EQ(a.bullet.wheel_shape, b.bullet.wheel_shape);
  EXPECT_EQ(a.bullet.cm_height_m, b.bullet.cm_height_m);
  EXPECT_EQ(a.bullet.obstacle_height_m, b.bullet.obstacle_height_m);
  EXPECT_EQ(a.sensor.kind, b.sensor.kind);
  EXPECT_EQ(a.sensor.rays, b.sensor.rays);
  EXPECT_EQ(a.sensor.range_m, b.sensor.range_m);
  EXPECT_EQ(a.sensor.noise_std_m, b.sensor.noise_std_m);
  EXPECT_EQ(a.sensor.beam_width_deg, b.sensor.beam_width_deg);
  EXPECT_EQ(a.sensor.beam_rays, b.sensor.beam_rays);
  EXPECT_EQ(a.sensor.dropout_probability, b.sensor.dropout_probability);
  EXPECT_EQ(a.sensor.seed, b.sensor.seed);
}

TEST(SceneToml, EveryShippedSceneLoadsAndRoundTrips) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSceneDir)) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const Scene original = load_scene(entry.path().string());
    const Scene again = load_scene_from_string(scene_to_toml(original), "written.toml");
    expect_same_scene(original, again);
    ++count;
  }
  // The nine thesis figures at least.
  EXPECT_GE(count, 9);
}

TEST(SceneToml, NonDefaultValuesRoundTrip) {
  // Values chosen to exercise every branch of the writer: awkward decimals,
  // integers, non-default enums, inertia overrides, quotes in strings.
  const Scene original = load_scene_from_string(
      replace_line(kGood, 1, "name = \"odd \\\"name\\\"\"\ndescription = \"line one\\nline two\"") +
          "[thesis]\nposition_integration = \"literal_body\"\n"
          "[exact]\nsubstep_s = 0.0005\n"
          "[bullet]\nphysics_step_s = 0.002\nsolver = \"mlcp_lemke\"\nsolver_iterations = 80\n"
          "residual_threshold_m2ps2 = 1.5e-7\nfriction = 0.7\nwheel_shape = \"cylinder\"\n"
          "cm_height_m = 0.21\nobstacle_height_m = 1.25\n"
          "[sensor]\nkind = \"raycast\"\nrays = 72\nrange_m = 3.3\nnoise_std_m = 0.01\nseed = 42\n"
          "beam_width_deg = 4.7\nbeam_rays = 7\ndropout_probability = 0.15000000000000002\n"
          "[robot]\nframe_mass_kg = 21.3\nfront_wheel_steer_inertia_kgm2 = 0.00123\n"
          "[expect]\noutcome = \"trapped\"\nmin_clearance_m = [0.1, 0.30000000000000004]\n",
      "odd.toml");
  const Scene again = load_scene_from_string(scene_to_toml(original), "written.toml");
  expect_same_scene(original, again);
  EXPECT_EQ(again.name, "odd \"name\"");
  EXPECT_EQ(again.description, "line one\nline two");
  EXPECT_EQ(again.sensor.seed, 42u);
  EXPECT_EQ(again.sensor.beam_rays, 7);
  EXPECT_EQ(again.sensor.dropout_probability, 0.15000000000000002);
  EXPECT_EQ(again.robot.front_wheel_steer_inertia_kgm2, 0.00123);
  EXPECT_LT(again.robot.frame_yaw_inertia_kgm2, 0.0);  // still derived
}

}  // namespace
}  // namespace trike

namespace trike {
namespace {

const char* kShapesScene = R"(
name = "shapes"
start = { position_m = [1.0, 1.0] }
goal = { position_m = [10.0, 10.0] }
[[obstacles]]
center_m = [7.0, 4.0]
radius_m = 2.0
[[obstacles]]
shape = "box"
center_m = [3.0, 6.0]
size_m = [2.0, 0.5]
yaw_deg = 30.0
height_m = 0.8
[[obstacles]]
shape = "polygon"
vertices_m = [[5.0, 8.0], [5.0, 9.0], [6.0, 9.0], [6.0, 8.5], [5.5, 8.5], [5.5, 8.0]]
[[walls]]
from_m = [0.0, 12.0]
to_m = [12.0, 12.0]
thickness_m = 0.2
)";

TEST(SceneShapes, EveryShapeLoadsWithItsKeysAndWallsComeLast) {
  const Scene s = load_scene_from_string(kShapesScene, "shapes.toml");
  ASSERT_EQ(s.obstacles.size(), 4u);
  EXPECT_EQ(s.obstacles[0].shape, ObstacleKind::Circle);
  EXPECT_EQ(s.obstacles[1].shape, ObstacleKind::Box);
  EXPECT_EQ(s.obstacles[1].length_m, 2.0);
  EXPECT_EQ(s.obstacles[1].width_m, 0.5);
  EXPECT_EQ(s.obstacles[1].yaw_deg, 30.0);
  EXPECT_EQ(s.obstacles[1].height_m, 0.8);
  EXPECT_EQ(s.obstacles[2].shape, ObstacleKind::Polygon);
  EXPECT_EQ(s.obstacles[2].vertices_m.size(), 6u);  // as written (clockwise here)
  EXPECT_EQ(s.obstacles[2].height_m, s.bullet.obstacle_height_m);
  EXPECT_EQ(s.obstacles[3].shape, ObstacleKind::Wall);
  EXPECT_EQ(s.obstacles[3].thickness_m, 0.2);
  EXPECT_EQ(obstacle_key(s.obstacles, 2), "obstacles[2]");
  EXPECT_EQ(obstacle_key(s.obstacles, 3), "walls[0]");
}

TEST(SceneShapes, SceneTomlWritesEveryShapeBackToTheSameValues) {
  const Scene a = load_scene_from_string(kShapesScene, "shapes.toml");
  const std::string text = scene_to_toml(a);
  const Scene b = load_scene_from_string(text, "written.toml");
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const Obstacle &x = a.obstacles[i], &y = b.obstacles[i];
    EXPECT_EQ(x.shape, y.shape) << i;
    EXPECT_EQ(x.center_m, y.center_m) << i;
    EXPECT_EQ(x.height_m, y.height_m) << i;
    EXPECT_EQ(x.length_m, y.length_m) << i;
    EXPECT_EQ(x.width_m, y.width_m) << i;
    EXPECT_EQ(x.yaw_deg, y.yaw_deg) << i;
    EXPECT_EQ(x.vertices_m, y.vertices_m) << i;
    EXPECT_EQ(x.from_m, y.from_m) << i;
    EXPECT_EQ(x.to_m, y.to_m) << i;
    EXPECT_EQ(x.thickness_m, y.thickness_m) << i;
  }
  // A circle is written without a shape key, as circle scenes always were.
  const std::size_t first = text.find("[[obstacles]]");
  EXPECT_EQ(text.substr(first, text.find("[[obstacles]]", first + 1) - first).find("shape"), std::string::npos);
}

}  // namespace
}  // namespace trike
