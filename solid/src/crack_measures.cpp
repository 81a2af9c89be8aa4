#include "hydrofrac/solid/crack_measures.hpp"

#include <algorithm>
#include <utility>

namespace hydrofrac::solid {

double opening_level_span(const SolidModel& model, const std::vector<int>& interfaces, const Vec2& centre,
                          const Vec2& axis, double level_m) {
  double reach[2] = {0, 0};  // ahead of the centre (+axis), behind it (-axis)
  for (int i : interfaces) {
    const InterfaceElement& ie = model.interfaces()[i];
    const InterfaceNodes n = model.interface_nodes(i);
    std::pair<double, double> end[2];  // (s, opening) at the facet's ends a, b
    for (int k = 0; k < 2; ++k) {
      const Vec2 jump(model.u[2 * n.face1[k]] - model.u[2 * n.face0[k]], model.u[2 * n.face1[k] + 1] - model.u[2 * n.face0[k] + 1]);
      end[k] = {(model.mesh().nodes[n.face0[k]] - centre).dot(axis), jump.dot(ie.geometry.normal)};
    }
    for (int side = 0; side < 2; ++side) {
      const double sign = side == 0 ? 1.0 : -1.0;
      auto [inner, outer] = std::make_pair(end[0], end[1]);
      if (sign * inner.first > sign * outer.first) std::swap(inner, outer);
      const double r_in = sign * inner.first, r_out = sign * outer.first;
      if (r_out <= 0) continue;  // the facet lies on the other side
      double r = -1;
      if (outer.second >= level_m) r = r_out;  // the level is reached at the outer end (or beyond)
      else if (inner.second >= level_m)
        r = r_in + (inner.second - level_m) / (inner.second - outer.second) * (r_out - r_in);
      reach[side] = std::max(reach[side], r);
    }
  }
  return reach[0] + reach[1];
}

}  // namespace hydrofrac::solid
