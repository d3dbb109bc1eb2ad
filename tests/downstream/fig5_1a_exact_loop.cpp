// The thesis controller driving the exact analytic plant in a loop of our
// own, through trike's installed headers and libraries only: thesis Fig. 5.1a
// (free motion from I(1, 1) to D(10, 10), ideal steering, no obstacle), set
// up in fig5_1a.hpp.
//
// Prints the reach time, final position and path length; tests/downstream/check.sh
// compares them with `trike run scenes/fig5_1a.toml --plant exact`. Exits 1
// unless the goal is reached inside the regression set's window for this run.
#include <cmath>
#include <cstdio>
#include <vector>

#include <trike/model/exact_plant.hpp>

#include "fig5_1a.hpp"

int main() {
  using namespace trike;
  using namespace fig5_1a;

  const TricycleParams robot = fig5_1a::robot();
  ThesisController controller(robot, fig5_1a::controller());
  ExactPlant plant(robot, steering(), ExactPlantOptions{}, kStart_m, kStartHeading_rad);

  // The runner's order: the state at t = k dt is checked against the goal
  // before the period from t is simulated. No obstacle: nothing is sensed.
  const std::vector<SensedPoint> no_points;
  const long long last_period = static_cast<long long>(std::floor(kDuration_s / kControlPeriod_s + 1e-9));
  double path_length_m = 0.0;
  Vec2 previous_m = kStart_m;
  for (long long k = 0; k <= last_period; ++k) {
    const double t_s = static_cast<double>(k) * kControlPeriod_s;
    const PlanarState state = plant.state();
    path_length_m += (state.position_m - previous_m).norm();
    previous_m = state.position_m;
    if ((state.position_m - kGoal_m).norm() <= kGoalTolerance_m) {
      std::printf("reach_time_s %.17g\nfinal_x_m %.17g\nfinal_y_m %.17g\npath_length_m %.17g\n", t_s,
                  state.position_m.x(), state.position_m.y(), path_length_m);
      // tests/regression/thesis.bounds.toml's window for fig5_1a on the exact plant
      // (measured 26.06 s, +-1 % + 0.1 s).
      const bool in_window = t_s >= 25.6994 && t_s <= 26.4207;
      if (!in_window) std::fprintf(stderr, "reach time %.17g s outside [25.6994, 26.4207] s\n", t_s);
      return in_window ? 0 : 1;
    }
    // The exact plant needs only the actuation (tau_1, delta_r).
    plant.advance(controller.update(state, no_points).actuation, kControlPeriod_s);
  }
  std::fprintf(stderr, "the goal was not reached in %g s\n", kDuration_s);
  return 1;
}
