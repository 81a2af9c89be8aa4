// Dynamic relaxation: its equilibrium equals a direct sparse solve of the same linear system,
// both damping modes converge, and a step above the stable one is refused with both numbers.
#include "hydrofrac/solid/dynamic_relaxation.hpp"
#include "hydrofrac/solid/linear_static_solve.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <cstring>
#include <omp.h>
#include <sstream>

#include "support/solid_fixtures.hpp"

namespace hydrofrac::solid {
namespace {

using testing::make_model;

// A 2 m x 1 m plate clamped on the left, pulled and sheared on the right edge.
std::unique_ptr<SolidModel> loaded_plate(int nx, int ny) {
  Mesh mesh = structured_rectangle(0, 0, 2, 1, nx, ny);
  testing::perturb_interior(mesh, 0, 0, 2, 1, 1.0 / ny, 0.2);
  auto model = make_model(std::move(mesh));
  const Mesh& m = model->mesh();
  for (int i = 0; i < m.node_count(); ++i) {
    if (m.nodes[i].x() < 1e-12) {
      model->fix(i, 0);
      model->fix(i, 1);
    }
    if (m.nodes[i].x() > 2 - 1e-12) {
      model->f_ext[2 * i] = 1e5 / (ny + 1);
      model->f_ext[2 * i + 1] = -3e4 / (ny + 1);
    }
  }
  return model;
}

class DrAgainstDirect : public ::testing::TestWithParam<Damping> {};

TEST_P(DrAgainstDirect, EquilibriumMatchesTheSparseSolveWithinTheTolerance) {
  auto model = loaded_plate(16, 8);
  const Eigen::VectorXd exact = solve_linear_static(*model);
  RelaxationSettings s;
  s.damping = GetParam();
  s.tolerance = 1e-7;
  DynamicRelaxation dr(*model, s);
  const RelaxationResult r = dr.run_until_converged(200000);
  ASSERT_TRUE(r.converged) << "residual " << r.residual << " after " << r.iterations;
  // The displacement error is K^-1 r; with the residual left mostly in the lowest mode it is
  // about residual x ||u|| (the lowest mode's share of the load is O(1) for this plate). Allow
  // 10x the DR tolerance.
  const double error = (model->u - exact).norm() / exact.norm();
  EXPECT_LT(error, 10 * s.tolerance) << "iterations " << r.iterations;
  RecordProperty("iterations", static_cast<int>(r.iterations));
}

INSTANTIATE_TEST_SUITE_P(BothDampings, DrAgainstDirect, ::testing::Values(Damping::Fixed, Damping::Adaptive));

TEST(DynamicRelaxation, StepAboveTheStableOneIsRefusedWithBothNumbers) {
  auto model = loaded_plate(8, 4);
  const double stable = model->stable_time_step();
  RelaxationSettings s;
  s.dt_s = 1.5 * stable;
  try {
    DynamicRelaxation dr(*model, s);
    FAIL() << "a step of 1.5x the stable one was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    std::ostringstream a, b;
    a << s.dt_s;
    b << stable;
    EXPECT_NE(msg.find(a.str()), std::string::npos) << msg;
    EXPECT_NE(msg.find(b.str()), std::string::npos) << msg;
  }
}

TEST(DynamicRelaxation, StableStepIsSafeButNotWasteful) {
  // Independent check: the exact critical step of central differences is 2 / omega_max, with
  // omega_max^2 the largest eigenvalue of M^-1/2 K M^-1/2 (dense solve on a small mesh).
  auto model = loaded_plate(8, 4);
  const Eigen::MatrixXd K(model->stiffness_matrix());
  const Eigen::VectorXd m_inv_sqrt = model->mass().cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd A = m_inv_sqrt.asDiagonal() * K * m_inv_sqrt.asDiagonal();
  const double omega_max = std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().maxCoeff());
  const double critical = 2.0 / omega_max;
  EXPECT_LT(model->stable_time_step(), critical);
  EXPECT_GT(model->stable_time_step(), 0.5 * critical);
}

TEST(DynamicRelaxation, FixedSubstepCountIsHonoured) {
  auto model = loaded_plate(8, 4);
  DynamicRelaxation dr(*model, {});
  EXPECT_EQ(dr.run(37).iterations, 37u);
}

TEST(DynamicRelaxation, IsTheSameBitForBitOnOneAndTwoThreads) {
  // Large enough (8e4 triangles, above the 2e4 where threading starts) that every parallel
  // loop runs threaded: the colour-ordered bulk loop and the chunked norms add in an order
  // that does not depend on the thread count.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    auto model = loaded_plate(200, 200);
    RelaxationSettings s;
    DynamicRelaxation dr(*model, s);
    const RelaxationResult r = dr.run(200);
    omp_set_num_threads(1);
    return std::make_pair(model->u, r.residual);
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.first.size(), two.first.size());
  EXPECT_EQ(std::memcmp(one.first.data(), two.first.data(), sizeof(double) * one.first.size()), 0);
  EXPECT_EQ(std::memcmp(&one.second, &two.second, sizeof(double)), 0);
}

}  // namespace
}  // namespace hydrofrac::solid
