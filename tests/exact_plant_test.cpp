// The exact analytic plant over whole runs: energy balance, rolling
// constraints, closed forms worked by hand, convergence of the ideal steering
// as the control period shrinks, and numerical faults.

#include "model/exact_plant.hpp"
#include "controller_drive.hpp"

#include "controller/thesis_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "model/numerical_fault.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;
constexpr double kPi = 3.14159265358979323846;

std::string sci(double v) {
  std::ostringstream o;
  o << std::scientific << std::setprecision(3) << v;
  return o.str();
}

ControlOutput command(double drive_torque_Nm, double steer_cmd_rad) {
  ControlOutput c;
  c.actuation.drive_torque_Nm = drive_torque_Nm;
  c.actuation.steer_cmd_rad = steer_cmd_rad;
  return c;
}

SteeringServoParams servo(SteeringMode mode) {
  SteeringServoParams s;
  s.mode = mode;
  return s;
}

// Open-loop schedule: a drive torque that pushes forward, brakes and reverses
// the speed's growth, and a steering command that swings both ways.
double drive_torque_at(double t) { return 0.3 * std::sin(0.21 * t) + 0.15 * std::cos(0.67 * t) + 0.04; }
double steer_cmd_at(double t) { return 0.6 * std::sin(0.35 * t) + 0.25 * std::sin(1.3 * t + 0.4); }

struct RunStats {
  double max_kinetic_J = 0.0;
  double max_energy_error_J = 0.0;       // |T(t) - T(0) - W(t)|
  double max_rear_lateral_mps = 0.0;     // rear axle centre, body y
  double max_wheel_slip_mps = 0.0;       // longitudinal and front lateral slips
  double path_length_m = 0.0;
  double min_yaw_rate = 0.0, max_yaw_rate = 0.0;
  double min_steer = 0.0, max_steer = 0.0;
};

// Slips recomputed from the reported state (world velocity, yaw rate, wheel
// rates, steer), i.e. from the body velocities the plant reconstructs.
void accumulate_slips(const TricycleParams& p, const PlanarState& s, RunStats& st) {
  const Vec2 v = s.body_velocity_mps();
  const double w = s.yaw_rate_radps, c = p.rear_axle_to_cm_m, half_l = p.half_track_m();
  st.max_rear_lateral_mps = std::max(st.max_rear_lateral_mps, std::abs(v.y() - c * w));
  const Vec2 v_A(v.x(), v.y() + (p.wheelbase_m - c) * w);
  const double co = std::cos(s.steer_rad), si = std::sin(s.steer_rad);
  const double slips[4] = {v.x() - half_l * w - p.rear_wheel_radius_m * s.wheel_rate_radps[1],
                           v.x() + half_l * w - p.rear_wheel_radius_m * s.wheel_rate_radps[2],
                           v_A.x() * co + v_A.y() * si - p.front_wheel_radius_m * s.wheel_rate_radps[0],
                           -v_A.x() * si + v_A.y() * co};
  for (double slip : slips) st.max_wheel_slip_mps = std::max(st.max_wheel_slip_mps, std::abs(slip));
}

RunStats run_open_loop(SteeringMode mode, const ReferenceDynamicsOptions& dyn, double duration_s) {
  const TricycleParams p;
  ExactPlant plant(p, servo(mode), ExactPlantOptions{}, Vec2(1.0, -2.0), 0.3, dyn);
  const double dt = 0.01;
  const double T0 = plant.kinetic_energy_J();
  RunStats st;
  Vec2 last = plant.state().position_m;
  const int steps = static_cast<int>(std::lround(duration_s / dt));
  for (int k = 0; k < steps; ++k) {
    const double t = k * dt;
    advance_with(plant, command(drive_torque_at(t), steer_cmd_at(t)), dt);
    const PlanarState s = plant.state();
    const double T = plant.kinetic_energy_J();
    st.max_kinetic_J = std::max(st.max_kinetic_J, T);
    st.max_energy_error_J =
        std::max(st.max_energy_error_J, std::abs(T - T0 - plant.drive_work_J() - plant.steer_work_J()));
    accumulate_slips(p, s, st);
    st.path_length_m += (s.position_m - last).norm();
    last = s.position_m;
    st.min_yaw_rate = std::min(st.min_yaw_rate, s.yaw_rate_radps);
    st.max_yaw_rate = std::max(st.max_yaw_rate, s.yaw_rate_radps);
    st.min_steer = std::min(st.min_steer, s.steer_rad);
    st.max_steer = std::max(st.max_steer, s.steer_rad);
  }
  return st;
}

void expect_nontrivial(const RunStats& st) {
  ::testing::Test::RecordProperty("path_length_m", sci(st.path_length_m));
  ::testing::Test::RecordProperty("max_kinetic_J", sci(st.max_kinetic_J));
  ::testing::Test::RecordProperty("max_energy_error_J", sci(st.max_energy_error_J));
  ::testing::Test::RecordProperty("max_rear_lateral_mps", sci(st.max_rear_lateral_mps));
  ::testing::Test::RecordProperty("max_wheel_slip_mps", sci(st.max_wheel_slip_mps));
  EXPECT_GT(st.path_length_m, 10.0);  // moves metres
  EXPECT_GT(st.max_kinetic_J, 5.0);   // ~1 m/s on ~25 kg of rolling mass
  EXPECT_LT(st.min_yaw_rate, -0.2);   // turns right ...
  EXPECT_GT(st.max_yaw_rate, 0.2);    // ... and left
}

// Work of tau_1 omega_1 + tau_s delta-dot equals the kinetic-energy change.
// The work is integrated by the same RK4 (h = 1 ms) as the state, so the
// balance holds to the RK4 global error O(h^4), dominated by the servo's fast
// pole (~150 1/s, h lambda = 0.15) in the realistic case. Measured over 100 s:
// 1.9e-8 J of a 174 J peak (1e-10 relative) realistic, 3.5e-12 J ideal; the
// issue's 1e-8 relative keeps two orders of margin.
TEST(ExactPlant, EnergyBalanceOver100sWithRealisticServo) {
  for (bool coupled : {true, false}) {
    ReferenceDynamicsOptions dyn;
    dyn.steer_inertia_coupled = coupled;
    const RunStats st = run_open_loop(SteeringMode::Realistic, dyn, 100.0);
    expect_nontrivial(st);
    EXPECT_LT(st.max_energy_error_J, 1e-8 * st.max_kinetic_J) << "coupled " << coupled;
    // Constraints hold by construction on the reconstructed velocities: round-off
    // of a few products of O(1) numbers.
    EXPECT_LT(st.max_rear_lateral_mps, 1e-14);
    EXPECT_LT(st.max_wheel_slip_mps, 1e-14);
  }
}

TEST(ExactPlant, EnergyBalanceWithIdealSteeringAndRearYawInertia) {
  // Ideal steering: the prescribed-steer torque's work plus the impulse work
  // at each rate jump. Rear wheel yaw inertia on, as an engine's wheel bodies.
  const TricycleParams p;
  ReferenceDynamicsOptions dyn;
  dyn.rear_wheel_yaw_inertia_kgm2 = rear_wheel_yaw_inertia_sphere_kgm2(p);
  const RunStats st = run_open_loop(SteeringMode::Ideal, dyn, 100.0);
  expect_nontrivial(st);
  EXPECT_LT(st.max_energy_error_J, 1e-8 * st.max_kinetic_J);
  EXPECT_LT(st.max_rear_lateral_mps, 1e-14);
  EXPECT_LT(st.max_wheel_slip_mps, 1e-14);
}

// Effective rolling mass at fixed steering, by hand: with delta fixed, every
// velocity is proportional to u = r_w1 omega_1 with theta-dot = u sin(d)/b:
//   frame:        |v_O|^2 = u^2 (cos^2 d + (c sin d / b)^2),  yaw I_cm theta-dot^2
//   front wheel:  |v_A| = u, spin (u/r_w1)^2, yaw (steering axis) J_w1 theta-dot^2
//   rear wheels:  v_i = u (cos d -+ (l/2) sin d / b), spins (v_i/r_w2)^2
// so T = 1/2 M_eff u^2 with M_eff the bracket below, and tau_1 omega_1 = dT/dt
// gives u-dot = tau_1 / (r_w1 M_eff).
double effective_rolling_mass_by_hand(const TricycleParams& p, double d) {
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m, l = p.track_width_m;
  const double co = std::cos(d), si = std::sin(d), w = si / b;  // theta-dot per unit u
  const double frame = p.frame_mass_kg * (co * co + c * c * w * w) + p.I_cm() * w * w;
  const double front = p.front_wheel_mass_kg + p.I_w1() / std::pow(p.front_wheel_radius_m, 2) + p.J_w1() * w * w;
  const double v2 = co - 0.5 * l * w, v3 = co + 0.5 * l * w;
  const double rear = (p.rear_wheel_mass_kg + p.I_w2() / std::pow(p.rear_wheel_radius_m, 2)) * (v2 * v2 + v3 * v3);
  return frame + front + rear;
}

TEST(ExactPlant, ConstantSteerConstantTorqueFromRestIsACircleWithUniformAcceleration) {
  const TricycleParams p;
  const double b = p.wheelbase_m, c = p.rear_axle_to_cm_m, r1 = p.front_wheel_radius_m;
  for (double delta : {0.35, -0.8, 1.2}) {
    const double tau1 = 0.4;
    // Ideal steering held at delta from the start: delta-dot = 0 throughout.
    ExactPlant plant(p, servo(SteeringMode::Ideal), ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
    plant.set_dynamic_state(ReferenceState{delta, 0.0, 0.0});
    const double M_eff = effective_rolling_mass_by_hand(p, delta);
    const double R = b / std::tan(delta);  // rear-axle radius, signed (left positive)
    const double dt = 0.01;
    for (int k = 1; k <= 500; ++k) {
      advance_with(plant, command(tau1, delta), dt);
      const double t = k * dt;
      const PlanarState s = plant.state();
      const double u = tau1 * t / (r1 * M_eff);
      EXPECT_TRUE(Near(s.wheel_rate_radps[0] * r1, u, 1e-9)) << "delta " << delta << " t " << t;
      // Arc length of the rear axle centre: integral of u cos(delta) dt.
      const double arc = std::cos(delta) * tau1 * t * t / (2.0 * r1 * M_eff);
      const double theta = arc / R;
      // Rear axle centre on the circle of radius R about (0, R) starting at the
      // origin heading along T (the CM starts at (0,0) so the axle at (-c, 0)).
      const Vec2 axle_expected(-c + R * std::sin(theta), R - R * std::cos(theta));
      const Vec2 axle = s.position_m - body_to_world(s.heading_rad) * Vec2(c, 0.0);
      // RK4 integrates u (linear in t) and theta (quadratic) exactly; the
      // position's O(h^4) error with h = 1 ms over curvatures <= 1/R is below
      // 1e-12 m, so 1e-9 (the issue's) holds with three orders of margin.
      EXPECT_TRUE(Near(s.heading_rad, theta, 1e-9, 1e-12));
      EXPECT_NEAR(axle.x(), axle_expected.x(), 1e-9);
      EXPECT_NEAR(axle.y(), axle_expected.y(), 1e-9);
      EXPECT_NEAR((axle - Vec2(-c, R)).norm(), std::abs(R), 1e-9);
    }
  }
}

// Ideal steering is a ramp between commands; as the control period shrinks
// the trajectory converges (first order: the ramp lags by one period) to the
// motion under the continuous command.
TEST(ExactPlant, IdealSteeringConvergesAsTheControlPeriodShrinks) {
  const TricycleParams p;
  auto final_pose = [&](double dt) {
    ExactPlantOptions o;
    o.substep_s = std::min(0.001, dt);
    ExactPlant plant(p, servo(SteeringMode::Ideal), o, Vec2(0.0, 0.0), 0.0);
    const int steps = static_cast<int>(std::lround(8.0 / dt));
    for (int k = 0; k < steps; ++k) {
      const double t = (k + 1) * dt;  // the command reached at the end of the period
      advance_with(plant, command(0.5, 0.7 * std::sin(0.8 * t)), dt);
    }
    const PlanarState s = plant.state();
    return Eigen::Vector3d(s.position_m.x(), s.position_m.y(), s.heading_rad);
  };
  // Commands sampled at the end of each period: the ramp interpolates the
  // continuous command linearly, error O(dt^2) in delta, so the pose error
  // shrinks by ~4 per halving of dt.
  const Eigen::Vector3d reference = final_pose(0.0005);
  double previous_error = 0.0;
  for (double dt : {0.04, 0.02, 0.01, 0.005}) {
    const double error = (final_pose(dt) - reference).norm();
    RecordProperty("pose_error_dt_" + std::to_string(dt), sci(error));
    if (previous_error > 0.0) {
      const double ratio = previous_error / error;
      EXPECT_GT(ratio, 3.0) << "dt " << dt;  // second order: 4 nominal
      EXPECT_LT(ratio, 5.0) << "dt " << dt;
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4);  // at dt = 5 ms, metres-scale path
}

TEST(ExactPlant, ReportsForcesTorqueAndStateFromTheConstraints) {
  const TricycleParams p;
  ExactPlant plant(p, servo(SteeringMode::Realistic), ExactPlantOptions{}, Vec2(3.0, 4.0), 1.0);
  EXPECT_EQ(plant.name(), "exact");
  StepReport r;
  for (int k = 0; k < 200; ++k) r = advance_with(plant, command(0.5, 0.4), 0.01);
  EXPECT_DOUBLE_EQ(r.applied_drive_torque_Nm, 0.5);
  ASSERT_TRUE(r.forces.has_value());
  // Front wheel spin equation (3.51) closes with the reported force and the
  // end-of-period state: I_w1 omega-dot_1 = tau_1 - G_x1 r_w1.
  const ReferenceDynamicsResult end =
      reference_forward_dynamics(p, ReferenceDynamicsOptions{}, plant.dynamic_state(), 0.5, r.energy->steer_torque_Nm);
  EXPECT_NEAR(r.forces->friction_N[0].x(), end.forces.friction_N[0].x(), 1e-12);
  EXPECT_TRUE(Near(r.energy->kinetic_energy_J, plant.kinetic_energy_J(), 1e-15));
  const PlanarState s = plant.state();
  EXPECT_GT(s.steer_rad, 0.3);  // the servo settled near its 0.4 rad command
  EXPECT_NEAR(s.yaw_rate_radps, s.wheel_rate_radps[0] * p.front_wheel_radius_m * std::sin(s.steer_rad) / p.wheelbase_m,
              1e-14);
}

TEST(ExactPlant, NonFiniteInputIsANumericalFault) {
  const TricycleParams p;
  ExactPlant plant(p, servo(SteeringMode::Realistic), ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
  try {
    advance_with(plant, command(std::nan(""), 0.0), 0.01);
    FAIL() << "expected NumericalFault";
  } catch (const NumericalFault& e) {
    EXPECT_NE(std::string(e.what()).find("non-finite actuation"), std::string::npos) << e.what();
  }
  // A servo so stiff that RK4 at 1 ms is unstable (pole ~ 1e4 1/s) blows up
  // and is reported, not returned as garbage.
  SteeringServoParams stiff = servo(SteeringMode::Realistic);
  stiff.stiffness_Nm_per_rad = 1e5;
  stiff.damping_factor = 0.0;
  ExactPlant unstable(p, stiff, ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
  EXPECT_THROW(
      {
        for (int k = 0; k < 10000; ++k) advance_with(unstable, command(0.1, 0.5), 0.01);
      },
      NumericalFault);
}


// ERRATA L10: a command 2 pi away from the wheel's direction is the same
// direction; the joint turns the short way (by -0.1 rad here), not through
// 2 pi - 0.1 rad in one period.
TEST(ExactPlant, SteersTheShortWayRound) {
  const TricycleParams p;
  for (SteeringMode mode : {SteeringMode::Ideal, SteeringMode::Realistic}) {
    ExactPlant plant(p, servo(mode), ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
    advance_with(plant, command(0.0, 2.0 * std::numbers::pi - 0.1), 0.01);
    const double steer = plant.state().steer_rad;
    EXPECT_LT(steer, 0.0);
    EXPECT_GE(steer, -0.1 - 1e-12);  // ideal reaches -0.1 exactly; the servo moves part of the way
  }
}

// Closed loop: the thesis controller (impedance, Block A steering, Block B
// torque) drives the exact plant through the Plant interface, free motion from
// I(1, 1) to D(10, 10) as in Fig. 5.1 with the gains of the thesis scenes.
// If the plant realised the commanded acceleration exactly, the CM would obey
// R-ddot = (K/m)(D - R) - (B/m) R-dot: critically damped with
// omega = sqrt(K/m), reaching 0.1 m of D when (1 + omega t) e^(-omega t) =
// 0.1 / |D - I|, i.e. at 25.25 s. The robot starts heading along T, 45 deg off
// the goal, and must turn first; Block B's torque then realises the
// acceleration up to R1 of ERRATA.md (steering inertia, ~1e-3 N m).
TEST(ExactPlant, ClosedLoopFreeMotionRealisesTheImpedance) {
  const TricycleParams p;
  ControllerParams cp;
  cp.attraction.stiffness_N_per_m = 1.5;
  cp.attraction.damping_Ns_per_m = 2.0 * std::sqrt(1.5 * p.frame_mass_kg);
  cp.goal_m = Vec2(10.0, 10.0);
  cp.control_period_s = 0.01;
  const double omega = std::sqrt(cp.attraction.stiffness_N_per_m / p.frame_mass_kg);
  const double target = 0.1 / (cp.goal_m - Vec2(1.0, 1.0)).norm();
  double x = 5.0;  // solve (1 + x) e^-x = target by Newton: d/dx = -x e^-x
  for (int i = 0; i < 50; ++i) x -= ((1.0 + x) * std::exp(-x) - target) / (-x * std::exp(-x));
  const double impedance_reach_s = x / omega;
  ASSERT_NEAR(impedance_reach_s, 25.25, 0.01);

  for (SteeringMode mode : {SteeringMode::Ideal, SteeringMode::Realistic}) {
    SteeringServoParams sv = servo(mode);
    sv.stiffness_Nm_per_rad = 0.5;  // the thesis scenes' k_s
    ExactPlant plant(p, sv, ExactPlantOptions{}, Vec2(1.0, 1.0), 0.0);
    ThesisController controller(p, cp);
    double reach_s = -1.0, max_speed = 0.0;
    for (int k = 0; k < 20000 && reach_s < 0.0; ++k) {
      const PlanarState s = plant.state();
      max_speed = std::max(max_speed, s.velocity_mps.norm());
      if ((s.position_m - cp.goal_m).norm() < 0.1) reach_s = k * cp.control_period_s;
      advance_with(plant, controller.update(s, {}), cp.control_period_s);
    }
    RecordProperty(mode == SteeringMode::Ideal ? "reach_ideal_s" : "reach_realistic_s", sci(reach_s));
    ASSERT_GT(reach_s, 0.0) << "never reached the goal";
    EXPECT_LT(max_speed, 1.5);  // the impedance's peak speed is omega |D - I| / e = 1.28 m/s
    if (mode == SteeringMode::Ideal) {
      // Measured 26.06 s: the impedance's 25.25 s plus the initial turn.
      EXPECT_GT(reach_s, impedance_reach_s - 0.5);
      EXPECT_LT(reach_s, impedance_reach_s * 1.1);
    } else {
      // The k_s = 0.5 N m/rad servo lags the steering commands and the path
      // weaves (measured 107 s); the scene's duration is 200 s.
      EXPECT_LT(reach_s, 200.0);
    }
  }
}

// --- The curvature law (controller/control_law.hpp) ---

ControllerParams curvature_params(const TricycleParams& p, const Vec2& goal_m) {
  ControllerParams cp;
  cp.attraction.stiffness_N_per_m = 1.5;  // the thesis scenes' gains (ERRATA.md L9)
  cp.attraction.damping_Ns_per_m = 2.0 * std::sqrt(1.5 * p.frame_mass_kg);
  cp.goal_m = goal_m;
  cp.law.law = ControlLaw::Curvature;
  return cp;
}

PlanarState at_rest(const Vec2& position_m, double heading_rad) {
  PlanarState s;
  s.position_m = position_m;
  s.heading_rad = heading_rad;
  return s;
}

// From rest with the goal abeam the command is purely lateral: a_y = (K/m) 5 m
// = 0.375 m/s^2 against the speed floor 0.1 m/s gives atan(0.4 * 0.375 / 0.01)
// = 1.50 rad, beyond delta_max = 1: full lock towards the goal. A goal
// straight behind (a_y = 0, the saddle) turns left, with a forward creep.
TEST(CurvatureLaw, FromRestWithTheGoalAbeamSteersAtFullLockTowardsIt) {
  const TricycleParams p;
  for (double heading : {0.0, 0.7, -2.0}) {
    const Eigen::Matrix2d R = body_to_world(heading);
    const Vec2 start(1.0, 2.0);
    for (double side : {1.0, -1.0}) {
      ThesisController controller(p, curvature_params(p, start + R * Vec2(0.0, 5.0 * side)));
      const ControlOutput out = controller.update(at_rest(start, heading), {});
      EXPECT_EQ(out.actuation.steer_cmd_rad, side * controller.params().law.steer_limit_rad);
      // At rest the command's rolling part is ~0 (round-off of the rotation): the creep drives.
      EXPECT_GT(out.actuation.drive_torque_Nm, 0.0);
    }
    ThesisController behind(p, curvature_params(p, start + R * Vec2(-5.0, 0.0)));
    const ControlOutput out = behind.update(at_rest(start, heading), {});
    EXPECT_EQ(out.actuation.steer_cmd_rad, behind.params().law.steer_limit_rad);  // left, deterministic
    EXPECT_GT(out.actuation.drive_torque_Nm, 0.0);                               // forward only
  }
  // Exactly behind in exact arithmetic (heading 0, goal on -x): a_y == 0.
  ThesisController behind(p, curvature_params(p, Vec2(-4.0, 1.0)));
  EXPECT_EQ(behind.update(at_rest(Vec2(1.0, 1.0), 0.0), {}).actuation.steer_cmd_rad, 1.0);
}

// A constant lateral command a_y at constant body speed v_x asks for
// delta = atan(b a_y / v_x^2): the rear axle then runs on the circle of radius
// v_x^2 / a_y (= b / tan delta), the CM on the concentric circle of radius
// sqrt(R_P^2 + c^2), with body-frame lateral acceleration a_y. Checked on the
// exact plant (Kane's equations, RK4) with the wheel held at that delta and
// no drive torque (u stays constant: no dissipation, delta-dot = 0).
TEST(CurvatureLaw, ConstantLateralCommandAtConstantSpeedGivesThePredictedCircle) {
  const TricycleParams p;
  const double c = p.rear_axle_to_cm_m;
  ControlLawParams law;
  law.law = ControlLaw::Curvature;
  for (const auto& [v_x, a_y] : std::vector<std::pair<double, double>>{{0.8, 0.6}, {0.5, -0.3}, {1.2, 0.2}}) {
    const double delta = curvature_steer_command(p, law, Vec2(0.0, a_y), v_x, v_x);
    ASSERT_LT(std::abs(delta), law.steer_limit_rad);
    const double u = v_x / std::cos(delta);
    ExactPlant plant(p, servo(SteeringMode::Ideal), ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
    plant.set_dynamic_state(ReferenceState{delta, u, 0.0});
    const double R_P = v_x * v_x / a_y;  // signed, left positive
    const Vec2 centre(-c, R_P);
    for (int k = 1; k <= 1000; ++k) {
      advance_with(plant, command(0.0, delta), 0.01);
      const PlanarState s = plant.state();
      // RK4 at 1 ms over 10 s of a circle of radius >= 0.4 m: errors ~1e-12 m.
      EXPECT_NEAR((s.position_m - centre).norm(), std::hypot(R_P, c), 1e-9) << "v_x " << v_x << " k " << k;
      EXPECT_NEAR(s.body_velocity_mps().x(), v_x, 1e-9);
      EXPECT_NEAR(s.yaw_rate_radps, v_x / R_P, 1e-9);  // theta-dot v_x = a_y
    }
  }
}

// Started facing straight away from the goal, realistic steering (k_s = 0.5
// N m/rad): the tie-break turns the robot round, it never rolls backwards and
// reaches. (Without the tie-break the exact plant creeps away: no round-off
// breaks the saddle.)
TEST(CurvatureLaw, FromRestFacingAwayFromTheGoalTurnsRoundAndReachesWithoutReversing) {
  const TricycleParams p;
  SteeringServoParams sv = servo(SteeringMode::Realistic);
  sv.stiffness_Nm_per_rad = 0.5;
  ControllerParams cp = curvature_params(p, Vec2(-4.0, 1.0));
  ExactPlant plant(p, sv, ExactPlantOptions{}, Vec2(1.0, 1.0), 0.0);
  ThesisController controller(p, cp);
  double reach_s = -1.0, min_u = 0.0;
  for (int k = 0; k < 12000 && reach_s < 0.0; ++k) {
    const PlanarState s = plant.state();
    min_u = std::min(min_u, s.wheel_rate_radps[0] * p.front_wheel_radius_m);
    if ((s.position_m - cp.goal_m).norm() < 0.1) reach_s = k * cp.control_period_s;
    advance_with(plant, controller.update(s, {}), cp.control_period_s);
  }
  RecordProperty("reach_s", sci(reach_s));
  EXPECT_GT(reach_s, 0.0) << "never reached the goal";
  EXPECT_GT(min_u, -1e-3);  // the reversal dead band of the run summary
}

}  // namespace
}  // namespace trike
