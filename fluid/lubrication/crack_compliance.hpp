#pragma once
// The solid's response a lubrication fluid anticipates in an implicit coupling iteration: a
// Robin-type interface condition (the "interface Jacobian" of the fluid–structure literature;
// Degroote et al., Comput. Struct. 87, 2009, §2; Gerardo-Giorda, Nobile & Vergara, SIAM J.
// Numer. Anal. 48, 2010).
//
// Why: under a serial-implicit scheme the fluid gets walls W_k = S(p_k) (the solid under the
// loads p_k) and answers loads. A nearly incompressible fluid answers the walls alone with
// p = F(W): dp/dW ~ K_f / w, so the fixed-point map p_k -> F(S(p_k)) has a gain r = K_f C / V
// far above 1 (DESIGN §11) and the quasi-Newton schemes need tens of iterations or stall
// (docs/lubrication.md). Here the fluid instead solves its own equations with the opening
//
//     w(p) = W_k + C (p - p_k),
//
// C an approximation of the solid's compliance dW/dp over the wetted cells. At the coupled
// fixed point p = p_k, so the answer is the same coupled solution whatever C is; C sets only
// how fast the iteration gets there: the error contracts by I - C^-1 C_solid, i.e. at once for
// the exact C and with any C that over-estimates the solid's compliance by less than a factor
// of two in every mode (safe: an over-estimate acts as under-relaxation).
//
// The C here: a straight traction-free crack in an infinite plane-strain solid of modulus E',
// discretised by constant displacement discontinuities, one per wetted cell (Crouch &
// Starfield, Boundary Element Methods in Solid Mechanics, 1983, §5.2): the normal traction at
// cell i's centre s_i from a unit opening of cell j on [a_j, b_j] is
//
//     A_ij = E' / (4 pi) (1 / (s_i - a_j) - 1 / (s_i - b_j)),     p = A w,   C = A^-1,
//
// with s the cells' centres projected on the line through them (their principal direction).
// It over-estimates the compliance of a finite, clamped FEM solid whose crack carries cohesive
// tractions at its tip (both stiffen it): the safe side. On a crack network that is not one
// straight crack (branches, kinks) it is cruder: the fixed point is the same, the iteration may
// need more steps.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fluid/lubrication/crack_network.hpp"

namespace hydrofrac::lubrication {

struct CrackCompliance {
  std::vector<std::uint32_t> elements;  // the wetted cells' element ids, in network order
  Eigen::MatrixXd compliance_m_per_pa;  // dw_i / dp_j over those cells, same order
  int off_line_cells = 0;               // anticipated alone (branches: see the .cpp)
};

// The straight-crack compliance of the wetted cells of `network`: the cells within 60 degrees of
// the line through them, with their projected lengths, coupled by the DD matrix; a cell off
// the line (a branch, or a parallel cell over the same stretch) alone, C_ii = pi L / E'.
// Throws std::invalid_argument for E' <= 0 or a network without wetted cells,
// std::runtime_error where the cells on the line still make the DD matrix singular.
CrackCompliance straight_crack_compliance(const CrackNetwork& network, double plane_modulus_pa);

// The DD traction matrix A (Pa per m of opening) of cells centred at s with lengths L on one
// line: exposed for tests (a uniform pressure opens the crack as the ellipse 4 p sqrt(a^2 - x^2) / E').
Eigen::MatrixXd displacement_discontinuity_matrix(const std::vector<double>& centre_m,
                                                  const std::vector<double>& length_m, double plane_modulus_pa);

}  // namespace hydrofrac::lubrication
