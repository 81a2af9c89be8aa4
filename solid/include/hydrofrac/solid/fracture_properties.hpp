#pragma once
// Fracture properties of one facet (paper eqs. 3-7): strengths, fracture energies and PPR
// shape exponents. Per facet, so that discontinuities, inclusion boundaries and mineral
// contacts carry their own values (DESIGN §5).
#include <string>

namespace hydrofrac::solid {

struct FractureProperties {
  double sigma_max_pa = 1e6;   // normal cohesive strength
  double tau_max_pa = 1e6;     // tangential cohesive strength
  double phi_n_j_per_m2 = 20;  // mode I fracture energy
  double phi_t_j_per_m2 = 20;  // mode II fracture energy
  double alpha = 2;            // normal shape exponent (2 = linear softening)
  double beta = 2;             // tangential shape exponent

  // Throws std::invalid_argument naming the first impossible value (non-positive strength or
  // energy; alpha or beta below 2, which makes the tangent unbounded: PHYSICS §5 trap 1).
  void validate(const std::string& where) const;

  // Final crack opening widths, eq. 7: dn = alpha phi_n / sigma_max, dt = beta phi_t / tau_max.
  double normal_final_width_m() const { return alpha * phi_n_j_per_m2 / sigma_max_pa; }
  double tangential_final_width_m() const { return beta * phi_t_j_per_m2 / tau_max_pa; }
};

}  // namespace hydrofrac::solid
