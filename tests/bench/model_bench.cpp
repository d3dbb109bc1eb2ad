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

// One period of the thesis loop with its controller, as the runner drives
// it (Fig. 5.1b: realistic servo, no obstacle): controller.update (impedance,
// Block A, Block B) plus ThesisPlant::advance (servo, Block B, Block C,
// forkin). Appendix D's own loop, compiled as printed in single precision,
// takes about 190 ns per step on these machines; the run restarts at the
// goal so that every iteration is a moving robot.
void BM_ThesisLoopStep(benchmark::State& state) {
  const TricycleParams p;
  SteeringServoParams servo;
  servo.stiffness_Nm_per_rad = 0.5;
  ControllerParams cp;
  cp.attraction.stiffness_N_per_m = 1.5;
  cp.attraction.damping_Ns_per_m = 2.0 * std::sqrt(1.5 * 20.0);
  const std::vector<SensedPoint> no_obstacles;
  auto plant = std::make_unique<ThesisPlant>(p, servo, ThesisLoopOptions{}, Vec2(1.0, 1.0), 0.0);
  ThesisController controller(p, cp);
  int step = 0;
  for (auto _ : state) {
    const ControlOutput u = controller.update(plant->state(), no_obstacles);
    benchmark::DoNotOptimize(advance_with(*plant, u, 0.01));
    if (++step == 6000) {  // 60 s: restart before the robot settles at D
      state.PauseTiming();
      plant = std::make_unique<ThesisPlant>(p, servo, ThesisLoopOptions{}, Vec2(1.0, 1.0), 0.0);
      controller.reset();
      step = 0;
      state.ResumeTiming();
    }
  }
}
BENCHMARK(BM_ThesisLoopStep);

}  // namespace
}  // namespace trike

BENCHMARK_MAIN();
