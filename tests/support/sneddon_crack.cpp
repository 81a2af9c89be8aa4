#include "support/sneddon_crack.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "hydrofrac/solid/thinned_grid.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid::testing {

SneddonCrack pressurised_crack(int cells_per_half_length, SneddonMesh mesh_kind) {
  constexpr double a = kSneddonHalfLength, L = kSneddonDomain * kSneddonHalfLength;
  const double h = a / cells_per_half_length;
  const auto xs = graded_coordinates(-L, L, -2 * a, 2 * a, h, 1.15);
  const auto ys = graded_coordinates(-L, L, -a, a, h, 1.15);
  if (std::abs(ys[nearest_line(ys, 0.0)]) > 1e-12) throw std::logic_error("the graded grid has no line at y = 0");
  SneddonCrack c;
  c.model = make_model(mesh_kind == SneddonMesh::Structured
                           ? structured_grid(xs, ys)
                           : thinned_grid(xs, ys, nearest_line(ys, -a), nearest_line(ys, a), nearest_line(xs, 0.0)));
  SolidModel& m = *c.model;
  const Mesh& mesh = m.mesh();
  // The crack line's nodes, by x (every x-line crosses y = 0 inside the fine rows).
  std::vector<std::pair<double, int>> on_line;
  for (int n = 0; n < mesh.node_count(); ++n)
    if (std::abs(mesh.nodes[n].y()) < 1e-12 && std::abs(mesh.nodes[n].x()) <= a + 1e-12) on_line.emplace_back(mesh.nodes[n].x(), n);
  std::sort(on_line.begin(), on_line.end());
  for (std::size_t i = 0; i + 1 < on_line.size(); ++i) {
    const int f = m.topology().find_facet(on_line[i].second, on_line[i + 1].second);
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
