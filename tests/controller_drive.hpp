#pragma once
// Driving a plant with a controller output the way the runner does
// (runner/runner.cpp): the actuation, plus the resolved command in closed
// loop; an output marked open_loop hands over the actuation only.

#include "controller/thesis_controller.hpp"
#include "model/plant.hpp"

namespace trike {

inline StepReport advance_with(Plant& plant, const ControlOutput& u, double dt_s) {
  return u.open_loop ? plant.advance(u.actuation, dt_s) : plant.advance(u.actuation, dt_s, u.resolved());
}

}  // namespace trike
