#include "hydrofrac/solid/t3_element.hpp"

namespace hydrofrac::solid {

T3 T3::from_nodes(const Vec2& a, const Vec2& b, const Vec2& c) {
  T3 e;
  const double x1 = a.x(), y1 = a.y(), x2 = b.x(), y2 = b.y(), x3 = c.x(), y3 = c.y();
  const double two_a = (x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1);
  e.area_m2 = 0.5 * two_a;
  // Shape function gradients: dN_i/dx = (y_j - y_k) / 2A, dN_i/dy = (x_k - x_j) / 2A.
  const double bx[3] = {y2 - y3, y3 - y1, y1 - y2};
  const double by[3] = {x3 - x2, x1 - x3, x2 - x1};
  e.B.setZero();
  for (int i = 0; i < 3; ++i) {
    e.B(0, 2 * i) = bx[i] / two_a;
    e.B(1, 2 * i + 1) = by[i] / two_a;
    e.B(2, 2 * i) = by[i] / two_a;
    e.B(2, 2 * i + 1) = bx[i] / two_a;
  }
  return e;
}

}  // namespace hydrofrac::solid
