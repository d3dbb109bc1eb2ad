#include "model/tricycle_params.hpp"

#include <cmath>

namespace trike {

double TricycleParams::I_cm() const {
  if (frame_yaw_inertia_kgm2 >= 0.0) return frame_yaw_inertia_kgm2;
  const double d = cm_to_front_m();
  return 0.5 * frame_mass_kg * d * d;  // TRAJ.C: Icm = 0.5*(M*(B-C)*(B-C))
}
double TricycleParams::I_w1() const {
  if (front_wheel_spin_inertia_kgm2 >= 0.0) return front_wheel_spin_inertia_kgm2;
  return 0.5 * front_wheel_mass_kg * front_wheel_radius_m * front_wheel_radius_m;
}
double TricycleParams::I_w2() const {
  if (rear_wheel_spin_inertia_kgm2 >= 0.0) return rear_wheel_spin_inertia_kgm2;
  return 0.5 * rear_wheel_mass_kg * rear_wheel_radius_m * rear_wheel_radius_m;
}
double TricycleParams::J_w1() const {
  if (front_wheel_steer_inertia_kgm2 >= 0.0) return front_wheel_steer_inertia_kgm2;
  return 0.3333 * front_wheel_mass_kg * front_wheel_radius_m * front_wheel_radius_m;
}

namespace {
struct Field {
  const char* name;
  double TricycleParams::*member;
  bool may_be_derived;  // negative sentinel allowed
};
const Field kFields[] = {
    {"track_width_m", &TricycleParams::track_width_m, false},
    {"wheelbase_m", &TricycleParams::wheelbase_m, false},
    {"rear_axle_to_cm_m", &TricycleParams::rear_axle_to_cm_m, false},
    {"front_wheel_radius_m", &TricycleParams::front_wheel_radius_m, false},
    {"rear_wheel_radius_m", &TricycleParams::rear_wheel_radius_m, false},
    {"frame_mass_kg", &TricycleParams::frame_mass_kg, false},
    {"front_wheel_mass_kg", &TricycleParams::front_wheel_mass_kg, false},
    {"rear_wheel_mass_kg", &TricycleParams::rear_wheel_mass_kg, false},
    {"frame_yaw_inertia_kgm2", &TricycleParams::frame_yaw_inertia_kgm2, true},
    {"front_wheel_spin_inertia_kgm2", &TricycleParams::front_wheel_spin_inertia_kgm2, true},
    {"rear_wheel_spin_inertia_kgm2", &TricycleParams::rear_wheel_spin_inertia_kgm2, true},
    {"front_wheel_steer_inertia_kgm2", &TricycleParams::front_wheel_steer_inertia_kgm2, true},
};
}  // namespace

const std::vector<std::string>& tricycle_param_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& f : kFields) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

double* tricycle_param_field(TricycleParams& p, const std::string& name) {
  for (const auto& f : kFields)
    if (name == f.name) return &(p.*(f.member));
  return nullptr;
}

std::vector<std::string> TricycleParams::validate() const {
  std::vector<std::string> errors;
  for (const auto& f : kFields) {
    const double v = this->*(f.member);
    if (!std::isfinite(v)) {
      errors.push_back(std::string(f.name) + " must be finite");
    } else if (!f.may_be_derived && v <= 0.0) {
      errors.push_back(std::string(f.name) + " must be > 0");
    }
  }
  if (errors.empty() && !(rear_axle_to_cm_m < wheelbase_m))
    errors.push_back("rear_axle_to_cm_m must be smaller than wheelbase_m (the CM lies between the axles)");
  return errors;
}

}  // namespace trike
