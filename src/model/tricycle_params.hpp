#pragma once
// Parameters of the front-wheel steered and driven tricycle of Kim (1992),
// Appendix D (TRAJ.C). SI units throughout; every field carries its unit.
//
// Body frame: x forward, y toward rear wheel 2 (left), z up, origin at the
// frame's centre of mass (CM). Rear axle at x = -c, rear wheel 2 at y = +l/2,
// rear wheel 3 at y = -l/2, front wheel at x = b - c (Fig. 3.1, 3.2).

#include <string>
#include <vector>

namespace trike {

struct TricycleParams {
  double track_width_m = 0.3;                  // l: rear track (OCR prints it as "1")
  double wheelbase_m = 0.4;                    // b: rear axle to front wheel
  double rear_axle_to_cm_m = 0.4 * 2.0 / 3.0;  // c: rear axle to CM (c = 2b/3)
  double front_wheel_radius_m = 0.07;          // r_w1
  double rear_wheel_radius_m = 0.1;            // r_w2 = r_w3
  double frame_mass_kg = 20.0;                 // m
  double front_wheel_mass_kg = 0.6;            // m_w1
  double rear_wheel_mass_kg = 0.8;             // m_w2 = m_w3 (OBSK.C's 0.6: see ERRATA.md)

  // Inertias. Appendix D derives them from the masses and lengths; a scene may
  // override any of them by name. Negative means "derive as Appendix D does".
  double frame_yaw_inertia_kgm2 = -1.0;          // I_cm = 0.5 m (b-c)^2
  double front_wheel_spin_inertia_kgm2 = -1.0;   // I_w1 = 0.5 m_w1 r_w1^2
  double rear_wheel_spin_inertia_kgm2 = -1.0;    // I_w2 = I_w3 = 0.5 m_w2 r_w2^2
  double front_wheel_steer_inertia_kgm2 = -1.0;  // J_w1 = 0.3333 m_w1 r_w1^2

  // Derived lengths.
  double cm_to_front_m() const { return wheelbase_m - rear_axle_to_cm_m; }  // b - c
  double half_track_m() const { return 0.5 * track_width_m; }              // l/2

  double I_cm() const;  // kg m^2
  double I_w1() const;  // kg m^2
  double I_w2() const;  // kg m^2 (rear wheels, equal)
  double J_w1() const;  // kg m^2

  // Total mass of the vehicle, frame and three wheels, kg.
  double total_mass_kg() const { return frame_mass_kg + front_wheel_mass_kg + 2.0 * rear_wheel_mass_kg; }

  // Empty when the parameters are physically meaningful; otherwise one
  // message per offending field, naming it.
  std::vector<std::string> validate() const;
};

// Names of every overridable parameter (the scene's [robot] keys), in order.
const std::vector<std::string>& tricycle_param_names();
// Pointer to the named field, or nullptr when the name is unknown.
double* tricycle_param_field(TricycleParams& p, const std::string& name);

}  // namespace trike
