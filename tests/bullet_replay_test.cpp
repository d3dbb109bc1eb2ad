// Open-loop replay of the exact plant's closed-loop commands for fig5_1a on
// Bullet: the two plants model the same rigid bodies and rolling
// constraints, so fed the same tau_1(t), delta_r(t) their trajectories stay
// close; what separates them is Bullet's contact compliance, its 3-D bodies
// (wheel yaw and gyroscopic inertia, load transfer, frame roll/pitch) and
// its 1 ms steering motor against the exact plant's kinematic ramp.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bullet_world/bullet_plant.hpp"
#include "model/angle.hpp"
#include "runner/plant_registry.hpp"
#include "scene/scene.hpp"
#include "runner/runner.hpp"
#include "scene/scene_loader.hpp"
#include "controller_drive.hpp"

namespace trike {
namespace {

TEST(BulletReplay, Fig5_1aExactCommandsOnBulletStayCloseForTenSeconds) {
  Scene scene = load_scene(std::string(TRIKE_SOURCE_DIR) + "/scenes/fig5_1a.toml");
  scene.duration_s = 10.0;
  auto exact = make_plant("exact", scene);
  auto sensor = make_sensor(scene);
  ThesisController controller = make_controller(scene);
  const RunResult reference = run_closed_loop(scene, *exact, *sensor, controller);
  ASSERT_GE(reference.rows.size(), 1000u);  // 10 s at 10 ms (it does not reach the goal that soon)

  BulletPlant bullet(bullet_plant_setup(scene));
  double max_position_m = 0.0, max_heading_rad = 0.0, max_speed_mps = 0.0;
  for (size_t k = 0; k + 1 < reference.rows.size(); ++k) {
    const PlanarState b = bullet.state();
    const PlanarState& e = reference.rows[k].state;
    max_position_m = std::max(max_position_m, (b.position_m - e.position_m).norm());
    max_heading_rad = std::max(max_heading_rad, std::abs(wrap_to_pi(b.heading_rad - e.heading_rad)));
    max_speed_mps = std::max(max_speed_mps, (b.velocity_mps - e.velocity_mps).norm());
    ControlOutput replay;
    replay.actuation = reference.rows[k].command;
    replay.actuation.drive_torque_Nm = reference.rows[k].drive_torque_Nm;
    advance_with(bullet, replay, scene.control_period_s);
  }
  const double travelled_m = (reference.rows.back().state.position_m - reference.rows.front().state.position_m).norm();
  ASSERT_GT(travelled_m, 5.0);  // the robot has really moved
  RecordProperty("max_position_deviation_m", std::to_string(max_position_m));
  RecordProperty("max_heading_deviation_rad", std::to_string(max_heading_rad));
  RecordProperty("max_velocity_deviation_mps", std::to_string(max_speed_mps));
  // Measured on Debian's Bullet 3.24 (double): 9.9e-3 m, 7.5e-4 rad,
  // 1.8e-3 m/s over the 10 s (5+ m travelled). Asserted at 3x those: the
  // deviation is physics and discretisation (compliant contacts, the
  // motor's 1 ms steps against the continuous ramp), not noise, but the
  // contact solver's results may shift in the last digits with the platform
  // and the Bullet build, and the open loop lets them grow.
  EXPECT_LT(max_position_m, 0.03);
  EXPECT_LT(max_heading_rad, 2.3e-3);
  EXPECT_LT(max_speed_mps, 5.5e-3);
}

}  // namespace
}  // namespace trike
