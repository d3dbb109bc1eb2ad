// Cost of the exact analytic plant per control period and of the reference
// dynamics per evaluation (one RK4 substep = 4 evaluations).

#include <benchmark/benchmark.h>
#include <vector>
#include <memory>
#include "controller/thesis_controller.hpp"
#include "model/thesis_plant.hpp"
#include "../controller_drive.hpp"

#include <cmath>

#include "model/exact_plant.hpp"
#include "model/reference_dynamics.hpp"
#include "model/thesis_dynamics.hpp"
#include "thesis_loop_c_baseline.h"

namespace trike {
namespace {

ControlOutput command(double t) {
  ControlOutput c;
  c.actuation.drive_torque_Nm = 0.3 * std::sin(0.21 * t) + 0.1;
  c.actuation.steer_cmd_rad = 0.6 * std::sin(0.35 * t);
  return c;
}

// One 10 ms control period at the default 1 ms substep (10 RK4 steps).
void BM_ExactPlantAdvance(benchmark::State& state, SteeringMode mode) {
  SteeringServoParams servo;
  servo.mode = mode;
  ExactPlant plant(TricycleParams{}, servo, ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
  double t = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(advance_with(plant, command(t), 0.01));
    t += 0.01;
    if (t > 50.0) {  // keep the speed bounded over long benchmark runs
      state.PauseTiming();
      plant = ExactPlant(TricycleParams{}, servo, ExactPlantOptions{}, Vec2(0.0, 0.0), 0.0);
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.SetLabel("one 10 ms period = 10 RK4 substeps");
}
BENCHMARK_CAPTURE(BM_ExactPlantAdvance, realistic, SteeringMode::Realistic);
BENCHMARK_CAPTURE(BM_ExactPlantAdvance, ideal, SteeringMode::Ideal);

void BM_ReferenceForwardDynamics(benchmark::State& state) {
  const TricycleParams p;
  const ReferenceDynamicsOptions o;
  ReferenceState s{0.4, 1.2, 0.3};
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference_forward_dynamics(p, o, s, 0.5, 0.01));
    s.steer_rad += 1e-9;
  }
}
BENCHMARK(BM_ReferenceForwardDynamics);

void BM_ReferenceInverseFromAccel(benchmark::State& state) {
  const TricycleParams p;
  ReferenceDynamicsOptions o;
  o.steer_inertia_coupled = false;
  ReferenceAccelCommand cmd{0.4, 1.2, Vec2(0.3, -0.2), 0.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(reference_inverse_dynamics_from_accel(p, o, cmd));
    cmd.steer_rad += 1e-9;
  }
}
BENCHMARK(BM_ReferenceInverseFromAccel);

// Block B on the same instant, for comparison with the reference inverse.
void BM_ThesisBlockB(benchmark::State& state) {
  const TricycleParams p;
  ThesisInverseDynamicsInput in{Vec2(0.3, -0.2), 9.0, 1.1, 0.4};
  for (auto _ : state) {
    benchmark::DoNotOptimize(thesis_inverse_dynamics(p, in));
    in.steer_rad += 1e-9;
  }
}
BENCHMARK(BM_ThesisBlockB);

// The scene of both thesis-loop benchmarks: Fig. 5.1b (I(1,1) to D(10,10),
// theta(0) = 0, realistic servo k_s = 0.5, K = 1.5 N/m critically damped,
// no obstacle), restarted after 60 s, before the robot settles at D, so that
// every period is a moving robot.
constexpr int kThesisLoopRestartPeriods = 6000;
constexpr double kThesisStiffness_N_per_m = 1.5;
const double kThesisDamping_Ns_per_m = 2.0 * std::sqrt(1.5 * 20.0);  // 2 sqrt(K m): critical

struct ThesisLoopSetup {
  TricycleParams robot;
  SteeringServoParams servo;
  ControllerParams control;
  ThesisLoopSetup() {
    servo.stiffness_Nm_per_rad = 0.5;
    control.attraction.stiffness_N_per_m = kThesisStiffness_N_per_m;
    control.attraction.damping_Ns_per_m = kThesisDamping_Ns_per_m;
  }
};

void start_c_loop(thesis_c_loop& loop) {
  thesis_c_loop_init(&loop, static_cast<float>(kThesisStiffness_N_per_m), static_cast<float>(kThesisDamping_Ns_per_m),
                     0.5f, 0.01f, 1.0f, 1.0f, 0.0f, 10.0f, 10.0f);
}

// One period of the thesis loop with its controller, as the runner drives
// it: controller.update (impedance, Block A, Block B at the measured delta,
// the feasible split) plus ThesisPlant::advance (servo, Block B at the new
// delta, Block C, forkin, integration). BM_ThesisLoopC beside it is its
// baseline.
void BM_ThesisLoopStep(benchmark::State& state) {
  const ThesisLoopSetup setup;
  const std::vector<SensedPoint> no_obstacles;
  auto plant = std::make_unique<ThesisPlant>(setup.robot, setup.servo, ThesisLoopOptions{}, Vec2(1.0, 1.0), 0.0);
  ThesisController controller(setup.robot, setup.control);
  int step = 0;
  for (auto _ : state) {
    const ControlOutput u = controller.update(plant->state(), no_obstacles);
    benchmark::DoNotOptimize(advance_with(*plant, u, 0.01));
    if (++step == kThesisLoopRestartPeriods) {
      state.PauseTiming();
      plant = std::make_unique<ThesisPlant>(setup.robot, setup.servo, ThesisLoopOptions{}, Vec2(1.0, 1.0), 0.0);
      controller.reset();
      step = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_ThesisLoopStep);

// The distance between a C loop's position and trike's thesis loop's with the
// printed body-frame position update (LiteralBody) after 30 s: that the C
// loop computes the same loop, to its precision.
template <typename Loop, typename Start, typename Period>
double gap_to_trike_after_30s_m(Start start, Period period) {
  const ThesisLoopSetup setup;
  ThesisLoopOptions literal;
  literal.position = ThesisPositionIntegration::LiteralBody;
  ThesisPlant plant(setup.robot, setup.servo, literal, Vec2(1.0, 1.0), 0.0);
  ThesisController controller(setup.robot, setup.control);
  Loop loop;
  start(loop);
  for (int k = 0; k < 3000; ++k) {
    advance_with(plant, controller.update(plant.state(), {}), 0.01);
    period(&loop);
  }
  return (plant.state().position_m - Vec2(loop.position_m[0], loop.position_m[1])).norm();
}

template <typename Loop, typename Start, typename Period>
void run_c_loop(benchmark::State& state, Start start, Period period) {
  const double gap_m = gap_to_trike_after_30s_m<Loop>(start, period);
  Loop loop;
  start(loop);
  int step = 0;
  for (auto _ : state) {
    period(&loop);
    benchmark::DoNotOptimize(loop);
    if (++step == kThesisLoopRestartPeriods) {
      state.PauseTiming();
      start(loop);
      step = 0;
      state.ResumeTiming();
    }
  }
  state.counters["gap_to_trike_m"] = gap_m;
}

// The same loop in C, single precision, with the arithmetic of Appendix D's
// printed loop (thesis_loop_c_baseline.c): the yardstick of BM_ThesisLoopStep.
void BM_ThesisLoopC(benchmark::State& state) { run_c_loop<thesis_c_loop>(state, start_c_loop, thesis_c_loop_period); }
BENCHMARK(BM_ThesisLoopC);

// The same C source with double variables (THESIS_C_LOOP_DOUBLE): beside
// BM_ThesisLoopC, what precision alone costs the printed loop.
void BM_ThesisLoopCDouble(benchmark::State& state) {
  auto start = [](thesis_c_loop_double& loop) {
    thesis_c_loop_double_init(&loop, kThesisStiffness_N_per_m, kThesisDamping_Ns_per_m, 0.5, 0.01, 1.0, 1.0, 0.0, 10.0,
                              10.0);
  };
  run_c_loop<thesis_c_loop_double>(state, start, thesis_c_loop_double_period);
}
BENCHMARK(BM_ThesisLoopCDouble);

}  // namespace
}  // namespace trike

BENCHMARK_MAIN();
