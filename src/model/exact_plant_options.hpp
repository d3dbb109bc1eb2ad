#pragma once
// Options of the exact analytic plant (src/model/exact_plant.hpp): the
// scene's [exact] table.

namespace trike {

struct ExactPlantOptions {
  double substep_s = 0.001;  // RK4 step inside each control period
};

}  // namespace trike
