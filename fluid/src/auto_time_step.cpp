#include "hydrofrac/fluid/auto_time_step.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hydrofrac/messages/scene_table.hpp"

namespace hydrofrac::fluid {

AutoStepChoice choose_time_step(const LatticeUnits& u, const AutoStepRequest& r) {
  AutoStepChoice c;
  c.expected_pressure_pa = r.expected_pressure_pa > 0 ? r.expected_pressure_pa : 1.5 * r.starting_pressure_pa;
  if (!(c.expected_pressure_pa > 0))
    throw protocol::SceneError(
        "scene: run.dt_s = \"auto\" needs the largest pressure the fluid will hold: give "
        "fluid.auto_dt.expected_pressure_pa (or a positive fluid.initial_pressure_pa or injection_pressure_pa, of which 1.5x is taken)");
  const double dt_stiff = u.dx_m * std::sqrt(u.density_kg_per_m3 * r.target_compressibility / (3.0 * c.expected_pressure_pa));

  c.expected_velocity_m_per_s = r.expected_velocity_m_per_s;
  if (!(c.expected_velocity_m_per_s > 0) && r.injection_rate_m2_per_s > 0) {
    const double w_min = r.narrowest_opening_m > 0 ? r.narrowest_opening_m : 4.0 * u.dx_m;
    c.expected_velocity_m_per_s = r.injection_rate_m2_per_s / (2.0 * w_min);
    if (r.injection_radius_m > 0)
      c.expected_velocity_m_per_s = std::max(c.expected_velocity_m_per_s,
                                             r.injection_rate_m2_per_s / (2.0 * std::numbers::pi * r.injection_radius_m));
  }
  const double dt_mach = c.expected_velocity_m_per_s > 0
                             ? r.max_mach * u.dx_m / (std::sqrt(3.0) * c.expected_velocity_m_per_s)
                             : dt_stiff;
  c.mach_binds = dt_mach < dt_stiff;
  c.dt_s = std::min(dt_stiff, dt_mach);

  LatticeUnits chosen = u;
  chosen.dt_s = c.dt_s;
  c.tau = chosen.tau();
  const bool near_half = c.tau - 0.5 < kBgkTauMargin;
  c.collision = r.collision_given ? r.collision : (near_half ? Collision::TRT : Collision::BGK);
  if (r.collision_given && r.collision == Collision::BGK && near_half) {
    std::ostringstream os;
    os << "scene: run.dt_s = \"auto\" chose dt = " << c.dt_s << " s, tau* = " << c.tau << " (tau* - 1/2 = "
       << c.tau - 0.5 << " < " << kBgkTauMargin
       << "), where fluid.collision = \"bgk\" is unstable with flow: set fluid.collision = \"trt\" (or leave it out), "
          "or raise fluid.viscosity_m2_per_s";
    throw protocol::SceneError(os.str());
  }

  std::ostringstream os;
  os << "dt = auto: " << c.dt_s << " s (" << 1.0 / c.dt_s << " LB steps per simulated second), set by "
     << (c.mach_binds ? "Mach " : "p_max / K <= ") << (c.mach_binds ? r.max_mach : r.target_compressibility);
  if (c.mach_binds)
    os << " at u_max = " << c.expected_velocity_m_per_s << " m/s";
  else
    os << " at p_max = " << c.expected_pressure_pa << " Pa";
  os << " (K = " << chosen.bulk_modulus_pa() << " Pa, c_s = " << chosen.sound_speed_m_per_s() << " m/s";
  if (c.expected_velocity_m_per_s > 0) os << ", Mach " << c.expected_velocity_m_per_s / chosen.sound_speed_m_per_s();
  os << ") -> tau* = " << c.tau << ", " << (c.collision == Collision::TRT ? "TRT" : "BGK");
  if (!r.collision_given && near_half) os << " (tau* - 1/2 < " << kBgkTauMargin << ")";
  c.reason = os.str();
  return c;
}

}  // namespace hydrofrac::fluid
