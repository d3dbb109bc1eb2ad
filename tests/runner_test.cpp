// The runner: footprint clearance against hand-worked geometry, the exact
// sensor's closest points, the trapped criterion, and the outcome
// classification of runs whose motion is prescribed (so that reach and
// collision times are known in closed form). Also command files and the
// trajectory.csv / summary.json writers.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "model/numerical_fault.hpp"
#include "recording/atomic_file.hpp"
#include "recording/run_dir.hpp"
#include "recording/trajectory_csv.hpp"
#include "runner/compare.hpp"
#include "runner/exact_sensor.hpp"
#include "runner/runner.hpp"
#include "scene/scene_loader.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;
constexpr double kPi = std::numbers::pi;

// Appendix D robot: c = 2b/3 = 0.26667 m, b - c = 0.13333 m, r_w1 = 0.07 m,
// r_w2 = 0.1 m, l = 0.3 m. Footprint by hand: rear x = -(0.26667 + 0.1),
// front x = 0.13333 + 0.07, half width 0.15.
const double kRearX = -(0.4 * 2.0 / 3.0 + 0.1);
const double kFrontX = (0.4 - 0.4 * 2.0 / 3.0) + 0.07;

// Round-off of a few additions and one rotation: 1e-12 m is far below any
// length in these cases and far above double precision at their size.
constexpr double kGeomTol = 1e-12;

TEST(Footprint, MatchesTheRobotDimensions) {
  const BodyFootprint f = body_footprint(TricycleParams{});
  EXPECT_TRUE(Near(f.rear_x_m, kRearX, 0, kGeomTol));
  EXPECT_TRUE(Near(f.front_x_m, kFrontX, 0, kGeomTol));
  EXPECT_TRUE(Near(f.half_width_m, 0.15, 0, kGeomTol));
}

TEST(Footprint, ClearanceToCirclesAheadBesideBehindAndAtACorner) {
  const BodyFootprint f = body_footprint(TricycleParams{});
  const Vec2 origin(0.0, 0.0);
  // Ahead on the body x axis: distance from the front edge.
  EXPECT_TRUE(Near(footprint_clearance_m(f, origin, 0.0, Obstacle{Vec2(2.0, 0.0), 1.0, 0.5}), 2.0 - kFrontX - 1.0,
                   0, kGeomTol));
  // Behind: distance from the rear edge.
  EXPECT_TRUE(Near(footprint_clearance_m(f, origin, 0.0, Obstacle{Vec2(-2.0, 0.0), 0.5, 0.5}), 2.0 + kRearX - 0.5,
                   0, kGeomTol));
  // Beside (left): distance from the long side, l/2 = 0.15.
  EXPECT_TRUE(Near(footprint_clearance_m(f, origin, 0.0, Obstacle{Vec2(0.0, 1.0), 0.5, 0.5}), 1.0 - 0.15 - 0.5, 0,
                   kGeomTol));
  // Diagonal: distance to the front-left corner (kFrontX, 0.15).
  EXPECT_TRUE(Near(footprint_clearance_m(f, origin, 0.0, Obstacle{Vec2(1.0, 1.0), 0.5, 0.5}),
                   std::hypot(1.0 - kFrontX, 1.0 - 0.15) - 0.5, 0, kGeomTol));
  // Centre inside the rectangle: minus the radius.
  EXPECT_TRUE(Near(footprint_clearance_m(f, origin, 0.0, Obstacle{Vec2(0.1, 0.05), 0.4, 0.5}), -0.4, 0, kGeomTol));
}

TEST(Footprint, FollowsThePoseOfTheRobot) {
  const BodyFootprint f = body_footprint(TricycleParams{});
  // Heading 90 deg at (3, 2): body x points along world +Q. An obstacle at
  // world (3, 4) is straight ahead; one at (5, 2) is on the right-hand side.
  const Vec2 p(3.0, 2.0);
  EXPECT_TRUE(Near(footprint_clearance_m(f, p, kPi / 2, Obstacle{Vec2(3.0, 4.0), 1.0, 0.5}), 2.0 - kFrontX - 1.0, 0,
                   kGeomTol));
  EXPECT_TRUE(Near(footprint_clearance_m(f, p, kPi / 2, Obstacle{Vec2(5.0, 2.0), 1.0, 0.5}), 2.0 - 0.15 - 1.0, 0,
                   kGeomTol));
  // Heading 45 deg: an obstacle placed 0.5 m beyond the front edge along the
  // body x axis has clearance 0.5 - r.
  const double h = kPi / 4;
  const Vec2 ahead = p + (kFrontX + 0.5) * Vec2(std::cos(h), std::sin(h));
  EXPECT_TRUE(Near(footprint_clearance_m(f, p, h, Obstacle{ahead, 0.2, 0.5}), 0.3, 0, kGeomTol));
  // The same obstacle with the robot heading the other way is behind it.
  EXPECT_TRUE(Near(footprint_clearance_m(f, p, h + kPi, Obstacle{ahead, 0.2, 0.5}),
                   (kFrontX + 0.5) + kRearX - 0.2, 0, kGeomTol));
  // Minimum over several obstacles; none without obstacles.
  const std::vector<Obstacle> two = {Obstacle{Vec2(3.0, 4.0), 1.0, 0.5}, Obstacle{Vec2(5.0, 2.0), 1.0, 0.5}};
  EXPECT_TRUE(Near(*footprint_clearance_m(f, p, kPi / 2, two), 2.0 - kFrontX - 1.0, 0, kGeomTol));
  EXPECT_FALSE(footprint_clearance_m(f, p, 0.0, std::vector<Obstacle>{}).has_value());
}

TEST(ExactSensor, ClosestPointOfACircleByHand) {
  // Obstacle of Fig. 5.4 at (7, 4), radius 2, seen from I(1, 1): the ray from
  // the centre toward I is (-6, -3)/sqrt(45).
  const Obstacle o{Vec2(7.0, 4.0), 2.0, 0.5};
  const SensedPoint p = closest_point_on_circle(o, Vec2(1.0, 1.0));
  const double d = std::sqrt(45.0);
  EXPECT_TRUE(Near(p.point_m.x(), 7.0 - 2.0 * 6.0 / d, 0, kGeomTol));
  EXPECT_TRUE(Near(p.point_m.y(), 4.0 - 2.0 * 3.0 / d, 0, kGeomTol));
  EXPECT_TRUE(Near(p.range_m, d - 2.0, 0, kGeomTol));
  // Inside the circle: no outside point, B = M, range 0.
  const SensedPoint inside = closest_point_on_circle(o, Vec2(7.5, 4.0));
  EXPECT_EQ(inside.point_m, Vec2(7.5, 4.0));
  EXPECT_EQ(inside.range_m, 0.0);
}

TEST(ExactSensor, ReportsEachObstacleWithinRangeInIndexOrder) {
  const std::vector<Obstacle> obstacles = {Obstacle{Vec2(5.0, 0.0), 1.0, 0.5},   // range 4
                                           Obstacle{Vec2(0.0, 3.0), 0.5, 0.5},   // range 2.5
                                           Obstacle{Vec2(-9.0, 0.0), 1.0, 0.5}};  // range 8
  ExactSensor sensor(obstacles, 6.0);
  PlanarState s;
  const std::vector<SensedPoint> points = sensor.sense(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].obstacle_index, 0);
  EXPECT_TRUE(Near(points[0].range_m, 4.0, 0, kGeomTol));
  EXPECT_TRUE(Near(points[0].point_m.x(), 4.0, 0, kGeomTol));
  EXPECT_EQ(points[1].obstacle_index, 1);
  EXPECT_TRUE(Near(points[1].range_m, 2.5, 0, kGeomTol));
  EXPECT_TRUE(Near(points[1].point_m.y(), 2.5, 0, kGeomTol));
  // Range cut-off: at exactly 4 m the first one is still seen.
  ExactSensor short_sensor(obstacles, 4.0);
  EXPECT_EQ(short_sensor.sense(s).size(), 2u);
  ExactSensor shorter_sensor(obstacles, 3.0);
  EXPECT_EQ(shorter_sensor.sense(s).size(), 1u);
}

TEST(TrappedDetector, FlagsTooLittleProgressOverTheWindow) {
  // Window 1 s at dt 0.1 s: 10 samples back.
  TrappedDetector standing({1.0, 0.05}, 0.1);
  for (int k = 0; k < 10; ++k) EXPECT_FALSE(standing.push(5.0)) << k;  // t < window: never
  EXPECT_TRUE(standing.push(5.0));                                       // t = 1 s, no progress

  TrappedDetector moving({1.0, 0.05}, 0.1);
  for (int k = 0; k <= 30; ++k) EXPECT_FALSE(moving.push(5.0 - 0.01 * k)) << k;  // 0.1 m per s > 0.05

  TrappedDetector slow({1.0, 0.05}, 0.1);
  bool trapped = false;
  for (int k = 0; k <= 10; ++k) trapped = slow.push(5.0 - 0.004 * k);  // 0.04 m per s <= 0.05
  EXPECT_TRUE(trapped);
}

TEST(TrappedDetector, NeverBeforeTheWindowHasPassedWhateverThePeriod) {
  // The rule needs t >= window_s (20 s). A period of 40 s (or 41 s, whose
  // window rounds to zero periods) must not flag the first sample, t = 0;
  // at 15 s (window 1.33 periods) the first possible trap is t = 30 s, not 15 s.
  for (const double dt : {15.0, 25.0, 40.0, 41.0, 1000.0}) {
    TrappedDetector d({20.0, 0.05}, dt);
    double t = 0.0;
    double first_trap_s = -1.0;
    for (int k = 0; k < 10 && first_trap_s < 0.0; ++k, t += dt)
      if (d.push(5.0)) first_trap_s = t;
    EXPECT_GE(first_trap_s, 20.0) << "dt = " << dt;
  }
  // At the usual 0.01 s the window stays 2000 periods: trapped exactly at t = 20 s.
  TrappedDetector usual({20.0, 0.05}, 0.01);
  for (int k = 0; k < 2000; ++k) EXPECT_FALSE(usual.push(5.0)) << k;
  EXPECT_TRUE(usual.push(5.0));
}

// A plant whose CM follows a prescribed path p(t) with heading h(t), whatever
// it is told, so that the runner's classification can be checked against
// times worked by hand. It integrates nothing: state(t_k) = path(k dt).
class PrescribedPlant : public Plant {
 public:
  using Path = std::function<PlanarState(double t_s)>;
  PrescribedPlant(Path path, double dt) : path_(std::move(path)), dt_(dt) {}
  std::string name() const override { return "prescribed"; }
  PlanarState state() const override { return path_(static_cast<double>(steps_) * dt_); }
  void reset() override { steps_ = 0; }
  std::optional<int> fault_at_step_;

 private:
  StepReport do_advance(const Actuation& actuation, double dt_s, const std::optional<ResolvedCommand>&) override {
    EXPECT_EQ(dt_s, dt_);
    if (fault_at_step_ && steps_ == *fault_at_step_) throw NumericalFault("prescribed fault");
    ++steps_;
    StepReport r;
    r.applied_drive_torque_Nm = 0.5 * actuation.drive_torque_Nm;  // shows applied != commanded
    // A typed output that counts the periods: recorded on the row it applies to.
    r.energy = EnergyAudit{};
    r.energy->drive_work_J = static_cast<double>(steps_);
    return r;
  }

  Path path_;
  double dt_;
  int steps_ = 0;
};

PlanarState along_x(double x0_m, double speed_mps, double t) {
  PlanarState s;
  s.position_m = Vec2(x0_m + speed_mps * t, 0.0);
  s.velocity_mps = Vec2(speed_mps, 0.0);
  return s;
}

Scene straight_scene(double duration_s) {
  Scene s;
  s.name = "straight";
  s.duration_s = duration_s;
  s.control_period_s = 0.01;
  s.start_position_m = Vec2(0.0, 0.0);
  s.goal_position_m = Vec2(5.0, 0.0);
  s.goal_tolerance_m = 0.105;
  return s;
}

// Held from t = 0; the second row only makes the schedule outlast the runs
// (an open-loop run ends at the schedule's last row).
CommandSchedule constant_command(double torque_Nm) {
  return CommandSchedule({CommandRow{0.0, Actuation{torque_Nm, 0.1}}, CommandRow{1000.0, Actuation{torque_Nm, 0.1}}});
}

TEST(Runner, ReachTimeAndMetricsOfAStraightRunByHand) {
  // 1 m/s from x = 0 toward (5, 0), tolerance 0.105 m: |x - 5| <= 0.105 first
  // at x = 4.9 (t = 4.90 s; at 4.89 s the distance is 0.11 m).
  const Scene scene = straight_scene(20.0);
  PrescribedPlant plant([](double t) { return along_x(0.0, 1.0, t); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  const RunResult r = run_open_loop(scene, plant, sensor, constant_command(2.0));
  EXPECT_EQ(r.summary.outcome, Outcome::Reached);
  EXPECT_FALSE(r.summary.reason.has_value());
  ASSERT_TRUE(r.summary.reach_time_s.has_value());
  EXPECT_TRUE(Near(*r.summary.reach_time_s, 4.9, 0, 1e-12));
  EXPECT_EQ(r.summary.steps, 490);
  ASSERT_EQ(r.rows.size(), 491u);  // t = 0 .. 4.90
  EXPECT_EQ(r.rows.front().t_s, 0.0);
  EXPECT_TRUE(Near(r.summary.path_length_m, 4.9, 0, 1e-9));  // 490 segments of 0.01 m
  EXPECT_TRUE(Near(r.summary.final_position_error_m, 0.1, 0, 1e-9));
  EXPECT_FALSE(r.summary.min_clearance_m.has_value());
  // Applied torque (half the commanded one in this plant) is what is recorded
  // and measured; the last row, not applied, carries the commanded torque.
  EXPECT_EQ(r.rows[10].drive_torque_Nm, 1.0);
  EXPECT_EQ(r.rows[10].command.drive_torque_Nm, 2.0);
  EXPECT_EQ(r.rows.back().drive_torque_Nm, 2.0);
  EXPECT_EQ(r.summary.max_abs_drive_torque_Nm, 1.0);
  // Open loop: no Block B forces and no resolved acceleration to record.
  EXPECT_FALSE(r.rows[10].forces.has_value());
  EXPECT_FALSE(r.rows[10].accel_cmd_world_mps2.has_value());
  ASSERT_TRUE(r.rows[10].energy.has_value());
  EXPECT_EQ(r.rows[10].energy->drive_work_J, 11.0);
  EXPECT_FALSE(r.rows.back().energy.has_value());  // the last row: nothing applied
}

TEST(Runner, CollisionTimeByHand) {
  // Obstacle (3, 0), radius 0.5, straight ahead: clearance 3 - x - kFrontX - 0.5
  // reaches 0 at x = 2.29667, so the first touching sample is t = 2.30 s.
  Scene scene = straight_scene(20.0);
  scene.obstacles.push_back(Obstacle{Vec2(3.0, 0.0), 0.5, 0.5});
  PrescribedPlant plant([](double t) { return along_x(0.0, 1.0, t); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  const RunResult r = run_open_loop(scene, plant, sensor, constant_command(1.0));
  EXPECT_EQ(r.summary.outcome, Outcome::Collided);
  ASSERT_TRUE(r.summary.reason.has_value());
  EXPECT_NE(r.summary.reason->find("obstacles[0]"), std::string::npos);
  EXPECT_TRUE(Near(r.rows.back().t_s, 2.30, 0, 1e-12));
  EXPECT_FALSE(r.summary.reach_time_s.has_value());
  // min clearance: the last row, 3 - 2.3 - kFrontX - 0.5.
  ASSERT_TRUE(r.summary.min_clearance_m.has_value());
  EXPECT_TRUE(Near(*r.summary.min_clearance_m, 3.0 - 2.3 - kFrontX - 0.5, 0, 1e-9));
  // The sensed point is the obstacle's near side, 3 - 0.5 = 2.5 on the x axis.
  ASSERT_TRUE(r.rows[0].sensed.has_value());
  EXPECT_TRUE(Near(r.rows[0].sensed->point_m.x(), 2.5, 0, kGeomTol));
  EXPECT_TRUE(Near(r.rows[0].sensed->range_m, 2.5, 0, kGeomTol));
}

TEST(Runner, StandingStillIsTrappedAfterTheWindow) {
  const Scene scene = straight_scene(100.0);
  PrescribedPlant plant([](double) { return along_x(0.0, 0.0, 0.0); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  const RunResult r = run_open_loop(scene, plant, sensor, constant_command(0.0));
  EXPECT_EQ(r.summary.outcome, Outcome::Trapped);
  EXPECT_TRUE(Near(r.summary.simulated_time_s, RunOptions{}.trapped.window_s, 0, 1e-9));
}

TEST(Runner, SlowProgressIsTrappedFastEnoughProgressIsNot) {
  // 0.002 m/s toward the goal: 0.04 m per 20 s <= 0.05 m, trapped at t = 20 s.
  const Scene scene = straight_scene(60.0);
  {
    PrescribedPlant plant([](double t) { return along_x(0.0, 0.002, t); }, scene.control_period_s);
    ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
    const RunResult r = run_open_loop(scene, plant, sensor, constant_command(0.0));
    EXPECT_EQ(r.summary.outcome, Outcome::Trapped);
    EXPECT_TRUE(Near(r.summary.simulated_time_s, 20.0, 0, 1e-9));
  }
  // 0.003 m/s: 0.06 m per 20 s, never trapped; the run times out at 60 s.
  {
    PrescribedPlant plant([](double t) { return along_x(0.0, 0.003, t); }, scene.control_period_s);
    ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
    const RunResult r = run_open_loop(scene, plant, sensor, CommandSchedule({CommandRow{0.0, {}}, CommandRow{100.0, {}}}));
    EXPECT_EQ(r.summary.outcome, Outcome::Timeout);
    EXPECT_EQ(r.summary.steps, 6000);
    EXPECT_EQ(r.rows.size(), 6001u);
    EXPECT_TRUE(Near(r.rows.back().t_s, 60.0, 0, 1e-9));
  }
}

TEST(Runner, OpenLoopEndsWithItsSchedule) {
  const Scene scene = straight_scene(60.0);
  PrescribedPlant plant([](double t) { return along_x(0.0, 0.01, t); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  const RunResult r = run_open_loop(scene, plant, sensor, CommandSchedule({CommandRow{0.0, {}}, CommandRow{3.0, {}}}));
  EXPECT_EQ(r.summary.outcome, Outcome::Timeout);
  EXPECT_NE(r.summary.reason->find("command schedule ends"), std::string::npos) << *r.summary.reason;
  EXPECT_EQ(r.summary.steps, 300);
}

TEST(Runner, NumericalFaultAndNonFiniteStatesEndAsDivergedWithoutNaNRows) {
  const Scene scene = straight_scene(20.0);
  {
    PrescribedPlant plant([](double t) { return along_x(0.0, 0.1, t); }, scene.control_period_s);
    plant.fault_at_step_ = 10;
    ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
    const RunResult r = run_open_loop(scene, plant, sensor, constant_command(1.0));
    EXPECT_EQ(r.summary.outcome, Outcome::Diverged);
    ASSERT_TRUE(r.summary.reason.has_value());
    EXPECT_NE(r.summary.reason->find("prescribed fault"), std::string::npos);
    EXPECT_EQ(r.summary.steps, 10);
    EXPECT_EQ(r.rows.size(), 11u);  // rows at t = 0 .. 0.10, all with finite states
  }
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    PrescribedPlant plant([nan](double t) { return along_x(t < 0.045 ? 0.0 : nan, 0.1, t); }, scene.control_period_s);
    ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
    const RunResult r = run_open_loop(scene, plant, sensor, constant_command(1.0));
    EXPECT_EQ(r.summary.outcome, Outcome::Diverged);
    EXPECT_NE(r.summary.reason->find("non-finite"), std::string::npos);
    EXPECT_EQ(r.rows.size(), 5u);  // t = 0 .. 0.04; the NaN state at 0.05 is not recorded
    EXPECT_NO_THROW(trajectory_csv(r.rows));
  }
  {
    // An exploding state (speed beyond RunOptions::max_speed_mps).
    PrescribedPlant plant([](double t) { return along_x(0.0, t < 0.015 ? 0.1 : 1e4, t); }, scene.control_period_s);
    ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
    const RunResult r = run_open_loop(scene, plant, sensor, constant_command(1.0));
    EXPECT_EQ(r.summary.outcome, Outcome::Diverged);
    EXPECT_NE(r.summary.reason->find("exploding"), std::string::npos);
    EXPECT_EQ(r.rows.size(), 2u);
  }
}

TEST(Runner, ClosedLoopOnTheThesisPlantRecordsFromTheInitialState) {
  const Scene scene = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_4a.toml");
  auto plant = make_plant("thesis", scene);
  auto sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);
  const RunResult r = run_closed_loop(scene, *plant, *sensor, controller);
  ASSERT_GE(r.rows.size(), 2u);
  EXPECT_EQ(r.rows.front().t_s, 0.0);
  EXPECT_EQ(r.rows.front().state.position_m, scene.start_position_m);
  EXPECT_EQ(r.summary.plant, "thesis");
  EXPECT_EQ(static_cast<std::size_t>(r.summary.steps) + 1, r.rows.size());
  for (std::size_t i = 1; i < r.rows.size(); ++i)
    ASSERT_TRUE(Near(r.rows[i].t_s - r.rows[i - 1].t_s, scene.control_period_s, 1e-9)) << i;
  // Closed loop rows carry Block B's forces and the resolved acceleration.
  EXPECT_TRUE(r.rows.front().forces.has_value());
  EXPECT_TRUE(r.rows.front().accel_cmd_world_mps2.has_value());
  // The robot moved: the run is not trivially short or still.
  EXPECT_GT(r.summary.path_length_m, 1.0);
  if (r.summary.outcome == Outcome::Reached) {
    EXPECT_LE(r.summary.final_position_error_m, scene.goal_tolerance_m);
    EXPECT_EQ(*r.summary.reach_time_s, r.rows.back().t_s);
  }
}

TEST(Runner, UnknownPlantNameListsTheValidOnes) {
  Scene scene;
  scene.name = "x";
  try {
    make_plant("thesys", scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thesis"), std::string::npos) << e.what();
  }
}

TEST(Expectations, CheckedAgainstASummary) {
  RunSummary s;
  s.outcome = Outcome::Reached;
  s.reach_time_s = 65.0;
  s.min_clearance_m = 0.4;
  EXPECT_FALSE(check_expectations(Expectations{}, s).has_value());
  Expectations e;
  e.outcome = "reached";
  e.reach_time_s = Range{60.0, 70.0};
  e.min_clearance_m = Range{0.3, 0.5};
  EXPECT_TRUE(check_expectations(e, s)->held);
  e.reach_time_s = Range{66.0, 70.0};
  e.outcome = "trapped";
  const ExpectationCheck bad = *check_expectations(e, s);
  EXPECT_FALSE(bad.held);
  EXPECT_EQ(bad.failures.size(), 2u);
}

// --- Command files ---

CommandSchedule parse(const std::string& text) {
  std::istringstream in(text);
  return parse_command_csv(in, "cmd.csv");
}
std::string parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CommandFile, ZeroOrderHoldWithExtraColumnsIgnored) {
  const CommandSchedule s = parse(
      "x_m,t_s,steer_cmd_rad,drive_torque_Nm,notes\n"
      "9,0,0.1,1.0,\n"
      "9,0.5,0.2,2.0,a\n"
      "\n"
      "9,1.0,-0.3,3.0,b\n");
  ASSERT_EQ(s.rows().size(), 3u);
  EXPECT_EQ(s.at(0.0).drive_torque_Nm, 1.0);
  EXPECT_EQ(s.at(0.49).drive_torque_Nm, 1.0);
  EXPECT_EQ(s.at(0.5).drive_torque_Nm, 2.0);
  EXPECT_EQ(s.at(0.5).steer_cmd_rad, 0.2);
  EXPECT_EQ(s.at(0.99).steer_cmd_rad, 0.2);
  EXPECT_EQ(s.at(1.0).steer_cmd_rad, -0.3);
  EXPECT_EQ(s.at(50.0).drive_torque_Nm, 3.0);  // held after the last row
  EXPECT_EQ(s.at(-1.0).drive_torque_Nm, 1.0);  // first row before its time
  // 50 * 0.01 is 0.5 up to round-off; it still selects the 0.5 row.
  EXPECT_EQ(s.at(50 * 0.01).drive_torque_Nm, 2.0);
  EXPECT_EQ(s.end_time_s(), 1.0);
}

TEST(CommandFile, ErrorsNameTheFileAndRow) {
  auto has = [](const std::string& m, const std::vector<std::string>& parts) {
    ASSERT_FALSE(m.empty());
    for (const auto& p : parts) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
  };
  has(parse_error(""), {"cmd.csv", "empty"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n"), {"cmd.csv", "no command rows"});
  has(parse_error("t_s,drive_torque_Nm\n0,1\n"), {"cmd.csv:1:", "missing column 'steer_cmd_rad'"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\n0.2,1,0\n0.1,1,0\n"),
      {"cmd.csv:4:", "row 3", "t_s", "does not increase"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\n0,1,0\n"), {"cmd.csv:3:", "row 2", "does not increase"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\nnan,1,0\n"), {"cmd.csv:3:", "row 2", "finite"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\n0.1,inf,0\n"),
      {"cmd.csv:3:", "drive_torque_Nm", "finite"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\n0.1,abc,0\n"),
      {"cmd.csv:3:", "row 2", "drive_torque_Nm", "expected a number", "abc"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1,0\n0.1,,0\n"), {"cmd.csv:3:", "expected a number"});
  has(parse_error("t_s,drive_torque_Nm,steer_cmd_rad\n0,1\n"), {"cmd.csv:2:", "steer_cmd_rad", "missing"});
}

TEST(CommandFile, AcceptsAByteOrderMarkAsSceneFilesDo) {
  // Spreadsheets save CSV with a UTF-8 BOM; the header's first name must still be t_s.
  const CommandSchedule s = parse("\xEF\xBB\xBFt_s,drive_torque_Nm,steer_cmd_rad\n0,1.5,0\n1,0,0.25\n");
  ASSERT_EQ(s.rows().size(), 2u);
  EXPECT_EQ(s.at(0.0).drive_torque_Nm, 1.5);
  EXPECT_EQ(s.at(1.0).steer_cmd_rad, 0.25);
}

TEST(CommandFile, ATrajectoryIsACommandFileWithTheSameActuation) {
  const Scene scene = straight_scene(20.0);
  PrescribedPlant plant([](double t) { return along_x(0.0, 1.0, t); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  // Awkward decimals so that the writer's round-trip formatting matters.
  const CommandSchedule in({CommandRow{0.0, Actuation{0.1234567890123, 0.3}}, CommandRow{1.0, Actuation{-2.0 / 3.0, 1.0 / 7.0}}});
  const RunResult r = run_open_loop(scene, plant, sensor, in);
  const CommandSchedule out = parse(trajectory_csv(r.rows));
  ASSERT_EQ(out.rows().size(), r.rows.size());
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    ASSERT_EQ(out.rows()[i].t_s, r.rows[i].t_s);
    ASSERT_EQ(out.rows()[i].actuation.drive_torque_Nm, r.rows[i].drive_torque_Nm);
    ASSERT_EQ(out.rows()[i].actuation.steer_cmd_rad, r.rows[i].command.steer_cmd_rad);
  }
  EXPECT_EQ(out.at(1.5).steer_cmd_rad, 1.0 / 7.0);
}

// --- Writers ---

TEST(TrajectoryCsv, HeaderIsTheSharedFormatThenTheSortedPlantOutputs) {
  const std::string expected_fixed =
      "t_s,x_m,y_m,heading_rad,steer_rad,steer_cmd_rad,v_x_mps,v_y_mps,yaw_rate_radps,"
      "omega1_radps,omega2_radps,omega3_radps,drive_torque_Nm,clearance_m,Fx1_N,Fy1_N,Fx2_N,Fy2_N,Fx3_N,Fy3_N,"
      "Gx1_N,Gy1_N,Gx2_N,Gy2_N,Gx3_N,Gy3_N,accel_cmd_x_mps2,accel_cmd_y_mps2,sensed_x_m,sensed_y_m,sensed_range_m,"
      "accel_feasible_x_mps2,accel_feasible_y_mps2,rolling_speed_mps,drive_torque_cmd_Nm,steer_torque_cmd_Nm,"
      "steer_torque_Nm";
  // Row a has the energy audit (steer_work_J NaN: left out; its tau_s is the
  // fixed steer_torque_Nm column, from the actuators' record), row b not.
  RunRecord a, b;
  a.energy = EnergyAudit{3.0, 4.0, 1.0, std::nan("")};
  const std::string csv = trajectory_csv({a, b});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header, expected_fixed + ",drive_work_J,kinetic_energy_J");
  // Row b has none of them: empty cells, and no NaN anywhere.
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  const std::size_t b_start = csv.find('\n', csv.find('\n') + 1) + 1;
  const std::string row_a = csv.substr(csv.find('\n') + 1, b_start - csv.find('\n') - 2);
  EXPECT_EQ(row_a.substr(row_a.size() - 4), ",1,3");
  const std::string row_b = csv.substr(b_start, csv.size() - b_start - 1);
  EXPECT_EQ(row_b.substr(row_b.size() - 3), ",,,");
}

// The comparison metrics by hand: rows pair while their times agree, the
// heading difference goes the short way round, and a difference is the run
// minus its reference.
TEST(CompareMetrics, PathDeviationByHand) {
  PathSamples run{{0.0, 0.1, 0.2, 0.3}, {0.0, 3.0, 1.0, 9.0}, {0.0, 4.0, 0.0, 9.0}, {3.1, 0.0, 0.0, 0.0},
                  {1.0, 2.0, 2.0, 0.0}};
  PathSamples reference{{0.0, 0.1, 0.2, 0.35}, {0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.0}, {-3.1, 0.0, 0.0, 0.0},
                        {1.0, 0.0, 2.0, 0.0}};
  const PathDeviation d = path_deviation(run, reference);
  EXPECT_EQ(d.aligned_rows, 3u);  // t = 0.3 vs 0.35: not the same period
  EXPECT_DOUBLE_EQ(*d.position_max_m, 5.0);
  EXPECT_DOUBLE_EQ(*d.position_final_m, 1.0);
  EXPECT_DOUBLE_EQ(d.position_rms_m, std::sqrt((0.0 + 25.0 + 1.0) / 3.0));
  // 3.1 - (-3.1) = 6.2 rad is 6.2 - 2 pi the short way (the wrap is exact; the
  // tolerance is the round-off of the RMS square root, a few ulp of 0.05 rad).
  EXPECT_NEAR(*d.heading_rms_rad, std::abs(6.2 - 2.0 * std::numbers::pi) / std::sqrt(3.0), 1e-15);
  EXPECT_DOUBLE_EQ(*d.drive_torque_rms_difference_Nm, 2.0 / std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(*reach_time_difference_s(12.0, 10.0), 2.0);  // reached 2 s after the reference
  EXPECT_FALSE(reach_time_difference_s(12.0, std::nullopt));
  // Positions only (a recorded trajectory read for its CM): no heading or torque metrics.
  run.heading_rad.clear();
  run.drive_torque_Nm.clear();
  EXPECT_FALSE(path_deviation(run, reference).heading_rms_rad);
  EXPECT_FALSE(path_deviation(run, reference).drive_torque_rms_difference_Nm);
}

// The one way trike writes a file: the target is replaced only by commit(),
// and an AtomicFile dropped without it leaves neither a temporary nor a
// change to the target.
TEST(AtomicFile, ReplacesTheTargetOnlyOnCommitAndLeavesNoTemporary) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "trike_runner_test_atomic";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "out.txt";
  write_file_atomically(target.string(), "first");
  {
    AtomicFile file(target);
    EXPECT_EQ(file.temporary().parent_path(), target.parent_path());  // a rename within one directory
    std::ofstream(file.temporary()) << "second";
  }  // dropped: an error on the way
  EXPECT_EQ(test::read_text(target), "first");
  {
    AtomicFile file(target);
    std::ofstream(file.temporary()) << "third";
    file.commit();
  }
  EXPECT_EQ(test::read_text(target), "third");
  copy_file_atomically(target, dir / "copy.txt");
  EXPECT_EQ(test::read_text(dir / "copy.txt"), "third");
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"copy.txt", "out.txt"}));
  // A temporary that cannot be renamed (the target is a non-empty directory):
  // the error names both paths and the temporary is gone.
  fs::create_directories(dir / "busy" / "inside");
  try {
    write_file_atomically((dir / "busy").string(), "x");
    ADD_FAILURE() << "renaming over a non-empty directory succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot rename"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(temporary_path(dir / "busy")));
  fs::remove_all(dir);
}

TEST(RunDir, WritesTheThreeFilesAtomicallyWithTheSummaryKeys) {
  Scene scene = straight_scene(20.0);
  scene.obstacles.push_back(Obstacle{Vec2(3.0, 2.0), 0.5, 0.5});
  scene.expect.outcome = "reached";
  PrescribedPlant plant([](double t) { return along_x(0.0, 1.0, t); }, scene.control_period_s);
  ExactSensor sensor(scene.obstacles, scene.sensor.range_m);
  const RunResult r = run_open_loop(scene, plant, sensor, constant_command(1.0));
  const auto dir = std::filesystem::temp_directory_path() / "trike_runner_test_rundir";
  std::filesystem::remove_all(dir);
  write_run_dir(dir.string(), scene, r, nlohmann::json{{"plant", "prescribed"}});
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"scene.toml", "summary.json", "trajectory.csv"}));  // no temporaries
  std::ifstream in(dir / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"plant", "scene", "outcome", "reason", "reach_time_s", "min_clearance_m", "path_length_m",
                          "final_position_error_m", "max_abs_drive_torque_Nm", "steps", "duration_s",
                          "control_period_s", "settings", "expect"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"name", "source", "start_position_m", "start_heading_deg", "goal_position_m",
                          "goal_tolerance_m", "influence_radius_m", "obstacles"})
    EXPECT_TRUE(j["scene"].contains(key)) << key;
  EXPECT_EQ(j["outcome"], "reached");
  EXPECT_TRUE(j["reason"].is_null());
  EXPECT_EQ(j["expect"]["held"], true);
  EXPECT_EQ(j["steps"], r.summary.steps);
  EXPECT_EQ(j["scene"]["obstacles"][0]["radius_m"], 0.5);
  // The written scene reproduces the scene.
  const Scene again = load_scene((dir / "scene.toml").string());
  EXPECT_EQ(again.goal_tolerance_m, scene.goal_tolerance_m);
  EXPECT_EQ(again.obstacles.size(), 1u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace trike

#include "runner/exact_sensor.hpp"
#include "runner/outcome.hpp"

namespace trike {
namespace {

// Hand-worked cases of the exact sensor and the clearance on shapes other
// than circles: a 2 m x 2 m box centred at (3, 0) and a wall along y = 2.
TEST(ExactSensorShapes, NearestPointOfABoxAndAWallByHand) {
  Obstacle box;
  box.shape = ObstacleKind::Box;
  box.center_m = Vec2(3.0, 0.0);
  box.length_m = 2.0;
  box.width_m = 2.0;
  Obstacle wall;
  wall.shape = ObstacleKind::Wall;
  wall.from_m = Vec2(-5.0, 2.0);
  wall.to_m = Vec2(5.0, 2.0);
  wall.thickness_m = 0.2;
  ExactSensor sensor({box, wall}, 6.0);
  PlanarState at_origin;
  const auto points = sensor.sense(at_origin);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].obstacle_index, 0);
  EXPECT_NEAR(points[0].point_m.x(), 2.0, 1e-12);  // the box's near face x = 3 - 1
  EXPECT_NEAR(points[0].point_m.y(), 0.0, 1e-12);
  EXPECT_NEAR(points[0].range_m, 2.0, 1e-12);
  EXPECT_NEAR(points[1].point_m.y(), 1.9, 1e-12);  // the wall's face y = 2 - 0.1
  EXPECT_NEAR(points[1].range_m, 1.9, 1e-12);
  // Inside the box: B = M, range 0, as for a circle.
  PlanarState inside;
  inside.position_m = Vec2(3.2, 0.1);
  const auto in = sensor.sense(inside);
  ASSERT_FALSE(in.empty());
  EXPECT_EQ(in[0].range_m, 0.0);
  EXPECT_EQ(in[0].point_m, inside.position_m);
  // Clearance: the footprint at the origin, heading 0, reaches x = front_x;
  // the box's face is at x = 2, so the gap is 2 - front_x.
  const TricycleParams robot;
  const BodyFootprint f = body_footprint(robot);
  EXPECT_NEAR(footprint_clearance_m(f, Vec2(0.0, 0.0), 0.0, box), 2.0 - f.front_x_m, 1e-12);
  EXPECT_NEAR(footprint_clearance_m(f, Vec2(0.0, 0.0), 0.0, wall), 1.9 - f.half_width_m, 1e-12);
}

}  // namespace
}  // namespace trike
