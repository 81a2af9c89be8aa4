// The initial (in-situ) stress (SolidSettings::initial_stress_pa): self-equilibrated in an
// intact clamped body, the traction s0 n on a crack's faces, so that Sneddon's crack under a
// confining stress opens exactly as under the net pressure (superposition: the model is
// linear there), and the insertion check sees the total stress.
#include <gtest/gtest.h>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"
#include "support/sneddon_crack.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

const Eigen::Vector3d kS0(-1.0e6, -2.0e6, 3.0e5);  // sxx, syy, sxy [Pa], tension positive

TEST(InitialStress, IsSelfEquilibratedInAClampedIntactBody) {
  Mesh mesh = structured_rectangle(0, 0, 2, 1, 16, 8);
  testing::perturb_interior(mesh, 0, 0, 2, 1, 1.0 / 8, 0.2);
  auto model = testing::make_model(std::move(mesh));
  for (int i = 0; i < model->mesh().node_count(); ++i) {
    const Vec2 p = model->mesh().nodes[i];
    if (p.x() < 1e-12 || p.x() > 2 - 1e-12 || p.y() < 1e-12 || p.y() > 1 - 1e-12) model->fix(i, 0), model->fix(i, 1);
  }
  model->set_initial_stress_pa(kS0);
  Forces f;
  model->evaluate(Eigen::VectorXd::Zero(model->dofs()), f);
  // Each interior node's triangles' shares A B^T s0 sum to zero, to the round-off of adding six
  // terms of ~|s0| h = 2.9e5 N/m (a few 1e-16 of it): measured 8.7e-11 N/m, held to 1e-14 of
  // |s0| h (2.9e-9 N/m); the displacement it drives, measured 1.2e-20 m, to 1e-18 m.
  EXPECT_LT(f.residual.lpNorm<Eigen::Infinity>(), 1e-14 * kS0.norm() * (1.0 / 8));
  EXPECT_LT(solve_linear_static(*model).lpNorm<Eigen::Infinity>(), 1e-18);
  EXPECT_EQ(model->stress(0), kS0);
}

TEST(InitialStress, AConfiningStressOpensSneddonsCrackAsTheNetPressure) {
  // The crack along y = 0 under p = 1 MPa; confined by syy = -0.4 MPa (and sxx = -0.7 MPa,
  // along the faces, which they do not feel) it must open as under p - 0.4 MPa = 0.6 p: u_y of
  // every crack node 0.6 of the unconfined one, to round-off (the model is linear here).
  testing::SneddonCrack free = testing::pressurised_crack(10), confined = testing::pressurised_crack(10);
  confined.model->set_initial_stress_pa(Eigen::Vector3d(-0.7e6, -0.4e6, 0.0));
  const Eigen::VectorXd u_free = solve_linear_static(*free.model);
  const Eigen::VectorXd u_confined = solve_linear_static(*confined.model);
  double largest = 0, worst = 0;
  for (int i : free.interfaces) {
    const InterfaceNodes n = free.model->interface_nodes(i);
    for (int node : {n.face0[0], n.face0[1], n.face1[0], n.face1[1]}) {
      largest = std::max(largest, std::abs(u_free[2 * node + 1]));
      worst = std::max(worst, std::abs(u_confined[2 * node + 1] - 0.6 * u_free[2 * node + 1]));
    }
  }
  ASSERT_GT(largest, 0);
  // Measured 6.4e-16 of the largest opening: the linear solve's round-off; held to 1e-12.
  EXPECT_LT(worst, 1e-12 * largest) << "the faces' opening is not that of the net pressure";
  // And so Sneddon's profile at the net pressure, within the 5 % that h = a/10 allows
  // (sneddon_test.cpp: 4.8 % measured over |x| <= a/2 without confinement).
  confined.model->u = u_confined / 0.6;
  EXPECT_LT(testing::sneddon_opening_error(confined, 0.5 * testing::kSneddonHalfLength), 0.05);
}

TEST(InitialStress, TheInsertionCheckSeesTheTotalStress) {
  // A tension s0 at the strength on an intact, unloaded body: every facet's traction is s0's.
  auto model = testing::make_model(structured_rectangle(0, 0, 1, 1, 4, 4));
  model->set_initial_stress_pa(kS0);
  for (int f = 0; f < model->topology().facet_count(); ++f) {
    const auto& o = model->topology().facets()[f].origin_nodes;
    const InterfaceGeometry g = InterfaceGeometry::from_nodes(model->mesh().nodes[o[0]], model->mesh().nodes[o[1]]);
    Eigen::Matrix2d sigma;
    sigma << kS0[0], kS0[2], kS0[2], kS0[1];
    const Vec2 t = sigma * g.normal;
    EXPECT_NEAR(model->facet_traction(f)[0], g.normal.dot(t), 1e-6) << f;
    EXPECT_NEAR(model->facet_traction(f)[1], g.tangent.dot(t), 1e-6) << f;
  }
}

}  // namespace
}  // namespace hydrofrac::solid
