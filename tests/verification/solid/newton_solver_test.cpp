// The quasi-static Newton solver (solid.solver = "newton"): on a linear problem it is the
// direct sparse solve, and on Sneddon's crack the analytic opening. Through insertion and
// softening (the modified tangent): tests/unit/solid/solid_participant_test.cpp.
#include "hydrofrac/solid/newton_solver.hpp"

#include <gtest/gtest.h>

#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"
#include "support/sneddon_crack.hpp"
#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

std::unique_ptr<SolidModel> loaded_plate(int nx, int ny) {
  Mesh mesh = structured_rectangle(0, 0, 2, 1, nx, ny);
  testing::perturb_interior(mesh, 0, 0, 2, 1, 1.0 / ny, 0.2);
  auto model = testing::make_model(std::move(mesh));
  const Mesh& m = model->mesh();
  for (int i = 0; i < m.node_count(); ++i) {
    if (m.nodes[i].x() < 1e-12) model->fix(i, 0), model->fix(i, 1);
    if (m.nodes[i].x() > 2 - 1e-12) {
      model->f_ext[2 * i] = 1e5 / (ny + 1);
      model->f_ext[2 * i + 1] = -3e4 / (ny + 1);
    }
  }
  return model;
}

TEST(NewtonSolver, IsTheDirectSolveOnALinearProblem) {
  auto model = loaded_plate(16, 8);
  const Eigen::VectorXd exact = solve_linear_static(*model);
  NewtonSolver newton(*model);
  const RelaxationResult r = newton.solve(1e-12);
  ASSERT_TRUE(r.converged) << r.residual;
  // One Newton step is the linear solve; 1e-10 leaves room for a second step's round-off.
  EXPECT_LE(r.iterations, 2u);
  EXPECT_LT((model->u - exact).norm(), 1e-10 * exact.norm());
}

TEST(NewtonSolver, SneddonOpeningMatchesTheAnalyticSolution) {
  // 20 elements per half-length, an open (cohesionless) crack: the direct solve's opening
  // error over |x| <= a/2 is 2.4 % (tests/verification/solid/sneddon_test.cpp); Newton solves
  // the same equations, so it must give the same displacements to round-off, and the bound.
  testing::SneddonCrack crack = testing::pressurised_crack(20);
  const Eigen::VectorXd direct = solve_linear_static(*crack.model);
  NewtonSolver newton(*crack.model);
  ASSERT_TRUE(newton.solve(1e-10).converged);
  EXPECT_LT((crack.model->u - direct).norm(), 1e-9 * direct.norm());
  EXPECT_LT(testing::sneddon_opening_error(crack, 0.5 * testing::kSneddonHalfLength), 0.03);
}

}  // namespace
}  // namespace hydrofrac::solid
