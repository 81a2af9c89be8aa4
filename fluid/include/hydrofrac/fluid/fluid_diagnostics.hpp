#pragma once
// The numbers that decide whether an LB run means anything (DESIGN §6, "the constraint that
// decides the time step"), and the guards on them: impossible settings stop the run with the
// number and what to change; doubtful ones warn.
#include <string>
#include <vector>

#include "hydrofrac/fluid/lattice.hpp"
#include "hydrofrac/fluid/lattice_units.hpp"

namespace hydrofrac::fluid {

struct FluidLimits {
  double max_mach = 0.3;                // hard: stop above it
  double warn_mach = 0.1;               // doubtful above it
  double warn_compressibility = 0.1;    // p_max / K above it: most injected volume is stored by compression
  double warn_tau_margin = 0.01;        // tau* - 1/2 below it: close to instability with flow (BGK first)
  double warn_cells_across = 2;         // fewer cells across the opening: the flow across it is not resolved
  double warn_mass_balance = 0.1;       // |mass balance error| / fluid volume above it: doubtful
};

struct FluidState {
  double tau = 0;
  bool trt = false;                     // the collision running (for the tau* warning)
  double max_mach = 0;                  // |u| / c_s over fluid cells
  double max_pressure_pa = 0;
  double compressibility_ratio = 0;     // p_max / K
  double knudsen = 0;                   // (tau* - 1/2) / (sqrt(3) cells across) (paper sec. 5)
  double cells_across = 0;              // largest opening / dx
  double stored_by_compression_m2 = 0;  // sum over fluid cells of (p / K) dx^2 (a PSM cell stores a whole cell)
  // Set by the participant, which keeps the balance: injected = fracture volume change +
  // stored by compression + error; zero fluid volume skips the check.
  double mass_balance_error_m2 = 0;
  double fluid_volume_m2 = 0;
};

// Measures the lattice from its moments (Lattice::moments, this window's); `largest_opening_m`
// gives the cells across the opening.
FluidState measure(const Lattice& lattice, const Lattice::Moments& moments, const LatticeUnits& units,
                   double largest_opening_m);

// Throws std::runtime_error for tau <= 1/2, a non-finite value or Mach above the limit, with the
// step and what to change; returns warnings for doubtful values.
std::vector<std::string> check(const FluidState& state, const FluidLimits& limits, std::uint64_t step);

// Validates the settings before the first step (tau, Mach of the injection), same messages.
void check_settings(const LatticeUnits& units);

}  // namespace hydrofrac::fluid
