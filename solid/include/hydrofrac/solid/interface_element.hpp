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

// The history under which the law's branch at each Gauss point is the one a further opening
// follows, for a tangent (Newton): a point at (or past) its largest separation is on the
// loading surface, so its history is cleared to the penalty floor and both sides of a
// difference lie on the softening curve; a point inside it (unloading) keeps its history. A
// tangent straddling the kink instead averages the softening and unloading slopes, a
// direction that reduces neither side's residual (docs/solid.md, "the Newton stall").
std::array<CohesiveHistory, kInterfacePoints> loading_history(const InterfaceGeometry& g,
                                                             const std::array<Vec2, 4>& displacement,
                                                             const std::array<CohesiveHistory, kInterfacePoints>& history);

// Separations (Dn, Dt) at the element's mid point.
Eigen::Vector2d mid_separation(const InterfaceGeometry& g, const std::array<Vec2, 4>& displacement);

}  // namespace hydrofrac::solid
