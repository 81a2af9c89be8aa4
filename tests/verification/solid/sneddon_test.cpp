// Sneddon's pressurised crack (PHYSICS §4): a pre-inserted, cohesionless crack of half-length a
// under uniform pressure p opens as w(x) = 4 p sqrt(a^2 - x^2) / E'. Checked by the direct
// solve on graded meshes, with the error falling under refinement, and once through dynamic
// relaxation on the coarsest mesh.
#include <gtest/gtest.h>

#include <cmath>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

constexpr double kA = 0.1;       // half-length [m]
constexpr double kP = 1e6;       // pressure [Pa]
constexpr double kDomain = 20;   // half-width of the square domain in crack half-lengths

struct Crack {
  std::unique_ptr<SolidModel> model;
  std::vector<int> interfaces;
};

// Square of half-width 20 a, clamped outside, graded from h at the crack to coarse cells.
Crack pressurised_crack(int cells_per_half_length) {
  const double h = kA / cells_per_half_length;
  const auto xs = graded_coordinates(-kDomain * kA, kDomain * kA, -2 * kA, 2 * kA, h, 1.15);
  const auto ys = graded_coordinates(-kDomain * kA, kDomain * kA, -kA, kA, h, 1.15);
  Crack c;
  c.model = testing::make_model(structured_grid(xs, ys));
  SolidModel& m = *c.model;
  const Mesh& mesh = m.mesh();
  const std::size_t nx = xs.size();
  const auto j0 = std::find_if(ys.begin(), ys.end(), [](double y) { return std::abs(y) < 1e-12; }) - ys.begin();
  if (j0 == static_cast<long>(ys.size())) throw std::logic_error("the graded grid has no line at y = 0");
  for (std::size_t i = 0; i + 1 < nx; ++i) {
    if (xs[i] < -kA - 1e-12 || xs[i + 1] > kA + 1e-12) continue;
    const int f = m.topology().find_facet(static_cast<int>(j0 * nx + i), static_cast<int>(j0 * nx + i + 1));
    if (f < 0) throw std::logic_error("no facet on the crack line");
    c.interfaces.push_back(m.insert_open_crack(f));
  }
  for (int i : c.interfaces) m.interfaces()[i].pressure_pa = kP;
  for (int n = 0; n < mesh.node_count(); ++n) {
    const Vec2& p = mesh.nodes[n];
    if (std::abs(std::abs(p.x()) - kDomain * kA) < 1e-12 || std::abs(std::abs(p.y()) - kDomain * kA) < 1e-12) {
      m.fix(n, 0);
      m.fix(n, 1);
    }
  }
  return c;
}

// Largest |w - w_exact| over the crack nodes with |x| <= x_max, relative to the exact centre
// opening.
double opening_error(const Crack& c, double x_max = kA) {
  const SolidModel& m = *c.model;
  const double e_prime = testing::rock().plane_modulus_pa(PlaneModel::Strain);
  const double w0 = 4 * kP * kA / e_prime;
  double worst = 0;
  for (int i : c.interfaces) {
    const InterfaceNodes n = m.interface_nodes(i);
    for (int k : {0, 1}) {
      const double x = m.mesh().nodes[n.face0[k]].x();
      const double w = m.u[2 * n.face1[k] + 1] - m.u[2 * n.face0[k] + 1];
      // face 0 is the lower face when its nodes run in +x (normal -y); opening is |w|
      if (std::abs(x) > x_max + 1e-12) continue;
      const double exact = 4 * kP * std::sqrt(std::max(0.0, kA * kA - x * x)) / e_prime;
      worst = std::max(worst, std::abs(std::abs(w) - exact) / w0);
    }
  }
  return worst;
}

TEST(Sneddon, OpeningProfileConvergesUnderRefinement) {
  // Linear triangles are too stiff next to the crack-tip singularity, so the opening converges
  // about linearly in h (the compliance error goes with the squared energy-norm error, which is
  // O(h^1/2) for a sqrt singularity under uniform refinement). Measured, relative to w(0):
  //   h = a/5: centre 9.0 %,   |x| <= a/2: 10.3 %
  //   h = a/10:       3.9 %,                4.8 %
  //   h = a/20:       2.2 %,                2.4 %
  // The clamped boundary at 20 a adds O((1/20)^2) = 0.25 %. Asserted: the error falls at an
  // observed order of at least 0.7 per halving, and is below 3 % at h = a/20.
  std::vector<double> centre, inner;
  for (int cells : {5, 10, 20}) {
    Crack c = pressurised_crack(cells);
    c.model->u = solve_linear_static(*c.model);
    centre.push_back(opening_error(c, 0.0));
    inner.push_back(opening_error(c, 0.5 * kA));
  }
  for (std::size_t k = 1; k < centre.size(); ++k) {
    EXPECT_GT(std::log2(centre[k - 1] / centre[k]), 0.7) << "centre, refinement " << k;
    EXPECT_GT(std::log2(inner[k - 1] / inner[k]), 0.7) << "|x| <= a/2, refinement " << k;
  }
  EXPECT_LT(centre.back(), 0.03) << centre[0] << " " << centre[1] << " " << centre[2];
  EXPECT_LT(inner.back(), 0.03) << inner[0] << " " << inner[1] << " " << inner[2];
}

TEST(Sneddon, DynamicRelaxationReachesTheSameOpening) {
  Crack c = pressurised_crack(5);
  const Eigen::VectorXd direct = solve_linear_static(*c.model);
  RelaxationSettings s;
  s.tolerance = 1e-6;
  DynamicRelaxation dr(*c.model, s);
  const RelaxationResult r = dr.run_until_converged(500000);
  ASSERT_TRUE(r.converged) << r.residual << " after " << r.iterations;
  EXPECT_LT((c.model->u - direct).norm() / direct.norm(), 1e-4) << r.iterations << " iterations";
}

}  // namespace
}  // namespace hydrofrac::solid
