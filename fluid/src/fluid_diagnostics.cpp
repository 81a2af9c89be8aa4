#include "hydrofrac/fluid/fluid_diagnostics.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydrofrac::fluid {

FluidState measure(const Lattice& lat, const Lattice::Moments& m, const LatticeUnits& units, double largest_opening_m) {
  FluidState s;
  s.tau = lat.tau();
  s.trt = lat.collision() == Collision::TRT;
  const double cs = 1.0 / std::sqrt(3.0), K_lb = d2q9::cs2;
  const double cell_area = units.dx_m * units.dx_m;
  double p_max = 0, u2_max = 0, poison = 0;
  for (std::size_t k = 0; k < m.p.size(); ++k) {
    const double p = m.p[k], ux = m.ux[k], uy = m.uy[k];
    poison += 0 * p + 0 * ux + 0 * uy;  // NaN once any is infinite or NaN (max() would skip a NaN)
    u2_max = std::max(u2_max, ux * ux + uy * uy);  // sqrt once: it is monotone
    p_max = std::max(p_max, std::abs(p));
    // He-Luo stores p / K per cell, partially solid or not: that is the volume the lattice holds.
    s.stored_by_compression_m2 += (p / K_lb) * cell_area;
  }
  s.max_mach = poison == 0 ? std::sqrt(u2_max) / cs : NAN;
  s.max_pressure_pa = units.pressure_to_pa(p_max);
  s.compressibility_ratio = p_max / K_lb;
  s.cells_across = largest_opening_m / units.dx_m;
  s.knudsen = s.cells_across > 0 ? (s.tau - 0.5) / (std::sqrt(3.0) * s.cells_across) : 0.0;
  return s;
}

void check_settings(const LatticeUnits& units) {
  units.validate();
  if (!(units.tau() > 0.5)) {
    std::ostringstream os;
    os << "fluid: tau* = " << units.tau() << " (nu_lb = " << units.nu_lb()
       << ") must be > 1/2; raise run.dt_s or fluid.viscosity_m2_per_s, or coarsen fluid.dx_m (tau* - 1/2 = 3 nu dt / dx^2)";
    throw std::runtime_error(os.str());
  }
}

std::vector<std::string> check(const FluidState& s, const FluidLimits& limits, std::uint64_t step) {
  std::ostringstream at;
  at << " at fluid step " << step;
  if (!std::isfinite(s.max_mach) || !std::isfinite(s.max_pressure_pa))
    throw std::runtime_error("fluid: the lattice holds a non-finite value" + at.str() +
                             " (the run has blown up): lower run.dt_s or the injection rate, or raise tau*");
  if (s.max_mach > limits.max_mach) {
    std::ostringstream os;
    os << "fluid: Mach number " << s.max_mach << " is above the limit " << limits.max_mach << at.str()
       << ": LB is wrong at such speeds; lower run.dt_s (Mach scales with dt / dx) or the injection rate";
    if (s.tau - 0.5 < limits.warn_tau_margin)
      // The stability matrix's tau_near_one_half_with_flow: at tau* = 0.5003 a flow at Mach 0.06
      // grows to the limit within a few hundred steps (BGK and TRT), where tau* = 0.8 holds it.
      os << "; tau* - 1/2 = " << s.tau - 0.5 << " is below " << limits.warn_tau_margin
         << ": near 1/2 the collision amplifies velocity oscillations, raise tau* (fluid.viscosity_m2_per_s or"
            " run.dt_s; tau* - 1/2 = 3 nu dt / dx^2)";
    throw std::runtime_error(os.str());
  }
  const double balance =
      s.fluid_volume_m2 > 0 ? std::abs(s.mass_balance_error_m2) / s.fluid_volume_m2 : 0.0;
  std::vector<std::string> warnings;
  std::ostringstream os;
  if (balance > limits.warn_mass_balance) {
    // A warning, not a stop: a notch filled from closed holds a large error for a while in
    // runs that are otherwise sound (configs/coupled_sneddon.toml: 40 %); runs that lose the
    // fluid for good stop at the coupler's persistent non-convergence check instead.
    os << "mass balance error " << 100 * balance << " % of the fluid volume" << at.str()
       << " (injected = fracture volume change + stored by compression + error)";
    warnings.push_back(os.str());
    os.str("");
  }
  if (s.cells_across > 0 && s.cells_across < limits.warn_cells_across) {
    os << "the largest opening spans " << s.cells_across << " cells of fluid.dx_m" << at.str()
       << ": the flow across it is not resolved; refine fluid.dx_m";
    warnings.push_back(os.str());
    os.str("");
  }
  if (s.max_mach > limits.warn_mach) {
    os << "Mach " << s.max_mach << " > " << limits.warn_mach << at.str() << " (compressibility errors grow as Ma^2)";
    warnings.push_back(os.str());
    os.str("");
  }
  if (s.compressibility_ratio > limits.warn_compressibility) {
    os << "p_max / K = " << s.compressibility_ratio << " > " << limits.warn_compressibility << at.str()
       << ": the LB fluid stores much of the injected volume by compression (K = rho dx^2 / (3 dt^2)); lower run.dt_s";
    warnings.push_back(os.str());
    os.str("");
  }
  if (s.tau - 0.5 < limits.warn_tau_margin) {
    // Names the collision running (the warning named BGK while TRT ran).
    os << "tau* - 1/2 = " << s.tau - 0.5 << " < " << limits.warn_tau_margin << ": "
       << (s.trt ? "TRT holds this close to 1/2 at low Mach, but amplifies velocity oscillations as the Mach number grows"
                 : "BGK amplifies velocity oscillations this close to 1/2; fluid.collision = \"trt\" holds at low Mach");
    warnings.push_back(os.str());
  }
  return warnings;
}

}  // namespace hydrofrac::fluid
