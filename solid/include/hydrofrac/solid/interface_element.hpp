#pragma once
// Geometry and forces of a 4-node interface (cohesive) element on a cracked facet (paper
// fig. 1, eq. 8). Nodes: face 0 (a0, b0) and face 1 (a1, b1), in face 0's order; the normal n
// points from face 0 to face 1, the tangent s runs from a to b. Separation at a point:
// D = x_face1 - x_face0, Dn = D.n (opening > 0), Dt = D.s. Reference geometry (small strains).
#include <Eigen/Core>
#include <array>

#include "hydrofrac/solid/cohesive_law.hpp"
#include "hydrofrac/solid/mesh.hpp"

namespace hydrofrac::solid {

struct InterfaceGeometry {
  Vec2 normal, tangent;
  double length_m = 0;
  static InterfaceGeometry from_nodes(const Vec2& a, const Vec2& b);
};

// Two Gauss points along the facet (xi = -+1/sqrt3, weights 1): eq. 8 integrated exactly for a
// linear separation field with a linear traction.
inline constexpr int kInterfacePoints = 2;

struct InterfaceNodes {
  std::array<int, 2> face0, face1;  // (a, b) on each face
};

struct InterfaceResult {
  // Forces on (a0, b0, a1, b1), 2 components each.
  Eigen::Matrix<double, 8, 1> nodal_force;
  std::array<CohesiveState, kInterfacePoints> points;
  double max_stiffness_pa_per_m = 0;
};

// Cohesive nodal forces (eq. 8): f = integral of N^T (Tn n + Tt s) ds, pulling the faces
// together; face 0 gets +N T, face 1 -N T.
InterfaceResult cohesive_forces(const InterfaceGeometry& g, const std::array<Vec2, 4>& displacement,
                                const CohesiveLaw& law, const std::array<CohesiveHistory, kInterfacePoints>& history);

// The branch a tangent differentiates at each Gauss point (Newton). A point inside its
// largest separation is unloading, and keeps its history. A point on it (at a state just
// accepted, or opening past it) is at the kink between softening and unloading: by default
// it is taken as loading — its history cleared to the penalty floor, so both sides of a
// difference lie on the softening curve — and as unloading where `unloading[q]` says so (its
// largest separation moved just past the point: the unloading secant on both sides). A
// tangent straddling the kink instead averages the two slopes, a direction that reduces
// neither side's residual (docs/solid.md, "the Newton stall").
using PointFlags = std::array<bool, kInterfacePoints>;
std::array<CohesiveHistory, kInterfacePoints> loading_history(const InterfaceGeometry& g,
                                                             const std::array<Vec2, 4>& displacement,
                                                             const std::array<CohesiveHistory, kInterfacePoints>& history,
                                                             const PointFlags& unloading = {});
// Which Gauss points sit at the kink, on their largest separation (normal or tangential).
PointFlags on_loading_surface(const InterfaceGeometry& g, const std::array<Vec2, 4>& displacement,
                              const std::array<CohesiveHistory, kInterfacePoints>& history);
// Normal separations at the Gauss points (linear in the displacements: applied to an
// increment, the points' opening rates along it).
std::array<double, kInterfacePoints> point_normal_separations(const InterfaceGeometry& g,
                                                              const std::array<Vec2, 4>& displacement);

// Separations (Dn, Dt) at the element's mid point.
Eigen::Vector2d mid_separation(const InterfaceGeometry& g, const std::array<Vec2, 4>& displacement);

}  // namespace hydrofrac::solid
