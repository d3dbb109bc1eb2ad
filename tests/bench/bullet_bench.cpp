// Cost of the Bullet plant: a bare physics step of the world beside the
// closed loop (range ring and thesis controller every control period, the
// plant's contact readout every physics step), and the cost per ray of the
// ring's exact caster and of Bullet's filtered rayTest. Beside the bare
// Bullet step, one MuJoCo step (mj_step) of the same scene exported as MJCF
// (src/export/), along the same motion.
//
// Scene: four obstacles near the way to the goal; the tricycle drives there
// under the controller (closed loop) or replays the closed loop's recorded
// commands (bare), restarted every 20 s of simulated time outside the timing.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <numbers>
#include <vector>

#include "runner/plant_factory.hpp"
#include "bullet_world/bullet_plant.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "bullet_world/extruded_polygon.hpp"
#include "bullet_world/range_ring.hpp"
#include "controller/thesis_controller.hpp"
#include "../controller_drive.hpp"
#ifdef TRIKE_HAVE_MUJOCO
#include "export/mjcf_export.hpp"
#include "mujoco_tricycle.hpp"
#endif

namespace trike {
namespace {

constexpr double kControlPeriod_s = 0.01;
constexpr int kPeriodsPerRun = 2000;  // 20 s

Scene bench_scene() {
  Scene s;
  s.name = "bench";
  s.start_position_m = Vec2(1.0, 1.0);
  s.goal_position_m = Vec2(8.0, 6.0);
  s.attraction.stiffness_N_per_m = 1.5;
  s.attraction.damping_Ns_per_m = 2.0 * std::sqrt(1.5 * 20.0);
  s.steering.mode = SteeringMode::Ideal;  // the motor is part of the bare world too
  s.steering.stiffness_Nm_per_rad = 0.5;
  s.obstacles = {Obstacle{Vec2(4.0, 2.0), 0.5, 0.5}, Obstacle{Vec2(5.0, 6.0), 0.7, 0.5},
                 Obstacle{Vec2(8.0, 2.5), 0.4, 0.5}, Obstacle{Vec2(2.0, 5.0), 0.6, 0.5}};
  s.sensor.kind = SensorKind::Raycast;
  s.sensor.rays = 24;
  s.sensor.range_m = 3.0;
  s.repulsion.influence_radius_m = 1.5;
  return s;
}

// The closed loop's commands over one run, recorded once (outside timing) so
// that the bare benchmark drives the identical motion.
const std::vector<Actuation>& recorded_commands() {
  static const std::vector<Actuation> commands = [] {
    const Scene scene = bench_scene();
    BulletPlant plant(bullet_plant_setup(scene));
    auto ring = make_raycast_sensor(scene);
    ThesisController controller = make_controller(scene);
    std::vector<Actuation> out;
    for (int k = 0; k < kPeriodsPerRun; ++k) {
      const PlanarState s = plant.state();
      const ControlOutput c = controller.update(s, ring->sense(s));
      advance_with(plant, c, kControlPeriod_s);
      out.push_back(c.actuation);
    }
    return out;
  }();
  return commands;
}

// Bare stepping of the same world along the same motion: per physics step
// only what any driver must do (the drive torque, the servo motor's ramped
// target) and stepSimulation; no state readout, no contact readout, no
// sensing, no controller.
void bare_steps(benchmark::State& state, const Scene& scene) {
  const std::vector<Actuation>& commands = recorded_commands();
  const int substeps = static_cast<int>(std::lround(kControlPeriod_s / scene.bullet.physics_step_s));
  std::unique_ptr<BulletPlant> plant;
  long long step = 0, fallbacks = 0;
  const long long steps_per_run = static_cast<long long>(commands.size()) * substeps;
  for (auto _ : state) {
    const long long in_run = step % steps_per_run;
    if (in_run == 0) {
      state.PauseTiming();
      plant = std::make_unique<BulletPlant>(bullet_plant_setup(scene));
      state.ResumeTiming();
    }
    const size_t period = static_cast<size_t>(in_run / substeps);
    const int sub = static_cast<int>(in_run % substeps);
    const double from = period == 0 ? 0.0 : commands[period - 1].steer_cmd_rad;
    const double to = from + std::remainder(commands[period].steer_cmd_rad - from, 2.0 * std::numbers::pi);
    plant->steering_motor()->setPositionTarget(from + (to - from) * (sub + 1) / substeps, 1.0);
    plant->tricycle().body().addJointTorque(tricycle_link::front_wheel, commands[period].drive_torque_Nm);
    plant->world().step();
    ++step;
    if (step % steps_per_run == 0) fallbacks += plant->world().mlcp_fallbacks();
  }
  if (plant && step % steps_per_run != 0) fallbacks += plant->world().mlcp_fallbacks();
  state.counters["us_per_physics_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6, benchmark::Counter::kIsRate |
                                                                             benchmark::Counter::kInvert);
  // CPU per simulated millisecond: what a step size changes (a 2 ms step
  // costs one step where 0.5 ms costs four).
  state.counters["us_per_simulated_ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * scene.bullet.physics_step_s * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["mlcp_fallbacks_per_step"] = static_cast<double>(fallbacks) / static_cast<double>(state.iterations());
}

void BM_BulletBareStep(benchmark::State& state) { bare_steps(state, bench_scene()); }
BENCHMARK(BM_BulletBareStep);

// The bare step under each solver setting of the accuracy/cost study
// (tools/bullet_solver_study.py): PGS at 5-200 sweeps, PGS with a residual
// threshold, the MLCP solvers, each at physics steps of 0.5, 1 and 2 ms.
// Named solver/iterations/threshold/step, e.g. pgs/it50/thr0/h1ms.
struct SolverSetting {
  BulletSolver solver;
  int iterations;
  double threshold_m2ps2;
  double step_s;
};
std::vector<SolverSetting> study_settings() {
  std::vector<SolverSetting> out;
  for (double h : {0.0005, 0.001, 0.002}) {
    for (int it : {5, 10, 20, 30, 50, 100, 200}) out.push_back({BulletSolver::Pgs, it, 0.0, h});
    for (double thr : {1e-6, 1e-8, 1e-10}) out.push_back({BulletSolver::Pgs, 200, thr, h});
    out.push_back({BulletSolver::MlcpDantzig, 50, 0.0, h});
    out.push_back({BulletSolver::MlcpLemke, 50, 0.0, h});
  }
  return out;
}
[[maybe_unused]] const bool kSolverBenchmarksRegistered = [] {
  for (const SolverSetting& c : study_settings()) {
    char threshold[32];
    std::snprintf(threshold, sizeof threshold, "%g", c.threshold_m2ps2);
    char step[32];
    std::snprintf(step, sizeof step, "%g", c.step_s * 1e3);
    const std::string name = std::string("BM_BulletSolverStep/") + bullet_solver_name(c.solver) + "/it" +
                             std::to_string(c.iterations) + "/thr" + threshold + "/h" + step + "ms";
    benchmark::RegisterBenchmark(name.c_str(), [c](benchmark::State& state) {
      Scene scene = bench_scene();
      scene.bullet.solver = c.solver;
      scene.bullet.solver_iterations = c.iterations;
      scene.bullet.residual_threshold_m2ps2 = c.threshold_m2ps2;
      scene.bullet.physics_step_s = c.step_s;
      bare_steps(state, scene);
    });
  }
  return true;
}();

// One MuJoCo physics step of the bench scene exported as MJCF (its four
// obstacles static cylinders, the wheels one sphere each, so three wheel
// contacts), along the same motion as BM_BulletBareStep at the same 1 ms
// step: per step the drive torque and the ideal servo's ramped set point
// into ctrl, then mj_step; no readout. Counters: contacts and main-solver
// iterations per step (MuJoCo stops at its tolerance; Bullet runs 50).
void BM_MujocoStep(benchmark::State& state) {
#ifdef TRIKE_HAVE_MUJOCO
  const Scene scene = bench_scene();
  const std::string mjcf = export_mjcf(scene);
  const std::vector<Actuation>& commands = recorded_commands();
  const int substeps = static_cast<int>(std::lround(kControlPeriod_s / scene.bullet.physics_step_s));
  std::unique_ptr<MujocoTricycle> mj;
  int drive = -1, servo = -1;
  long long step = 0, contacts = 0, solver_iterations = 0;
  const long long steps_per_run = static_cast<long long>(commands.size()) * substeps;
  for (auto _ : state) {
    const long long in_run = step % steps_per_run;
    if (in_run == 0) {
      state.PauseTiming();
      mj = std::make_unique<MujocoTricycle>(mjcf, scene.steering.mode);
      drive = mj_name2id(&mj->model(), mjOBJ_ACTUATOR, "drive");
      servo = mj_name2id(&mj->model(), mjOBJ_ACTUATOR, "steering_servo");
      state.ResumeTiming();
    }
    const size_t period = static_cast<size_t>(in_run / substeps);
    const int sub = static_cast<int>(in_run % substeps);
    const double from = period == 0 ? 0.0 : commands[period - 1].steer_cmd_rad;
    const double to = from + std::remainder(commands[period].steer_cmd_rad - from, 2.0 * std::numbers::pi);
    mjData& d = mj->data();
    d.ctrl[servo] = from + (to - from) * (sub + 1) / substeps;
    d.ctrl[drive] = commands[period].drive_torque_Nm;
    mj_step(&mj->model(), &d);
    contacts += d.ncon;
    solver_iterations += d.solver_iter;
    ++step;
  }
  state.counters["us_per_physics_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6, benchmark::Counter::kIsRate |
                                                                             benchmark::Counter::kInvert);
  state.counters["contacts_per_step"] = static_cast<double>(contacts) / static_cast<double>(state.iterations());
  state.counters["solver_iterations_per_step"] =
      static_cast<double>(solver_iterations) / static_cast<double>(state.iterations());
#else
  state.SkipWithError("built without MuJoCo: libmujoco-dev was not found at configure time");
  for (auto _ : state) {
  }
#endif
}
BENCHMARK(BM_MujocoStep);

// Closed loop: per control period the ring (24 rays), the controller, and
// plant.advance (10 physics steps with torques, servo and contact readout).
void BM_BulletClosedLoop(benchmark::State& state) {
  const Scene scene = bench_scene();
  std::unique_ptr<BulletPlant> plant;
  std::unique_ptr<ObstacleSensor> ring = make_raycast_sensor(scene);
  ThesisController controller = make_controller(scene);
  const int substeps = static_cast<int>(std::lround(kControlPeriod_s / scene.bullet.physics_step_s));
  int periods = 0;
  for (auto _ : state) {
    if (periods % kPeriodsPerRun == 0) {
      state.PauseTiming();
      plant = std::make_unique<BulletPlant>(bullet_plant_setup(scene));
      controller.reset();
      state.ResumeTiming();
    }
    const PlanarState s = plant->state();
    const auto points = ring->sense(s);
    const ControlOutput out = controller.update(s, points);
    benchmark::DoNotOptimize(advance_with(*plant, out, kControlPeriod_s));
    ++periods;
  }
  state.counters["us_per_physics_step"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * substeps * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_BulletClosedLoop);

// One 3 m ray of the ring against the scene's four obstacles.
template <class MakeCaster>
void ray_bench(benchmark::State& state, MakeCaster make) {
  const Scene scene = bench_scene();
  BulletPlant plant(bullet_plant_setup(scene));
  const auto caster = make(scene, plant);
  const Eigen::Vector3d origin(3.0, 3.0, scene.bullet.cm_height_m);
  int k = 0, hits = 0;
  for (auto _ : state) {
    const double a = (k++ % 24) * (2.0 * std::numbers::pi / 24.0);
    const auto hit = caster->cast(origin, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0), 3.0);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  state.counters["us_per_ray"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_RayExactCylinders(benchmark::State& state) {
  ray_bench(state, [](const Scene& s, BulletPlant&) {
    return std::make_unique<CylinderRayCaster>(scene_cylinders(s.obstacles, s.bullet.obstacle_height_m));
  });
}
BENCHMARK(BM_RayExactCylinders);

void BM_RayBulletRayTest(benchmark::State& state) {
  ray_bench(state, [](const Scene&, BulletPlant& plant) { return std::make_unique<BulletRayCaster>(plant.world()); });
}
BENCHMARK(BM_RayBulletRayTest);

// The same obstacles as extruded 32-gons (bullet_world/extruded_polygon.hpp)
// in a collision world of their own: the ray surfaces shapes other than
// circles will use, beside Bullet's cylinders above.
void BM_RayBulletTriangleMeshPrisms(benchmark::State& state) {
  const Scene scene = bench_scene();
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btCollisionWorld world(&dispatcher, &broadphase, &config);
  std::vector<std::unique_ptr<ExtrudedPolygon>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> objects;
  for (const Obstacle& o : scene.obstacles) {
    std::vector<geometry::Point> v;
    for (int k = 0; k < 32; ++k)
      v.push_back(o.center_m + o.radius_m * geometry::Point(std::cos(k * std::numbers::pi / 16.0),
                                                             std::sin(k * std::numbers::pi / 16.0)));
    shapes.push_back(std::make_unique<ExtrudedPolygon>(geometry::make_polygon(v), scene.bullet.obstacle_height_m));
    objects.push_back(std::make_unique<btCollisionObject>());
    objects.back()->setCollisionShape(shapes.back()->ray_shape());
    world.addCollisionObject(objects.back().get());
  }
  world.updateAabbs();
  const btVector3 origin(3.0, 3.0, scene.bullet.cm_height_m);
  int k = 0, hits = 0;
  for (auto _ : state) {
    const double a = (k++ % 24) * (2.0 * std::numbers::pi / 24.0);
    const btVector3 to = origin + 3.0 * btVector3(std::cos(a), std::sin(a), 0.0);
    btCollisionWorld::ClosestRayResultCallback result(origin, to);
    world.rayTest(origin, to, result);
    hits += result.hasHit();
    benchmark::DoNotOptimize(result.m_closestHitFraction);
  }
  state.counters["us_per_ray"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["hit_fraction"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
  for (auto& o : objects) world.removeCollisionObject(o.get());
}
BENCHMARK(BM_RayBulletTriangleMeshPrisms);

// The whole ring (24 rays, closest hit per obstacle) per control period.
void BM_RangeRingSense(benchmark::State& state) {
  const Scene scene = bench_scene();
  auto ring = make_raycast_sensor(scene);
  PlanarState s;
  s.position_m = Vec2(3.0, 3.0);
  for (auto _ : state) benchmark::DoNotOptimize(ring->sense(s));
}
BENCHMARK(BM_RangeRingSense);

}  // namespace
}  // namespace trike

BENCHMARK_MAIN();
