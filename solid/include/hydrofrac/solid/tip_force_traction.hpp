#pragma once
// A facet traction read from the nodal forces at a crack tip instead of from the triangles'
// constant stresses, which lag the tip (docs/solid.md, "How far the facet criterion lags the
// tip"; the KGD-accuracy issue). For a facet f from the crack's tip node n to a node off the
// crack, the fan of n splits along f and the cracked facet behind it into two wedges. The
// wedge S on f's first side is a free body at n: its triangles' internal forces there balance
// the loads on its two cut edges at n — the interface behind (cohesive traction and fluid
// pressure on S's face) and the traction the other side transmits across f:
//
//   T_f(n) = f_int,S(n) - f_interface,S(n),    t ~ T_f(n) / (|f| / 2)
//
// the traction of f weighted towards the tip (for a linear t, (2 t_n + t_far) / 3). Out of
// equilibrium (dynamic relaxation between windows) the tip node moves as one point, m_n a =
// r_n, and S carries its mass's share: T_f(n) += (m_S / m_n) r_n. Facets away
// from a tip, or at a node where more than one crack meets, keep the facet average.
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "hydrofrac/solid/solid_model.hpp"

namespace hydrofrac::solid {

// (sigma_n, tau) per facet of the model, on the facet's own normal and tangent; with `only`,
// computed for those facets alone (the others' entries are zero).
std::vector<Eigen::Vector2d> tip_force_tractions(const SolidModel& model, const std::vector<int>* only = nullptr);

// The force across `facet` on the tip wedge of its triangle `side` (0 or 1), with the share of
// the tip node's out-of-balance force that the wedge's mass carries (below); nullopt where the
// facet does not start at a crack tip. The two sides' forces are equal and opposite in any
// state, in equilibrium or not.
std::optional<Vec2> tip_force_on_wedge(const SolidModel& model, int facet, int side);

}  // namespace hydrofrac::solid
