#pragma once
// Impedance attraction toward the goal, eq. 4.1 in resolved-acceleration form
// as TRAJ.C implements it (target velocity zero, F_ext = 0):
//
//   A = (K/M) (R_D - R) + (B/M) (0 - R-dot)
//
// M is the frame mass m (TRAJ.C divides by M, not the total mass). With
// B = 2 sqrt(K M) the virtual M-B-K link is critically damped.

#include "model/planar_state.hpp"

namespace trike {

struct ImpedanceGains {
  double stiffness_N_per_m = 1.0;   // K
  double damping_Ns_per_m = 2.0;    // B

  // Gains from a natural frequency and damping ratio for virtual mass M.
  static ImpedanceGains from_frequency(double natural_frequency_radps, double damping_ratio, double virtual_mass_kg) {
    return {virtual_mass_kg * natural_frequency_radps * natural_frequency_radps,
            2.0 * damping_ratio * virtual_mass_kg * natural_frequency_radps};
  }
};

// World-frame commanded acceleration of the CM, m/s^2.
inline Vec2 impedance_acceleration(const ImpedanceGains& g, double virtual_mass_kg, const Vec2& goal_m,
                                   const Vec2& position_m, const Vec2& velocity_mps) {
  return (g.stiffness_N_per_m / virtual_mass_kg) * (goal_m - position_m) -
         (g.damping_Ns_per_m / virtual_mass_kg) * velocity_mps;
}

}  // namespace trike
