#include "hydrofrac/solid/interface_element.hpp"

#include <cmath>

namespace hydrofrac::solid {

InterfaceGeometry InterfaceGeometry::from_nodes(const Vec2& a, const Vec2& b) {
  InterfaceGeometry g;
  const Vec2 d = b - a;
  g.length_m = d.norm();
  g.tangent = d / g.length_m;
  g.normal = Vec2(g.tangent.y(), -g.tangent.x());  // to the right of a -> b (PHYSICS §2)
  return g;
}

namespace {
// Separation vector at local coordinate xi in [-1, 1].
Vec2 separation(const std::array<Vec2, 4>& u, double xi) {
  const double na = 0.5 * (1 - xi), nb = 0.5 * (1 + xi);
  return na * (u[2] - u[0]) + nb * (u[3] - u[1]);
}
}  // namespace

Eigen::Vector2d mid_separation(const InterfaceGeometry& g, const std::array<Vec2, 4>& u) {
  const Vec2 d = separation(u, 0.0);
  return {d.dot(g.normal), d.dot(g.tangent)};
}

std::array<CohesiveHistory, kInterfacePoints> loading_history(const InterfaceGeometry& g, const std::array<Vec2, 4>& u,
                                                             const std::array<CohesiveHistory, kInterfacePoints>& history) {
  static const double xi[kInterfacePoints] = {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)};
  // At a state just accepted the loading points sit exactly on their maxima; the margin keeps
  // them there against the round-off of recomputing the separation.
  constexpr double kOnSurface = 1e-9;
  std::array<CohesiveHistory, kInterfacePoints> h = history;
  for (int q = 0; q < kInterfacePoints; ++q) {
    const Vec2 d = separation(u, xi[q]);
    if (d.dot(g.normal) >= h[q].max_normal_m * (1 - kOnSurface)) h[q].max_normal_m = 0;
    if (std::abs(d.dot(g.tangent)) >= h[q].max_tangential_m * (1 - kOnSurface)) h[q].max_tangential_m = 0;
  }
  return h;
}

InterfaceResult cohesive_forces(const InterfaceGeometry& g, const std::array<Vec2, 4>& u, const CohesiveLaw& law,
                                const std::array<CohesiveHistory, kInterfacePoints>& history) {
  InterfaceResult r;
  r.nodal_force.setZero();
  static const double xi[kInterfacePoints] = {-1.0 / std::sqrt(3.0), 1.0 / std::sqrt(3.0)};
  const double jacobian = 0.5 * g.length_m;  // ds = L/2 dxi, Gauss weights 1
  for (int q = 0; q < kInterfacePoints; ++q) {
    const Vec2 d = separation(u, xi[q]);
    const CohesiveState st = law.evaluate(d.dot(g.normal), d.dot(g.tangent), history[q]);
    r.points[q] = st;
    r.max_stiffness_pa_per_m =
        std::max({r.max_stiffness_pa_per_m, st.normal_stiffness_pa_per_m, st.tangential_stiffness_pa_per_m});
    const Vec2 t = st.normal_pa * g.normal + st.tangential_pa * g.tangent;
    const double na = 0.5 * (1 - xi[q]), nb = 0.5 * (1 + xi[q]);
    r.nodal_force.segment<2>(0) += na * jacobian * t;  // a0
    r.nodal_force.segment<2>(2) += nb * jacobian * t;  // b0
    r.nodal_force.segment<2>(4) -= na * jacobian * t;  // a1
    r.nodal_force.segment<2>(6) -= nb * jacobian * t;  // b1
  }
  return r;
}

}  // namespace hydrofrac::solid
