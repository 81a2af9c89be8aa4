#pragma once
// run.dt_s = "auto" (DESIGN §6): the fluid chooses the LB step at Configure and announces it in
// its Ack; the coupler runs the solid on it. The step is the largest one that keeps the lattice
// fluid valid at the pressures and speeds the scene expects:
//
//   stiff enough   p_max / K <= target,        K = rho dx^2 / (3 dt^2)
//                  => dt <= dx sqrt(rho target / (3 p_max))
//   slow enough    u_max / c_s <= max_mach,    c_s = dx / (sqrt(3) dt)
//                  => dt <= max_mach dx / (sqrt(3) u_max)
//
// u_max from the injection when not given: a crack fed at its centre carries Q / 2 along each
// wing through its narrowest wetted opening w_min (default the paper's N = 4 cells: a thinner
// opening is under-resolved anyway, and the fluid warns about it), u_max = Q / (2 w_min); and
// the source's own rim, Q / (2 pi r_inj). tau* follows from the step (tau* - 1/2 = 3 nu dt / dx^2):
// water on a fine lattice lands within 0.01 of 1/2, where BGK's bounce-back walls drift with
// tau* and its velocity oscillations grow soonest; TRT with a fixed magic parameter keeps the
// walls where they are whatever tau* (Ginzburg, Verhaeghe & d'Humieres 2008), so the choice
// also picks the collision.

#include <string>

#include "hydrofrac/fluid/fluid_diagnostics.hpp"
#include "hydrofrac/fluid/lattice.hpp"
#include "hydrofrac/fluid/lattice_units.hpp"

namespace hydrofrac::fluid {

// What the scene says ([fluid.auto_dt] and the fluid's own keys); zero means "derive it".
struct AutoStepRequest {
  double expected_pressure_pa = 0;        // p_max; 0: 1.5 x the starting pressure
  double starting_pressure_pa = 0;        // fluid.initial_pressure_pa or injection_pressure_pa
  double target_compressibility = 0.1;    // p_max / K
  double max_mach = 0.1;
  double expected_velocity_m_per_s = 0;   // u_max; 0: from the injection rate
  double injection_rate_m2_per_s = 0;     // Q (2D: m^2/s)
  double injection_radius_m = 0;
  double narrowest_opening_m = 0;         // w_min; 0: 4 dx
  bool collision_given = false;           // fluid.collision set in the scene
  Collision collision = Collision::BGK;   // the scene's, when given
};

struct AutoStepChoice {
  double dt_s = 0;
  double tau = 0;
  Collision collision = Collision::BGK;
  double expected_pressure_pa = 0;        // the p_max used
  double expected_velocity_m_per_s = 0;   // the u_max used (0: none)
  bool mach_binds = false;                // the Mach limit, not the stiffness, set dt
  std::string reason;                     // one line: the choice and what set it
};

// Below it the choice takes TRT when the scene names no collision, and refuses BGK when it
// does: FluidLimits::warn_tau_margin, the stability matrix's tau_near_one_half_with_flow.
inline constexpr double kBgkTauMargin = FluidLimits{}.warn_tau_margin;

// Throws protocol::SceneError naming the key to give where nothing sets p_max, or where the
// scene's BGK would run at tau* - 1/2 below kBgkTauMargin. `units` supplies dx, rho and nu.
AutoStepChoice choose_time_step(const LatticeUnits& units, const AutoStepRequest& request);

}  // namespace hydrofrac::fluid
