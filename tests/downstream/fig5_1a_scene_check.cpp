// scenes/fig5_1a.toml read by trike's scene loader (trike::scene, toml++
// found by the consumer through pkg-config) against the values
// fig5_1a_exact_loop sets up by hand in fig5_1a.hpp: the loop's comparison with
// `trike run` is a comparison of the same scene. Exact equality: both are the
// same decimal literals parsed to the nearest double. Exits 1, naming the
// field, on a difference.
#include <cstdio>

#include <trike/model/exact_plant.hpp>
#include <trike/scene/scene_loader.hpp>

#include "fig5_1a.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fig5_1a_scene_check scenes/fig5_1a.toml\n");
    return 2;
  }
  const trike::Scene scene = trike::load_scene(argv[1]);
  const trike::TricycleParams robot = fig5_1a::robot();
  const trike::SteeringServoParams steering = fig5_1a::steering();
  const trike::ControllerParams controller = fig5_1a::controller();
  const trike::ControlLawParams& law = controller.law;
  const trike::ExactPlantOptions exact;

  struct Field {
    const char* name;
    bool same;
  };
  const Field fields[] = {
      {"start.position_m", scene.start_position_m == fig5_1a::kStart_m},
      {"start.heading_deg", scene.start_heading_deg == fig5_1a::kStartHeading_rad},  // 0 in either unit
      {"goal.position_m", scene.goal_position_m == fig5_1a::kGoal_m},
      {"goal.tolerance_m", scene.goal_tolerance_m == fig5_1a::kGoalTolerance_m},
      {"simulation.control_period_s", scene.control_period_s == fig5_1a::kControlPeriod_s},
      {"simulation.duration_s", scene.duration_s == fig5_1a::kDuration_s},
      {"controller.stiffness_N_per_m", scene.attraction.stiffness_N_per_m == controller.attraction.stiffness_N_per_m},
      {"controller.damping_Ns_per_m", scene.attraction.damping_Ns_per_m == controller.attraction.damping_Ns_per_m},
      {"controller.steering", scene.steering.mode == steering.mode},
      {"controller.steering_stiffness_Nm_per_rad",
       scene.steering.stiffness_Nm_per_rad == steering.stiffness_Nm_per_rad},
      {"controller.steering_damping_factor", scene.steering.damping_factor == steering.damping_factor},
      {"controller.law", scene.law.law == law.law && scene.law.speed_floor_mps == law.speed_floor_mps &&
                             scene.law.steer_limit_rad == law.steer_limit_rad &&
                             scene.law.creep_accel_mps2 == law.creep_accel_mps2 &&
                             scene.law.block_b_accel == law.block_b_accel},
      {"obstacles (none)", scene.obstacles.empty()},
      {"exact.substep_s", scene.exact.substep_s == exact.substep_s},
      {"robot", scene.robot.track_width_m == robot.track_width_m && scene.robot.wheelbase_m == robot.wheelbase_m &&
                    scene.robot.rear_axle_to_cm_m == robot.rear_axle_to_cm_m &&
                    scene.robot.front_wheel_radius_m == robot.front_wheel_radius_m &&
                    scene.robot.rear_wheel_radius_m == robot.rear_wheel_radius_m &&
                    scene.robot.frame_mass_kg == robot.frame_mass_kg &&
                    scene.robot.front_wheel_mass_kg == robot.front_wheel_mass_kg &&
                    scene.robot.rear_wheel_mass_kg == robot.rear_wheel_mass_kg && scene.robot.I_cm() == robot.I_cm() &&
                    scene.robot.I_w1() == robot.I_w1() && scene.robot.I_w2() == robot.I_w2() &&
                    scene.robot.J_w1() == robot.J_w1()},
  };
  bool all_same = true;
  for (const Field& f : fields) {
    if (!f.same) std::fprintf(stderr, "%s: fig5_1a.hpp differs from %s\n", f.name, argv[1]);
    all_same = all_same && f.same;
  }
  if (all_same) std::printf("fig5_1a.hpp matches %s (%zu fields)\n", argv[1], std::size(fields));
  return all_same ? 0 : 1;
}
