#include "support/sneddon_crack.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid::testing {

SneddonCrack pressurised_crack(int cells_per_half_length) {
  constexpr double a = kSneddonHalfLength, L = kSneddonDomain * kSneddonHalfLength;
  const double h = a / cells_per_half_length;
  const auto xs = graded_coordinates(-L, L, -2 * a, 2 * a, h, 1.15);
  const auto ys = graded_coordinates(-L, L, -a, a, h, 1.15);
  SneddonCrack c;
  c.model = make_model(structured_grid(xs, ys));
  SolidModel& m = *c.model;
  const Mesh& mesh = m.mesh();
  const std::size_t nx = xs.size();
  const auto j0 = std::find_if(ys.begin(), ys.end(), [](double y) { return std::abs(y) < 1e-12; }) - ys.begin();
  if (j0 == static_cast<long>(ys.size())) throw std::logic_error("the graded grid has no line at y = 0");
  for (std::size_t i = 0; i + 1 < nx; ++i) {
    if (xs[i] < -a - 1e-12 || xs[i + 1] > a + 1e-12) continue;
    const int f = m.topology().find_facet(static_cast<int>(j0 * nx + i), static_cast<int>(j0 * nx + i + 1));
    if (f < 0) throw std::logic_error("no facet on the crack line");
    c.interfaces.push_back(m.insert_open_crack(f));
  }
  for (int i : c.interfaces) m.interfaces()[i].pressure_pa = kSneddonPressure;
  for (int n = 0; n < mesh.node_count(); ++n) {
    const Vec2& p = mesh.nodes[n];
    if (std::abs(std::abs(p.x()) - L) < 1e-12 || std::abs(std::abs(p.y()) - L) < 1e-12) {
      m.fix(n, 0);
      m.fix(n, 1);
    }
  }
  return c;
}

double sneddon_opening_error(const SneddonCrack& c, double x_max) {
  constexpr double a = kSneddonHalfLength, p = kSneddonPressure;
  const SolidModel& m = *c.model;
  const double e_prime = rock().plane_modulus_pa(PlaneModel::Strain);
  const double w0 = 4 * p * a / e_prime;
  double worst = 0;
  for (int i : c.interfaces) {
    const InterfaceNodes n = m.interface_nodes(i);
    for (int k : {0, 1}) {
      const double x = m.mesh().nodes[n.face0[k]].x();
      if (std::abs(x) > x_max + 1e-12) continue;
      // face 0 is the lower face when its nodes run in +x (normal -y); opening is |w|
      const double w = m.u[2 * n.face1[k] + 1] - m.u[2 * n.face0[k] + 1];
      const double exact = 4 * p * std::sqrt(std::max(0.0, a * a - x * x)) / e_prime;
      worst = std::max(worst, std::abs(std::abs(w) - exact) / w0);
    }
  }
  return worst;
}

}  // namespace hydrofrac::solid::testing
