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
  EXPECT_LE(r.iterations, 3u);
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

// A 1 x 1 plate (8 x 8 squares) cut through at y = 0.5 by cohesive elements whose points carry
// a largest separation of 2e-5 m (past the peak), bottom clamped, top pulled (2e4 N) and sheared
// (1e4 N): the points unload along their secants.
std::unique_ptr<SolidModel> cut_cohesive_plate() {
  auto model = testing::make_model(structured_rectangle(0, 0, 1, 1, 8, 8));
  SolidModel& m = *model;
  for (int f = 0; f < m.topology().facet_count(); ++f) {
    const auto& nodes = m.topology().facets()[f].origin_nodes;
    if (std::abs(m.mesh().nodes[nodes[0]].y() - 0.5) < 1e-12 && std::abs(m.mesh().nodes[nodes[1]].y() - 0.5) < 1e-12)
      m.insert_interface(f);
  }
  for (InterfaceElement& ie : m.interfaces())
    for (CohesiveHistory& h : ie.history) h.max_normal_m = h.max_tangential_m = 2e-5;
  for (int i = 0; i < m.mesh().node_count(); ++i) {
    const Vec2& p = m.mesh().nodes[i];
    if (p.y() < 1e-12) m.fix(i, 0), m.fix(i, 1);
    if (p.y() > 1 - 1e-12) m.f_ext[2 * i] = 1e4 / 9, m.f_ext[2 * i + 1] = 2e4 / 9;
  }
  return model;
}

TEST(NewtonSolver, ANonSymmetricCohesiveTangentStillGetsTheExactNewtonStep) {
  // A plate cut across its middle by cohesive elements, pulled apart and sheared, with larger
  // separations in their history: every point unloads along its secants, whose normal part
  // depends on the slip and whose shear part on the opening one way only, so J is not
  // symmetric, and the problem nearly linear. SimplicialLDLT
  // reads one triangle and solved another system there (kgd_verification: |J du - r| / |r| up
  // to 6e-2, linear convergence); the solver checks each LDL^T solve and takes the pivoting LU
  // where it missed.
  auto model = cut_cohesive_plate();
  SolidModel& m = *model;
  ASSERT_EQ(m.interfaces().size(), 8u);
  // From rest the points start at the contact kink (Dn = 0): solve once, then change the load
  // and solve from that open state, on the secants alone.
  NewtonSolver newton(m);
  ASSERT_TRUE(newton.solve(1e-10).converged);
  m.f_ext *= 1.2;
  const std::uint64_t asymmetric_before = newton.statistics().asymmetric_solves;
  const RelaxationResult r = newton.solve(1e-10);
  ASSERT_TRUE(r.converged) << r.residual;
  for (const InterfaceElement& ie : m.interfaces())
    for (int q = 0; q < kInterfacePoints; ++q) {
      EXPECT_LT(ie.trial[q].max_normal_m, 2.0000001e-5) << "a point reloaded: the secant branch is not what is tested";
      EXPECT_GT(ie.history[q].max_normal_m, 0.0);
    }
  EXPECT_GT(newton.statistics().asymmetric_solves, asymmetric_before)
      << "J was symmetric: the test does not test the asymmetric solve";
  // Nearly linear (each secant depends on the other mode's separation): Newton with exact steps
  // converges in 3 iterations; with LDL^T's steps alone it took 17 (measured, the check off).
  EXPECT_LE(r.iterations, 3u);
}

NewtonSettings krylov() {
  NewtonSettings s;
  s.linear_solve = NewtonSettings::LinearSolve::krylov;
  return s;
}

TEST(NewtonSolver, KrylovGivesTheDirectSolveOnSneddon) {
  // The "krylov" linear solve: GMRES on J preconditioned by a kept factorisation, on the open
  // crack of the test above: the direct solve's answer.
  testing::SneddonCrack crack = testing::pressurised_crack(20);
  const Eigen::VectorXd direct = solve_linear_static(*crack.model);
  NewtonSolver newton(*crack.model, krylov());
  ASSERT_TRUE(newton.solve(1e-10).converged);
  // GMRES stops at 1e-6 of |r| per step; the second Newton step takes the rest: 1e-9 as above.
  EXPECT_LT((crack.model->u - direct).norm(), 1e-9 * direct.norm());
  // At rest the faces touch, so the first preconditioner holds their contact penalty; once they
  // have opened it is far from J (GMRES takes more than refresh_after products) and is
  // refactorised once: two factorisations, against one per iteration for "direct".
  EXPECT_LE(newton.statistics().factorizations, 2u);
}

// The asymmetric cohesive plate of the test above, loaded step by step: `steps` solves with
// the load growing 2 % each, from the same opened state.
struct SteppedPlate {
  std::unique_ptr<SolidModel> model;
  std::vector<Eigen::VectorXd> states;
  NewtonStatistics stats;
  std::uint64_t iterations = 0;
  std::vector<std::uint64_t> factorizations;  // all kinds, after each step
};

SteppedPlate stepped_cohesive_plate(const NewtonSettings& settings, int steps) {
  SteppedPlate out;
  out.model = cut_cohesive_plate();
  SolidModel& m = *out.model;
  NewtonSolver newton(m, settings);
  for (int k = 0; k < steps; ++k) {
    const RelaxationResult r = newton.solve(1e-10);
    EXPECT_TRUE(r.converged) << "step " << k << ": " << r.residual;
    out.iterations += r.iterations;
    m.commit();
    out.states.push_back(m.u);
    out.factorizations.push_back(newton.statistics().factorizations + newton.statistics().pivoted_factorizations);
    m.f_ext *= 1.02;
  }
  out.stats = newton.statistics();
  return out;
}

TEST(NewtonSolver, KrylovKeepsItsFactorisationAcrossLoadStepsAndGivesTheDirectStates) {
  // J is not symmetric and changes with the state (secants); "direct" factorises it at every
  // iteration, "krylov" only while it must find out whether J is definite — in the first solve,
  // on a new topology and from rest at the contact kink, where steps need the line search
  // (measured: 4) — and from then on keeps its factorisation (GMRES takes J's change), with the
  // same equilibria.
  NewtonSettings direct_settings;
  const SteppedPlate direct = stepped_cohesive_plate(direct_settings, 8);
  const SteppedPlate kept = stepped_cohesive_plate(krylov(), 8);
  ASSERT_EQ(direct.states.size(), kept.states.size());
  for (std::size_t k = 0; k < direct.states.size(); ++k)
    // Both converge to a relative residual of 1e-10; u follows within the condition number
    // (the cohesive secants against the bulk, ~1e2 here): 1e-8. Measured 1.2e-13 .. 5.7e-13
    // (each solve ends well below its tolerance).
    EXPECT_LT((direct.states[k] - kept.states[k]).norm(), 1e-8 * direct.states[k].norm()) << "step " << k;
  EXPECT_GE(direct.stats.factorizations + direct.stats.pivoted_factorizations, direct.iterations);
  const std::size_t steps = kept.factorizations.size();
  EXPECT_EQ(kept.factorizations[steps - 1], kept.factorizations[0]) << "factorised after the first step";
  EXPECT_GE(direct.factorizations[steps - 1] - direct.factorizations[0], steps - 1) << "direct: one per step at least";
  // The steps are Newton's (J solved to 1e-6): at most one iteration more per load step.
  EXPECT_LE(kept.iterations, direct.iterations + 8);
  EXPECT_GT(kept.stats.krylov_iterations, kept.stats.krylov_solves) << "P was J: the test does not test GMRES";
}

}  // namespace
}  // namespace hydrofrac::solid
