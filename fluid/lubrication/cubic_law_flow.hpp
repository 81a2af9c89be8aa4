#pragma once
// One implicit (backward Euler) time step of compressible cubic-law flow on a crack network
// (DESIGN §12): per wetted cell i of length L_i and opening w_i,
//
//     (rho(p_i) max(w_i, 0) L_i - m_i_old) / dt = sum_k rho_ik T_ik (p_k - p_i) + share_i rho_0 Q0
//
// with rho(p) = rho_0 exp(p / K_f) (K_f the fluid's bulk modulus; rho_0 at zero pressure; or the
// LB's linear law, below), the
// cubic law q = -w^3 / (12 mu) dp/ds between cell centres as two half-cells in series,
//
//     T_ik = 1 / (12 mu (d_ik / (2 wh_i^3) + d_ik / (2 wh_k^3))),   wh = max(w, w_min),
//
// rho_ik the mean of the two cells' densities, and Q0 the injection rate in m^2/s at rho_0.
// Storage uses the true opening (a closed cell holds no fluid, so mass is conserved exactly);
// conductivity uses the hydraulic opening wh, so a just-inserted tip element (w ~ 0) still
// conducts and its pressure is defined — it equals its neighbours' where it stores nothing.
// With a cavitation pressure p_cav (FluidProperties) a cell may instead hold less than it has
// room for, at p = p_cav: per cell R_i >= 0, p_i >= p_cav, R_i (p_i - p_cav) = 0 (R_i the left
// side minus the right, the room left), a front advancing cell by cell behind a lag.
// Solved by Newton on the wetted cells' pressures with a sparse LU (a dense one where the
// openings answer the pressures, OpeningResponse below); a step that does not reduce the
// residual is halved.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fluid/lubrication/crack_network.hpp"

namespace hydrofrac::lubrication {

// rho(p): exponential (constant bulk modulus, exact for water: rho_0 exp(p / K_f)) or linear
// (rho_0 (1 + p / K_f), the LB's He-Luo equation of state, for scenes that match an LB run
// where p / K is not small; below p = -0.99 K_f it continues as a hyperbola with the same value
// and slope, so the density stays positive and smooth).
enum class EquationOfState { Exponential, Linear };

struct FluidProperties {
  double density_kg_per_m3 = 1000;   // rho_0, at zero pressure
  double viscosity_pa_s = 1e-3;      // dynamic
  double bulk_modulus_pa = 2.2e9;    // water
  double minimum_opening_m = 1e-6;   // w_min: conductivity floor
  // p_cav: the fluid lags the crack where it cannot fill it — a cell stays partly empty at this
  // pressure (the lag at zero pressure of Garagash & Detournay, J. Appl. Mech. 67, 2000, at
  // p_cav = 0) instead of sucking below it. Infinite (the default): no lag, any pressure.
  double cavitation_pressure_pa = -INFINITY;
  EquationOfState equation_of_state = EquationOfState::Exponential;

  double density(double pressure_pa) const;
  double density_slope(double pressure_pa) const;  // d rho / dp
};

// The solid's response the fluid anticipates (crack_compliance.hpp): the openings become
// w_i(p) = w_i + share sum_j C_ij (p_j - p_loaded_j) over the wetted cells (rows of C in the
// network's order of wetted cells), where p_loaded is the pressure the solid was given and share
// the fraction of the window this step ends at (the walls move linearly through the window).
struct OpeningResponse {
  const Eigen::MatrixXd* compliance_m_per_pa = nullptr;
  std::vector<double> loaded_pressure_pa;  // per cell
  double share = 1.0;
};

struct FlowStepResult {
  std::vector<double> pressure_pa;    // per cell (0 where not wetted)
  std::vector<double> opening_m;      // per cell: the network's, or with the anticipated response
  std::vector<double> mass_kg_per_m;  // per cell, rho max(w, 0) L
  int iterations = 0;
  int lagging_cells = 0;              // partly empty, at the cavitation pressure
  double max_reynolds = 0;            // rho |q| / mu over the connections
};

// Advances the cells from `mass_old` (kg per metre of thickness, per cell) over dt_s with the
// openings in `network`; `pressure_guess` starts Newton. Throws std::runtime_error naming the
// step and the residual when Newton does not converge, and on a non-finite pressure.
FlowStepResult cubic_law_step(const CrackNetwork& network, const FluidProperties& fluid,
                              const std::vector<double>& mass_old, const std::vector<double>& pressure_guess,
                              double injection_rate_m2_per_s, double dt_s, std::uint64_t step,
                              const OpeningResponse* response = nullptr);

}  // namespace hydrofrac::lubrication
