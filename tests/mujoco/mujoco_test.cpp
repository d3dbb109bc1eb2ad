// The exported robot in MuJoCo (libmujoco, the real engine): the MJCF
// compiles to the bodies, joints, actuators and obstacles of the scene; it
// stands on its three wheels with the lever rule's loads; it rolls as the
// exact plant and the closed forms of rolling without slip say (the
// open-loop commands of tests/bullet_test.cpp, from command files); and
// MuJoCo compiles the exported URDF to the same bodies as the MJCF.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "bullet_world/bullet_world.hpp"
#include "export/mjcf_export.hpp"
#include "export/tricycle_bodies.hpp"
#include "export/urdf_export.hpp"
#include "mujoco_tricycle.hpp"
#include "rolling_check.hpp"
#include "scene/scene_loader.hpp"
#include "test_util.hpp"

namespace trike {
namespace {

using test::Near;

const RollingScenario& scenario(const std::string& name) {
  for (const RollingScenario& s : rolling_scenarios())
    if (s.name == name) return s;
  throw std::invalid_argument(name);
}

// A model compiled from text through MuJoCo's virtual file system.
struct Compiled {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  explicit Compiled(const std::string& text, const char* name) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    EXPECT_EQ(mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())), 0);
    std::copy(text.begin(), text.end(), static_cast<char*>(vfs->filedata[mj_findFileVFS(vfs.get(), name)]));
    char error[1000] = "";
    m = mj_loadXML(name, vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
    d = mj_makeData(m);
    mj_forward(m, d);
  }
  ~Compiled() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  int id(mjtObj type, const char* name) const { return mj_name2id(m, type, name); }
  Eigen::Vector3d v3(const mjtNum* a, int i) const { return {a[3 * i], a[3 * i + 1], a[3 * i + 2]}; }
  // Principal inertias, sorted (MuJoCo orders them and rotates iquat).
  std::array<double, 3> inertia(int body) const {
    std::array<double, 3> I{m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]};
    std::sort(I.begin(), I.end());
    return I;
  }
};

std::array<double, 3> sorted(const Eigen::Vector3d& v) {
  std::array<double, 3> a{v.x(), v.y(), v.z()};
  std::sort(a.begin(), a.end());
  return a;
}

TEST(MujocoExport, CompilesToTheScenesBodiesJointsActuatorsAndObstacles) {
  const Scene scene = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_10a.toml");
  const TricycleBodies t = tricycle_bodies(scene);
  const Compiled c(export_mjcf(scene), "trike.xml");
  ASSERT_EQ(c.m->nbody, 6);  // world, frame, fork, three wheels
  struct Expected {
    const char* body;
    const BodyInertia* inertia;
  };
  for (const Expected& e : {Expected{"frame", &t.frame}, Expected{"steering_fork", &t.fork},
                            Expected{"front_wheel", &t.front.inertia}, Expected{"rear_wheel_2", &t.rear_2.inertia},
                            Expected{"rear_wheel_3", &t.rear_3.inertia}}) {
    const int b = c.id(mjOBJ_BODY, e.body);
    ASSERT_GE(b, 0) << e.body;
    EXPECT_EQ(c.m->body_mass[b], e.inertia->mass_kg) << e.body;  // written in shortest round-trip form
    const auto I = c.inertia(b), expected = sorted(e.inertia->principal_kgm2);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(I[static_cast<size_t>(k)], expected[static_cast<size_t>(k)]) << e.body;
    EXPECT_LT(c.v3(c.m->body_ipos, b).norm(), 1e-15) << e.body << ": CM at the body origin";
  }
  // Placement at the start pose, CM height above the ground.
  const int frame = c.id(mjOBJ_BODY, "frame");
  EXPECT_NEAR(c.d->xpos[3 * frame], scene.start_position_m.x(), 1e-15);
  EXPECT_NEAR(c.d->xpos[3 * frame + 1], scene.start_position_m.y(), 1e-15);
  EXPECT_NEAR(c.d->xpos[3 * frame + 2], scene.bullet.cm_height_m, 1e-15);
  // Joints: the free frame, then steering about z and three axles about y.
  EXPECT_EQ(c.m->jnt_type[c.id(mjOBJ_JOINT, "frame_free")], mjJNT_FREE);
  for (const char* j : {"steering", "front_axle", "rear_axle_2", "rear_axle_3"}) {
    ASSERT_GE(c.id(mjOBJ_JOINT, j), 0) << j;
    EXPECT_EQ(c.m->jnt_type[c.id(mjOBJ_JOINT, j)], mjJNT_HINGE) << j;
    EXPECT_EQ(c.m->jnt_limited[c.id(mjOBJ_JOINT, j)], 0) << j << ": no angle limits, as trike's plants";
  }
  EXPECT_EQ(c.v3(c.d->xaxis, c.id(mjOBJ_JOINT, "steering")), Eigen::Vector3d::UnitZ());
  EXPECT_NEAR((c.v3(c.d->xanchor, c.id(mjOBJ_JOINT, "steering")) -
               Eigen::Vector3d(scene.start_position_m.x() + scene.robot.cm_to_front_m(), scene.start_position_m.y(),
                               scene.robot.front_wheel_radius_m))
                  .norm(),
              0.0, 1e-15);
  ASSERT_EQ(c.m->nu, 2);
  EXPECT_GE(c.id(mjOBJ_ACTUATOR, "drive"), 0);
  EXPECT_GE(c.id(mjOBJ_ACTUATOR, "steering_servo"), 0);
  // Obstacles: static cylinders of the world body, standing on the ground.
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    const int g = c.id(mjOBJ_GEOM, ("obstacle_" + std::to_string(i)).c_str());
    ASSERT_GE(g, 0) << i;
    EXPECT_EQ(c.m->geom_bodyid[g], 0);
    EXPECT_EQ(c.m->geom_type[g], mjGEOM_CYLINDER);
    const double h = obstacle_height_m(scene, scene.obstacles[i]);
    EXPECT_EQ(c.m->geom_size[3 * g], scene.obstacles[i].radius_m);
    EXPECT_EQ(c.m->geom_size[3 * g + 1], 0.5 * h);
    EXPECT_EQ(c.v3(c.m->geom_pos, g),
              Eigen::Vector3d(scene.obstacles[i].center_m.x(), scene.obstacles[i].center_m.y(), 0.5 * h));
  }
  EXPECT_EQ(c.id(mjOBJ_GEOM, ("obstacle_" + std::to_string(scene.obstacles.size())).c_str()), -1);
  // Standing at rest: exactly three contacts, each a wheel collider on the ground.
  ASSERT_EQ(c.d->ncon, 3);
  const int ground = c.id(mjOBJ_GEOM, "ground");
  for (int k = 0; k < c.d->ncon; ++k) {
    const mjContact& con = c.d->contact[k];
    const int other = con.geom1 == ground ? con.geom2 : con.geom1;
    EXPECT_TRUE(con.geom1 == ground || con.geom2 == ground);
    EXPECT_NE(std::string(mj_id2name(c.m, mjOBJ_GEOM, other)).find("_collider"), std::string::npos);
  }
}

TEST(MujocoExport, StandsOnItsWheelsWithTheLeverRulesLoads) {
  const Scene scene = rolling_check_scene(scenario("straight"));
  MujocoTricycle mj(export_mjcf(scene), scene.steering.mode);
  for (int k = 0; k < 100; ++k) mj.advance(Actuation{}, 0.01);  // settle 1 s
  const TricycleBodies t = tricycle_bodies(scene);
  const TricycleParams& p = scene.robot;
  const double g = kGravity_mps2;
  // Moments about the rear axle: the frame's weight acts c ahead of it, the
  // front wheel and fork b ahead: N1 b = m g c + (m_w1 + m_fork) g b.
  const double N1 = g * (p.frame_mass_kg * p.rear_axle_to_cm_m / p.wheelbase_m + p.front_wheel_mass_kg + t.fork.mass_kg);
  const double N_rear = 0.5 * (t.total_mass_kg() * g - N1);
  std::array<double, 3> normal_N{0, 0, 0};
  const mjModel& m = mj.model();
  mjData& d = mj.data();
  for (int k = 0; k < d.ncon; ++k) {
    mjtNum f[6];
    mj_contactForce(&m, &d, k, f);  // contact frame: f[0] along the normal
    const int body = m.geom_bodyid[d.contact[k].geom1] == 0 ? m.geom_bodyid[d.contact[k].geom2]
                                                             : m.geom_bodyid[d.contact[k].geom1];
    const std::string name = mj_id2name(&m, mjOBJ_BODY, body);
    const int w = name == "front_wheel" ? 0 : name == "rear_wheel_2" ? 1 : 2;
    normal_N[static_cast<size_t>(w)] += f[0];
  }
  // At rest the soft contacts hold the weight exactly once settled; 1e-6
  // relative leaves room for the residual motion after 1 s (their time
  // constant is 2 ms).
  EXPECT_TRUE(Near(normal_N[0], N1, 1e-6));
  EXPECT_TRUE(Near(normal_N[1], N_rear, 1e-6));
  EXPECT_TRUE(Near(normal_N[2], N_rear, 1e-6));
  EXPECT_LT(mj.state().velocity_mps.norm(), 1e-6);
}

// Straight run from rest under a constant tau_1: the speed of rolling
// without slip (power balance), and the position after 10 s against the
// exact plant. The exact plant integrates the constant acceleration exactly
// (RK4), x = a T^2 / 2; MuJoCo's semi-implicit Euler advances the position
// with the velocity at the end of each step, x_n = a h^2 n (n + 1) / 2, ahead
// by a T h / 2: a first-order offset of the scheme, not slip.
TEST(MujocoRolling, StraightRunSpeedMatchesTheEffectiveMassAndTheExactPlant) {
  const RollingScenario& sc = scenario("straight");
  const Scene scene = rolling_check_scene(sc);
  const RollingRun mj = run_rolling_check("mujoco", scene, sc);
  const RollingRun exact = run_rolling_check("exact", scene, sc);
  const double T = kRollingCheckDuration_s, h = scene.bullet.physics_step_s;
  const double v = straight_speed_closed_form_mps(scene.robot, mj.total_mass_kg, sc.drive_torque_Nm, T);
  ASSERT_GT(v, 1.0);  // the robot is really rolling
  RecordProperty("speed_vs_closed_form", std::to_string(mj.final_speed_mps / v - 1.0));
  RecordProperty("speed_vs_exact", std::to_string(mj.final_speed_mps / exact.final_speed_mps - 1.0));
  EXPECT_TRUE(Near(mj.final_speed_mps, v, 0.01));                     // the 1 %
  EXPECT_TRUE(Near(mj.final_speed_mps, exact.final_speed_mps, 0.01));  // the 1 %
  // Measured 7e-7 relative: the contact penetration, 0.5 um against
  // r_w1 = 0.07 m, is the physics left; 1e-5 bounds it with a margin.
  EXPECT_TRUE(Near(mj.final_speed_mps, v, 1e-5));
  const double euler_offset_m = 0.5 * (v / T) * T * h;
  // 1e-4 m: the speed error above times the 15 m travelled, with a margin.
  EXPECT_NEAR(mj.final_state.position_m.x() - exact.final_state.position_m.x(), euler_offset_m, 1e-4);
  EXPECT_LT(std::abs(mj.final_state.position_m.y()), 1e-9);
  EXPECT_LT(mj.max_lateral_slip_mps, 1e-9);
}

// Steady turn at constant delta after a spin-up: the rear axle's midpoint on
// a circle of radius b / tan(delta), and the position after 10 s against the
// exact plant, through the ideal servo and through the exported realistic
// servo law.
class MujocoTurn : public ::testing::TestWithParam<const char*> {};

TEST_P(MujocoTurn, RadiusIsBOverTanDeltaAndThePathFollowsTheExactPlant) {
  const RollingScenario& sc = scenario(GetParam());
  const Scene scene = rolling_check_scene(sc);
  const RollingRun mj = run_rolling_check("mujoco", scene, sc);
  const RollingRun exact = run_rolling_check("exact", scene, sc);
  const double R = turn_radius_closed_form_m(scene.robot, sc.steer_rad);
  ASSERT_GT(mj.final_speed_mps, 0.2);
  ASSERT_GT(std::abs(mj.final_state.heading_rad), 1.0);  // it has really turned
  RecordProperty("radius_vs_closed_form", std::to_string(mj.turn_radius_m / R - 1.0));
  const double dp = (mj.final_state.position_m - exact.final_state.position_m).norm();
  RecordProperty("position_difference_m", std::to_string(dp));
  EXPECT_TRUE(Near(mj.turn_radius_m, R, 0.01));                       // the 1 %
  EXPECT_TRUE(Near(mj.final_speed_mps, exact.final_speed_mps, 0.01));  // the 1 %
  // Measured 3.5e-5: a tenth of the 1e-3 asserted (contact compliance and
  // the step, both an order below it).
  EXPECT_TRUE(Near(mj.turn_radius_m, R, 1e-3));
  // Measured 0.77 mm (ideal servo) and 0.39 mm (realistic) after 4 m of
  // arc; asserted at 3x the larger, as tests/bullet_replay_test.cpp does:
  // the open loop lets small differences grow.
  EXPECT_LT(dp, 2.5e-3);
  // The lateral slip left in the steady turn is the first-order step's:
  // contacts are solved at the start of a step, during which the velocity
  // turns by theta-dot h, so the wheels creep sideways at v theta-dot h.
  const double v = mj.final_speed_mps, yaw_rate = std::abs(mj.final_state.yaw_rate_radps);
  const double step_creep = v * yaw_rate * scene.bullet.physics_step_s;
  EXPECT_GT(mj.final_lateral_slip_mps, 0.5 * step_creep);
  EXPECT_LT(mj.final_lateral_slip_mps, 1.5 * step_creep);
}
INSTANTIATE_TEST_SUITE_P(IdealAndRealisticServo, MujocoTurn, ::testing::Values("turn", "turn_realistic"));

// The slip and the position offset are of the scheme: halving the step
// halves them.
TEST(MujocoRolling, SlipHalvesWithThePhysicsStep) {
  const RollingScenario& sc = scenario("turn_realistic");
  const RollingRun coarse = run_rolling_check("mujoco", rolling_check_scene(sc, 0.001), sc);
  const RollingRun fine = run_rolling_check("mujoco", rolling_check_scene(sc, 0.0005), sc);
  const double ratio = fine.final_lateral_slip_mps / coarse.final_lateral_slip_mps;
  RecordProperty("slip_ratio", std::to_string(ratio));
  EXPECT_GT(ratio, 0.4);  // first order: 0.5, with the speed's own small change
  EXPECT_LT(ratio, 0.6);
}

// MuJoCo also reads URDF: the exported URDF compiles to the MJCF's bodies
// (masses, inertias, CM positions relative to the frame), joints (axes and
// anchors) and wheel colliders. MuJoCo welds a URDF's root link to the world
// and would fuse it away; fusestatic="false" keeps it to compare.
TEST(UrdfExport, MujocoCompilesTheUrdfToTheBodiesOfTheMjcf) {
  Scene scene = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_4b.toml");
  std::string urdf = export_urdf_robot(scene);
  const std::string robot_tag = "<robot name=\"trike\">";
  ASSERT_NE(urdf.find(robot_tag), std::string::npos);
  urdf.insert(urdf.find(robot_tag) + robot_tag.size(),
              "\n  <mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>");
  const Compiled from_urdf(urdf, "trike.urdf");
  const Compiled from_mjcf(export_mjcf(scene), "trike.xml");
  const Eigen::Vector3d urdf_frame = from_urdf.v3(from_urdf.d->xipos, from_urdf.id(mjOBJ_BODY, "frame"));
  const Eigen::Vector3d mjcf_frame = from_mjcf.v3(from_mjcf.d->xipos, from_mjcf.id(mjOBJ_BODY, "frame"));
  for (const char* body : {"frame", "steering_fork", "front_wheel", "rear_wheel_2", "rear_wheel_3"}) {
    const int u = from_urdf.id(mjOBJ_BODY, body), j = from_mjcf.id(mjOBJ_BODY, body);
    ASSERT_GE(u, 0) << body;
    EXPECT_EQ(from_urdf.m->body_mass[u], from_mjcf.m->body_mass[j]) << body;
    EXPECT_EQ(from_urdf.inertia(u), from_mjcf.inertia(j)) << body;
    const Eigen::Vector3d du = from_urdf.v3(from_urdf.d->xipos, u) - urdf_frame;
    const Eigen::Vector3d dj = from_mjcf.v3(from_mjcf.d->xipos, j) - mjcf_frame;
    EXPECT_LT((du - dj).norm(), 1e-15) << body;
  }
  for (const char* joint : {"steering", "front_axle", "rear_axle_2", "rear_axle_3"}) {
    const int u = from_urdf.id(mjOBJ_JOINT, joint), j = from_mjcf.id(mjOBJ_JOINT, joint);
    ASSERT_GE(u, 0) << joint;
    EXPECT_EQ(from_urdf.m->jnt_type[u], mjJNT_HINGE) << joint;
    EXPECT_LT((from_urdf.v3(from_urdf.d->xaxis, u) - from_mjcf.v3(from_mjcf.d->xaxis, j)).norm(), 1e-15) << joint;
    const Eigen::Vector3d au = from_urdf.v3(from_urdf.d->xanchor, u) - urdf_frame;
    const Eigen::Vector3d aj = from_mjcf.v3(from_mjcf.d->xanchor, j) - mjcf_frame;
    EXPECT_LT((au - aj).norm(), 1e-15) << joint;
  }
  // Colliders: the frame box and one sphere per wheel, of the wheel radii.
  int spheres = 0, boxes = 0;
  for (int g = 0; g < from_urdf.m->ngeom; ++g) {
    if (from_urdf.m->geom_type[g] == mjGEOM_SPHERE) {
      ++spheres;
      const std::string body = mj_id2name(from_urdf.m, mjOBJ_BODY, from_urdf.m->geom_bodyid[g]);
      EXPECT_EQ(from_urdf.m->geom_size[3 * g],
                body == "front_wheel" ? scene.robot.front_wheel_radius_m : scene.robot.rear_wheel_radius_m);
    }
    if (from_urdf.m->geom_type[g] == mjGEOM_BOX) ++boxes;
  }
  EXPECT_EQ(spheres, 3);
  EXPECT_EQ(boxes, 1);
}

}  // namespace
}  // namespace trike
