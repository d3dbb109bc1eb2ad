// The thesis controller driving the exact analytic plant in a loop of our
// own, through trike's installed headers and libraries only: thesis Fig. 5.1a
// (free motion from I(1, 1) to D(10, 10), ideal steering, no obstacle), with
// the gains of scenes/fig5_1a.toml.
//
// Prints the reach time, final position and path length; tests/downstream/check.sh
// compares them with `trike run scenes/fig5_1a.toml --plant exact`. Exits 1
// unless the goal is reached inside the regression set's window for this run.
#include <cmath>
#include <cstdio>
#include <vector>

#include <trike/controller/thesis_controller.hpp>
#include <trike/model/exact_plant.hpp>

int main() {
  using namespace trike;

  // scenes/fig5_1a.toml; everything it does not set is trike's default.
  const TricycleParams robot;    // Appendix D's tricycle
  const Vec2 start_m(1.0, 1.0);  // I
  const double start_heading_rad = 0.0;
  const Vec2 goal_m(10.0, 10.0);  // D
  const double goal_tolerance_m = 0.1;
  const double control_period_s = 0.01;  // dt_c
  const double duration_s = 200.0;

  SteeringServoParams steering;
  steering.mode = SteeringMode::Ideal;  // delta = delta_r
  steering.stiffness_Nm_per_rad = 0.5;  // k_s

  ControllerParams params;
  params.attraction.stiffness_N_per_m = 1.5;                // K
  params.attraction.damping_Ns_per_m = 10.954451150103322;  // B = 2 sqrt(K m), m = 20 kg
  params.goal_m = goal_m;
  params.control_period_s = control_period_s;

  ThesisController controller(robot, params);
  ExactPlant plant(robot, steering, ExactPlantOptions{}, start_m, start_heading_rad);

  // The runner's order: the state at t = k dt is checked against the goal
  // before the period from t is simulated. No obstacle: nothing is sensed.
  const std::vector<SensedPoint> no_points;
  const long long last_period = static_cast<long long>(std::floor(duration_s / control_period_s + 1e-9));
  double path_length_m = 0.0;
  Vec2 previous_m = start_m;
  for (long long k = 0; k <= last_period; ++k) {
    const double t_s = static_cast<double>(k) * control_period_s;
    const PlanarState state = plant.state();
    path_length_m += (state.position_m - previous_m).norm();
    previous_m = state.position_m;
    if ((state.position_m - goal_m).norm() <= goal_tolerance_m) {
      std::printf("reach_time_s %.17g\nfinal_x_m %.17g\nfinal_y_m %.17g\npath_length_m %.17g\n", t_s,
                  state.position_m.x(), state.position_m.y(), path_length_m);
      // tests/regression/thesis.bounds.toml's window for fig5_1a on the exact plant
      // (measured 26.06 s, +-1 % + 0.1 s).
      const bool in_window = t_s >= 25.6994 && t_s <= 26.4207;
      if (!in_window) std::fprintf(stderr, "reach time %.17g s outside [25.6994, 26.4207] s\n", t_s);
      return in_window ? 0 : 1;
    }
    plant.advance(controller.update(state, no_points), control_period_s);
  }
  std::fprintf(stderr, "the goal was not reached in %g s\n", duration_s);
  return 1;
}
