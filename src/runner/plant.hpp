#pragma once
// The plant interface: anything the controller can drive. Three
// implementations: the thesis loop (src/model/thesis_plant), the exact
// analytic plant (src/model/exact_plant), and Bullet (bullet_world/).

#include <map>
#include <optional>
#include <string>

#include "controller/thesis_controller.hpp"
#include "model/actuator_limits.hpp"
#include "model/planar_state.hpp"

namespace trike {

// What happened during one control period.
struct StepReport {
  double applied_drive_torque_Nm = 0.0;  // tau_1 the plant actually applied
  std::optional<WheelForces> forces;     // the plant's own F/G, when it models them
  ActuatorPeriod actuators;              // commanded and applied tau_1, tau_s; saturation (model/actuator_limits.hpp)
  // Plant-specific extra columns for the trajectory (name -> value), e.g.
  // Bullet's contact forces and slip. Names carry units.
  std::map<std::string, double> extras;
};

class Plant {
 public:
  virtual ~Plant() = default;
  virtual std::string name() const = 0;  // "thesis", "exact", "bullet"
  // State at the start of the next control period.
  virtual PlanarState state() const = 0;
  // Advance one control period of dt_s under the controller's output.
  // Throws NumericalFault when the state stops being finite.
  virtual StepReport advance(const ControlOutput& control, double dt_s) = 0;
};

}  // namespace trike
