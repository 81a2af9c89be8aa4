#pragma once
// The one place where physical (SI) and lattice units meet (DESIGN §6). Inside the fluid
// everything is in lattice units (suffix _lb); interfaces and diagnostics convert here.
#include <cmath>
#include <string>

namespace hydrofrac::fluid {

struct LatticeUnits {
  double dx_m = 1e-5;
  double dt_s = 1.5e-6;
  double density_kg_per_m3 = 1000;
  double viscosity_m2_per_s = 1.5e-6;  // kinematic

  // Throws std::invalid_argument naming the impossible value.
  void validate() const;

  double nu_lb() const { return viscosity_m2_per_s * dt_s / (dx_m * dx_m); }
  double tau() const { return 3.0 * nu_lb() + 0.5; }  // tau* (paper eq. 20)
  double velocity_scale() const { return dx_m / dt_s; }  // m/s per lattice unit
  double pressure_scale() const { return density_kg_per_m3 * velocity_scale() * velocity_scale(); }  // Pa per lattice unit
  // Bulk modulus of the LB fluid: K = rho cs^2 = rho dx^2 / (3 dt^2).
  double bulk_modulus_pa() const { return pressure_scale() / 3.0; }
  double sound_speed_m_per_s() const { return velocity_scale() / std::sqrt(3.0); }

  double pressure_to_lb(double p_pa) const { return p_pa / pressure_scale(); }
  double pressure_to_pa(double p_lb) const { return p_lb * pressure_scale(); }
  double velocity_to_lb(double v_m_per_s) const { return v_m_per_s / velocity_scale(); }
  double velocity_to_m_per_s(double v_lb) const { return v_lb * velocity_scale(); }
  // Volume rate per unit thickness (m^2/s) to cells per step.
  double area_rate_to_lb(double q_m2_per_s) const { return q_m2_per_s * dt_s / (dx_m * dx_m); }
  double acceleration_to_lb(double a_m_per_s2) const { return a_m_per_s2 * dt_s * dt_s / dx_m; }
};

}  // namespace hydrofrac::fluid
